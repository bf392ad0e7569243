#!/usr/bin/env python3
"""A frequency response of Table 1's damper around the primary's resonance, with and without
the 200 acrylic spheres, run by granudamp's Python module and drawn with matplotlib: each
point's r.m.s. with its 95% interval.

    PYTHONPATH=build/python python3 examples/frequency_response.py --out out/example
    (--quick: 20 spheres, three frequencies, short steady states: seconds, for the tests)
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")  # headless: a file, never a window
import matplotlib.pyplot as plt  # noqa: E402

import granudamp  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/example_frequency_response")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--quick", action="store_true", help="a few seconds, for the tests")
    args = parser.parse_args()

    frequencies = [10.5, 11.5, 12.5] if args.quick else [10.0 + 0.25 * k for k in range(13)]
    spheres = 20 if args.quick else 200
    study = {
        "schema_version": 1,
        "kind": "frequency_response",
        "title": "Table 1 around resonance",
        "base": os.path.join(granudamp.CASES, "table1.json"),
        "set": {"time.settle": 0.05} if args.quick else {},
        "x": {"key": "excitation.frequency", "values": frequencies},
        "steady_state": {"max_time": 0.5, "starts": 1} if args.quick else {},
        "curves": [
            {"label": "without particles", "set": {"particles.count": 0}},
            {"label": "%d spheres" % spheres, "set": {"particles.count": spheres}},
        ],
    }
    points, curves = granudamp.study(study, out=args.out, jobs=args.jobs)

    figure, axes = plt.subplots(figsize=(7, 4.5))
    for curve in curves:
        low = 1e3 * (curve["y"] - curve["y_ci_low"])
        high = 1e3 * (curve["y_ci_high"] - curve["y"])
        axes.errorbar(curve["x"], 1e3 * curve["y"], yerr=[low, high], marker="o", capsize=3,
                      label=curve["label"])
    axes.set_xlabel("excitation frequency (Hz)")
    axes.set_ylabel("r.m.s. of x (mm)")
    axes.set_yscale("log")
    axes.set_title(study["title"] + " (95% intervals)")
    axes.legend()
    path = os.path.join(args.out, "frequency_response.png")
    figure.savefig(path, dpi=100, bbox_inches="tight")
    print("%d points; wrote %s" % (len(points), path))


if __name__ == "__main__":
    main()
