#!/usr/bin/env python3
"""granudamp's initial placement of a case as LAMMPS create_atoms lines.

The shaken bed (0.5 g) never fluidizes, so it keeps the packing it settles into: both codes must
start from the same spheres. granudamp places them (a jittered close packing, seeded); this runs
the case once with gravity and shaking off, so nothing moves, and reads the first trajectory frame.
Usage: export_placement.py GRANUDAMP CASE SEED WORKDIR > atoms.lmp
"""
import json
import struct
import subprocess
import sys

granudamp, case, seed, work = sys.argv[1:5]
subprocess.run([granudamp, "run", case, "--out", work,
                "--set", 'excitation.mode="prescribed"', "--set", "excitation.amplitude=0",
                "--set", "gravity=0", "--set", "time.settle=0", "--set", "time.duration=0.2",
                "--set", "time.window=0.1", "--set", "time.step=2e-6",
                "--set", f"particles.seed={seed}", "--set", "output.trajectory.enabled=true",
                "--set", "output.trajectory.interval=0.1"],
               check=True, stdout=subprocess.DEVNULL)
index = json.load(open(f"{work}/trajectory.json"))
count = index["particle_count"]
floats = 10  # x y z, qw qx qy qz, vx vy vz (trajectory.json "layout")
frame = struct.unpack(f"<{count * floats}f", open(f"{work}/trajectory.bin", "rb").read(count * floats * 4))
for i in range(count):
    x, y, z = frame[i * floats:i * floats + 3]
    print(f"create_atoms 1 single {x:.9g} {y:.9g} {z:.9g}")
