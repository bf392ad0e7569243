#!/usr/bin/env python3
"""bench.json (from `granudamp bench`) as Markdown tables, one per ladder, for the docs.
Usage: scripts/bench_table.py OUT/bench.json"""
import json
import sys

bench = json.load(open(sys.argv[1]))
for name in ("scene", "response"):
    ladder = bench[name]
    response = name == "response"
    print(f"\n{name} ladder:\n")
    head = "| rung | seconds | particle-steps/s | error | +- | " + ("peak f error | " if response else "") + "|"
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    for r in ladder["rungs"]:
        if r["failed"]:
            print(f"| {r['label']} | failed | | | | " + ("| " if response else "") + "|")
            continue
        marks = " ".join(m for m in ("reference" if r["reference"] else "",
                                     f"{r['preset']} preset" if r["preset"] else "",
                                     "Pareto" if r["pareto"] else "",
                                     "differs" if r.get("resolved") else "") if m)
        row = (f"| {r['label']} | {r['seconds']:.1f} | {r['particle_steps_per_second']:.3g} | "
               f"{100 * r['error']:.2f}% | {100 * r['uncertainty']:.2f}% | ")
        if response:
            row += f"{r['peak_frequency_error']:.2f} Hz | "
        print(row + marks + " |")
    print(f"\ncheapest within 1%: {ladder['cheapest_within_1_percent']}; "
          f"within 3%: {ladder.get('cheapest_within_3_percent')}; "
          f"within 5%: {ladder['cheapest_within_5_percent']}")
