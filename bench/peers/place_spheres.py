#!/usr/bin/env python3
"""Random non-overlapping sphere centres in the cavity, as LAMMPS create_atoms lines.

This LAMMPS version's create_atoms random has no overlap check; granudamp places its own
spheres (a jittered close packing), and the bed forgets either start while it settles.
Usage: place_spheres.py SEED COUNT RADIUS L H W > atoms.lmp
"""
import random
import sys

seed, count = int(sys.argv[1]), int(sys.argv[2])
r, length, height, width = (float(v) for v in sys.argv[3:7])
rng = random.Random(seed)
margin, gap = 1.02 * r, 2.04 * r
centres = []
for _ in range(count):
    for _attempt in range(100000):
        c = (rng.uniform(margin, length - margin), rng.uniform(margin, height - margin),
             rng.uniform(margin, width - margin))
        if all(sum((a - b) ** 2 for a, b in zip(c, o)) >= gap * gap for o in centres):
            centres.append(c)
            break
    else:
        sys.exit(f"place_spheres.py: no room for sphere {len(centres) + 1} of {count}")
for x, y, z in centres:
    print(f"create_atoms 1 single {x:.9g} {y:.9g} {z:.9g}")
