#!/usr/bin/env python3
"""Is a point's interval honest? Runs one point from many independent starts and counts how
often a single start's 95% interval, and the interval the study pools from a pair of starts,
holds the mean of all the starts (the best estimate of the point's true value).

usage: scripts/interval_coverage.py BUILD_DIR OUT_DIR [--starts 20] [--frequency 11.5]
The study is Figure 5(a)'s lambda = 0.092 curve at one frequency, preview fidelity, each
start fresh (no continuation) and stopped at +-5% on its own. The starts run as pairs, one
curve a pair with its own seeds, so that the study itself pools each pair (the rule lives
in the program, not here). Finished starts in OUT_DIR are reused: a second build run on the
same OUT_DIR pools the same starts by its own rule.
"""
import argparse, json, math, os, subprocess

parser = argparse.ArgumentParser()
parser.add_argument("build")
parser.add_argument("out")
parser.add_argument("--starts", type=int, default=20, help="an even number")
parser.add_argument("--frequency", type=float, default=11.5)
parser.add_argument("--precision", type=float, default=0.05, help="of each start")
parser.add_argument("--max-time", type=float, default=30.0)
args = parser.parse_args()

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
pairs = args.starts // 2
# Start j of a point runs with particles.seed + j: pair k takes seeds 1 + 2k and 2 + 2k.
curves = [{"label": f"pair {k}", "set": {"particles.mass_ratio": 0.092, "particles.seed": 1 + 2 * k}}
          for k in range(pairs)]
# Each start of two stops at precision * sqrt(2) of the study's precision: ask for this.
sets = [f"x.values=[{args.frequency}]", f"curves={json.dumps(curves)}", "continuation.enabled=false",
        "steady_state.starts=2", f"steady_state.precision={args.precision / math.sqrt(2)}",
        f"steady_state.max_time={args.max_time}"]
command = [os.path.join(args.build, "granudamp"), "study", os.path.join(root, "cases", "fig5a.json"),
           "--out", args.out]
for s in sets:
    command += ["--set", s]
subprocess.run(command, check=True)
points = json.load(open(os.path.join(args.out, "report.json")))["points"]
starts = [s for p in points for s in p["start_results"]]
truth = sum(s["rms_displacement"] for s in starts) / len(starts)
single = sum(s["rms_ci_low"] <= truth <= s["rms_ci_high"] for s in starts)
pooled = sum(p["rms_ci_low"] <= truth <= p["rms_ci_high"] for p in points)
print(f"f = {args.frequency} Hz, {len(starts)} starts, mean of all {1e3 * truth:.4f} mm")
print(f"single starts: {single} of {len(starts)} intervals hold it ({100 * single / len(starts):.0f}%)")
print(f"pooled pairs: {pooled} of {len(points)} intervals hold it; "
      f"multistable: {sum(p['multistable'] for p in points)}")
print(f"precise starts: {sum(s['converged'] for s in starts)}")
halves = [0.5 * (s["rms_ci_high"] - s["rms_ci_low"]) / s["rms_displacement"] for s in starts]
print(f"half-widths: median {100 * sorted(halves)[len(halves) // 2]:.1f}%, worst {100 * max(halves):.1f}%")
for p in points:
    inside = p["rms_ci_low"] <= truth <= p["rms_ci_high"]
    print(f"{p['curve']}: pooled {1e3 * p['rms_displacement']:.4f} mm [{1e3 * p['rms_ci_low']:.4f}, "
          f"{1e3 * p['rms_ci_high']:.4f}] {'holds' if inside else 'MISSES'}")
    for s in p["start_results"]:
        inside = s["rms_ci_low"] <= truth <= s["rms_ci_high"]
        print(f"  start {s['start']}: {1e3 * s['rms_displacement']:.4f} mm [{1e3 * s['rms_ci_low']:.4f}, "
              f"{1e3 * s['rms_ci_high']:.4f}] {'holds' if inside else 'MISSES'} (batches {s['batches']}, "
              f"{'precise' if s['converged'] else 'not precise'} after {s['excited_time']:.2f} s)")
