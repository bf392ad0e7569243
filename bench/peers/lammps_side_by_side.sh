#!/usr/bin/env bash
# The same prescribed-motion scene in LAMMPS (Debian's lammps package), in LIGGGHTS (Debian's
# liggghts package) and in granudamp, from the same initial spheres, for each seed: LAMMPS and
# then LIGGGHTS on core 0 while granudamp runs on core 1, one core each. Prints the three
# throughputs, granudamp's ratio to each peer, and the mean input powers of LAMMPS and granudamp
# with their spread over the seeds (none for LIGGGHTS). granudamp runs twice: with LAMMPS's slip
# rule (contact.slip_spring = coulomb_less_dashpot, the model matched to LAMMPS) and with its
# default (coulomb, the rule LIGGGHTS has: its ratio uses that run).
# Not run in CI. Usage: bench/peers/lammps_side_by_side.sh [OUTDIR]
# Environment: SEEDS ("1 2 3"), SETTLE (0.3 s), SHAKE (3.0 s), PERIODS (22, the window).
set -euo pipefail
trap 'jobs -p | xargs -r kill 2>/dev/null' EXIT
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-$root/out/peers}
seeds=${SEEDS:-1 2 3}
settle=${SETTLE:-0.3}
shake=${SHAKE:-3.0}
periods=${PERIODS:-22}
frequency=11.2
window=$(python3 -c "print($periods / $frequency)")

missing=()
command -v lmp > /dev/null || missing+=(lammps)
command -v liggghts > /dev/null || missing+=(liggghts)
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then echo "lammps_side_by_side.sh: install ${missing[*]} (apt-get install ${missing[*]}) or run as root" >&2; exit 2; fi
  apt-get update > /dev/null
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}" > /dev/null
fi
[ -x "$root/build/granudamp" ] || "$root/scripts/build.sh"
mkdir -p "$out"
cores=$(nproc)
[ "$cores" -gt 1 ] || echo "lammps_side_by_side.sh: one core: both programs share it, the ratio means little" >&2
lammps_core=0
granudamp_core=$((cores > 1 ? 1 : 0))

# LIGGGHTS's walls are a mesh: the cavity's 6 faces as an ASCII STL, 12 triangles, x in [0, L],
# y in [0, H], z in [0, W] (the box of shaken_bed.lmp and shaken_bed.liggghts).
python3 - 0.058 0.038 0.038 > "$out/cavity.stl" <<'PY'
import sys
size = [float(v) for v in sys.argv[1:4]]
print("solid cavity")
for axis in range(3):
    u, v = [d for d in range(3) if d != axis]
    for side in (0, 1):
        corners = []
        for a, b in ((0, 0), (1, 0), (1, 1), (0, 1)):
            p = [0.0] * 3
            p[axis], p[u], p[v] = side * size[axis], a * size[u], b * size[v]
            corners.append(p)
        normal = [0, 0, 0]
        normal[axis] = 1 - 2 * side  # into the cavity
        for tri in ((0, 1, 2), (0, 2, 3)):
            print("facet normal %d %d %d\n outer loop" % tuple(normal))
            for i in tri:
                print("  vertex %.9g %.9g %.9g" % tuple(corners[i]))
            print(" endloop\nendfacet")
print("endsolid cavity")
PY

for seed in $seeds; do
  python3 "$here/export_placement.py" "$root/build/granudamp" "$root/cases/bench_scene.json" \
    "$seed" "$out/placement_$seed" > "$out/atoms_$seed.lmp"
  # LIGGGHTS reads the same create_atoms lines (box units are its default). Its -screen none
  # crashes reading the STL (it writes to the missing screen): /dev/null instead.
  (cd "$out" && OMP_NUM_THREADS=1 taskset -c $lammps_core lmp -in "$here/shaken_bed.lmp" \
     -var seed "$seed" -var atoms "atoms_$seed.lmp" -var settle "$settle" -var shake "$shake" \
     -var window "$window" -log "lammps_$seed.log" -screen none &&
   OMP_NUM_THREADS=1 taskset -c $lammps_core liggghts -in "$here/shaken_bed.liggghts" \
     -var seed "$seed" -var atoms "atoms_$seed.lmp" -var mesh cavity.stl -var settle "$settle" \
     -var shake "$shake" -log "liggghts_$seed.log" -screen /dev/null) &
  peers=$!
  for rule in coulomb_less_dashpot coulomb; do
    taskset -c $granudamp_core "$root/build/granudamp" run "$root/cases/bench_scene.json" \
      --out "$out/granudamp_${rule}_$seed" --set excitation.mode='"prescribed"' --set time.step=2e-6 \
      --set time.settle="$settle" --set time.duration="$shake" --set time.window="$window" \
      --set particles.seed="$seed" --set contact.slip_spring="\"$rule\"" > /dev/null
  done
  wait $peers
