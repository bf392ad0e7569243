#!/usr/bin/env python3
"""Compares two output folders of granudamp (a study's --out, a reproduce --out, a run's --out)
for a change that must not change results: every JSON file equal but for the keys that hold
timings, the host, the code version or cache keys (and absolute paths compared by file name); every CSV equal but for those columns; every
other file (PNG frames and plots, gnuplot scripts, trajectories, HTML) byte for byte.
Prints each difference and exits 1 when there is one; prints nothing and exits 0 otherwise.

    scripts/same_results.py OLD_DIR NEW_DIR

The point cache (DIR/points/) is skipped: its file names are cache keys, which change with the
code version by design (docs/studies.md)."""
import csv
import io
import json
import pathlib
import re
import sys

VOLATILE = {
    "wall_seconds", "excited_wall_seconds", "busy_seconds", "busy_fraction", "host",
    "particle_steps_per_second", "stage_seconds", "granudamp_version", "machine", "key",
    "continued_from", "seconds",
}  # and every key ending in _seconds or _seconds_used
SKIPPED_DIRS = {"points"}
# What an HTML page says of timings and the code version.
HTML_VOLATILE = re.compile(r"wall time (of the last invocation )?[0-9.]+ s|"
                           r"simulation time of the points [0-9.]+ s|[0-9.]+\+[0-9a-f]{12}")


def strip(value):
    if isinstance(value, dict):
        return {k: strip(v) for k, v in value.items()
                if k not in VOLATILE and not k.endswith(("_seconds", "_seconds_used"))}
    if isinstance(value, list):
        return [strip(v) for v in value]
    if isinstance(value, str) and value.startswith("/"):
        return pathlib.Path(value).name  # the two builds may read cases/ from other clones
    return value


def csv_rows(path):
    rows = list(csv.reader(io.StringIO(path.read_text())))
    if not rows:
        return rows
    keep = [i for i, name in enumerate(rows[0]) if name not in VOLATILE]
    return [[row[i] for i in keep if i < len(row)] for row in rows]


def same(old, new):
    if old.suffix == ".json":
        return strip(json.loads(old.read_text())) == strip(json.loads(new.read_text()))
    if old.suffix == ".csv":
        return csv_rows(old) == csv_rows(new)
    if old.suffix == ".html":
        return (HTML_VOLATILE.sub("", old.read_text()) ==
                HTML_VOLATILE.sub("", new.read_text()))
    return old.read_bytes() == new.read_bytes()


def files(root):
    out = set()
    for p in root.rglob("*"):
        rel = p.relative_to(root)
        if p.is_file() and not (set(rel.parts[:-1]) & SKIPPED_DIRS):
            out.add(rel)
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    old_root, new_root = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    old_files, new_files = files(old_root), files(new_root)
    differences = [f"only in {old_root}: {f}" for f in sorted(old_files - new_files)]
    differences += [f"only in {new_root}: {f}" for f in sorted(new_files - old_files)]
    for rel in sorted(old_files & new_files):
        if not same(old_root / rel, new_root / rel):
            differences.append(f"differs: {rel}")
    for line in differences:
        print(line)
    sys.exit(1 if differences else 0)


if __name__ == "__main__":
    main()
