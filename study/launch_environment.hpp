#pragma once
// What the process learns from its launcher and its node, with or without MPI.

namespace granudamp {

// The ranks a launcher announced in the environment: OpenMPI's mpirun, MPICH's Hydra and
// Slurm's srun (with or without an MPI plugin) each set one of these. 0 without a launcher.
int announcedRanks();
// The cores this process may run on (its affinity mask).
int usableCores();

}  // namespace granudamp
