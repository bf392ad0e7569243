#!/usr/bin/env python3
"""A run of Table 1 analysed from its time series: x(t) with the measurement window, the
r.m.s. of each period, and the amplitude spectrum of x over the window, where the excitation
line and its harmonics stand out (the impacts are what put energy into the harmonics).

    PYTHONPATH=build/python python3 examples/spectrum.py --out out/spectrum
    (--quick: a short run, for the tests)
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")  # headless: a file, never a window
import matplotlib.pyplot as plt  # noqa: E402
import numpy  # noqa: E402

import granudamp  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/spectrum")
    parser.add_argument("--duration", type=float, default=10.0, help="excited seconds")
    parser.add_argument("--quick", action="store_true", help="a short run, for the tests")
    args = parser.parse_args()
    duration = 0.5 if args.quick else args.duration

    frequency = 11.2
    case = granudamp.load_case(os.path.join(granudamp.CASES, "table1.json"), set={
        "excitation.frequency": frequency, "time.duration": duration,
        "time.settle": 0.05 if args.quick else 0.2})
    result = granudamp.run(case, out=args.out)
    series = result.timeseries
    start, end = result.measurement_window
    window = series[(series["t"] > start) & (series["t"] <= end + 1e-12)]

    figure, (top, middle, bottom) = plt.subplots(3, 1, figsize=(8, 9))
    top.plot(series["t"], 1e3 * series["x"], lw=0.6)
    top.axvspan(start, end, color="0.9", label="measurement window")
    top.set_xlabel("t (s)")
    top.set_ylabel("x (mm)")
    top.legend(loc="upper left")

    # The r.m.s. of each whole period of the window, with the run's 95% interval.
    period = 1.0 / frequency
    blocks = numpy.floor((window["t"] - start) / period).astype(int)
    per_period = [numpy.sqrt(numpy.mean(window["x"][blocks == b] ** 2))
                  for b in range(blocks.max())]
    middle.plot(range(1, len(per_period) + 1), 1e3 * numpy.array(per_period), "o-", ms=3,
                label="each period")
    middle.axhspan(1e3 * result.rms_ci_low, 1e3 * result.rms_ci_high, color="C1", alpha=0.3,
                   label="result: %.3f mm, 95%% interval" % (1e3 * result.rms_displacement))
    middle.set_xlabel("period of the window")
    middle.set_ylabel("r.m.s. of x (mm)")
    middle.legend(loc="lower right")

    # The amplitude spectrum over the window's whole periods, Hann-windowed.
    whole = window[blocks < blocks.max()] if blocks.max() > 0 else window
    x = whole["x"] - numpy.mean(whole["x"])
    dt = numpy.mean(numpy.diff(whole["t"]))
    taper = numpy.hanning(len(x))
    amplitude = 2.0 * numpy.abs(numpy.fft.rfft(x * taper)) / numpy.sum(taper)
    frequencies = numpy.fft.rfftfreq(len(x), dt)
    bottom.semilogy(frequencies, 1e3 * amplitude + 1e-9, lw=0.8)
    for k in range(1, int(frequencies[-1] / frequency) + 1):
        bottom.axvline(k * frequency, color="C3", lw=0.5, ls=":")
    bottom.set_xlabel("frequency (Hz); dotted: the excitation %g Hz and its harmonics" % frequency)
    bottom.set_ylabel("amplitude of x (mm)")
    figure.suptitle("Table 1 at %g Hz, a = 1 mm: %g s excited" % (frequency, duration))
    figure.tight_layout()
    path = os.path.join(args.out, "analysis.png")
    figure.savefig(path, dpi=90)
    peak = frequencies[numpy.argmax(amplitude)]
    print("largest line at %.2f Hz (excitation %g Hz); wrote %s" % (peak, frequency, path))


if __name__ == "__main__":
    main()
