#!/bin/bash
# A parameter study on a Slurm cluster: one MPI rank per node, a thread per core inside it.
# Submit from the project root:  sbatch scripts/study.sbatch
# Submitting it again (after a time limit, a failure, with more or fewer nodes) resumes it:
# finished points in --out are reused. Details: docs/studies.md, "Over MPI ranks".
#SBATCH --job-name=fig7-paper
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=08:00:00
#SBATCH --output=fig7-paper-%j.log
set -euo pipefail
# --mpi=pmix starts Debian's OpenMPI 4; `srun --mpi=list` shows what this Slurm offers.
# --kill-on-bad-exit=1: a rank that dies ends the others, which would wait for it.
srun --mpi=pmix --kill-on-bad-exit=1 build/granudamp study cases/fig7.json \
     --set fidelity=paper --out "$HOME/studies/fig7-paper" --jobs "$SLURM_CPUS_PER_TASK"