done

python3 - "$out" "$seeds" "$window" <<'PY'
import json, re, statistics, sys
out, seeds, window = sys.argv[1], sys.argv[2].split(), float(sys.argv[3])
rows = []
def throughput(log):
    # the last run is the shaking one
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps with (\d+) atoms", log)
    seconds, steps, atoms = float(loops[-1][0]), int(loops[-1][1]), int(loops[-1][2])
    return atoms * steps / seconds

for seed in seeds:
    log = open(f"{out}/lammps_{seed}.log").read()
    value = lambda key: float(re.search(key + r" ([0-9.eE+-]+)", log).group(1))
    # fix ave/time also writes a row at step 0: the window starts at the row of step nstart.
    nstart = int(value("WINDOW_START_STEP"))
    start = [l.split() for l in open(f"{out}/boundary_{seed}.txt")
             if not l.startswith("#") and int(l.split()[0]) == nstart][0]
    power = (value("END_VWPX") - float(start[1])) / value("WINDOW_SECONDS") - value("MEAN_PXAW")
    g = json.load(open(f"{out}/granudamp_coulomb_less_dashpot_{seed}/result.json"))
    d = json.load(open(f"{out}/granudamp_coulomb_{seed}/result.json"))
    liggghts = throughput(open(f"{out}/liggghts_{seed}.log").read())
    rows.append((seed, throughput(log), g["particle_steps_per_second"], power,
                 g["power_input"], d["power_input"], d["particle_steps_per_second"], liggghts))

def spread(values):
    return statistics.stdev(values) if len(values) > 1 else 0.0

# ratio: granudamp (LAMMPS's slip rule) / LAMMPS; g/LIGGGHTS: granudamp with its default slip
# rule (LIGGGHTS's) / LIGGGHTS. No power for LIGGGHTS.
print(f"{'seed':>4} {'LAMMPS p-steps/s':>17} {'granudamp p-steps/s':>20} {'ratio':>6} "
      f"{'LIGGGHTS p-steps/s':>19} {'g/LIGGGHTS':>10} "
      f"{'LAMMPS P [mW]':>14} {'granudamp P [mW]':>17} {'default rule P [mW]':>20}")
for seed, lps, gps, lp, gp, dp, dps, ligs in rows:
    print(f"{seed:>4} {lps:17.3e} {gps:20.3e} {gps / lps:6.2f} {ligs:19.3e} {dps / ligs:10.2f} "
          f"{1e3 * lp:14.3f} {1e3 * gp:17.3f} {1e3 * dp:20.3f}")
column = lambda k: [r[k] for r in rows]
lps, gps, lp, gp, dp, dps, ligs = (column(k) for k in range(1, 8))
mw = lambda v: f"{1e3 * statistics.mean(v):.3f} +- {1e3 * spread(v):.3f}"
print(f"mean {statistics.mean(lps):17.3e} {statistics.mean(gps):20.3e} "
      f"{statistics.mean(gps) / statistics.mean(lps):6.2f} {statistics.mean(ligs):19.3e} "
      f"{statistics.mean(dps) / statistics.mean(ligs):10.2f}   LAMMPS {mw(lp)}  granudamp {mw(gp)}  "
      f"default rule {mw(dp)} (standard deviations over {len(rows)} seeds)")
summary = {"seeds": seeds, "window_seconds": window,
           "lammps_particle_steps_per_second": lps, "granudamp_particle_steps_per_second": gps,
           "lammps_power_input": lp, "granudamp_power_input": gp,
           "granudamp_default_slip_rule_power_input": dp,
           "granudamp_default_slip_rule_particle_steps_per_second": dps,
           "liggghts_particle_steps_per_second": ligs}
json.dump(summary, open(f"{out}/side_by_side.json", "w"), indent=1)
PY
