#!/usr/bin/env python3
"""Compares the wall clock of two or more builds of examples/profile_run on one preset.

    python3 scripts/compare_runs.py A/profile_run B/profile_run [...] --preset NAME [--pairs 150]

This VM's speed swings up to 1.8x within minutes, and one binary timed against a byte-identical
copy of itself came out 0.94-0.98x over 25-150 alternating rounds. So the builds are
interleaved finely: each pair runs every build once, in shuffled
order, for a short invocation (the fastest of 5 runs), and the figures are the lower quantiles
of those fastest runs, which the slow phases touch least, and the median of the per-pair ratio
to the first build. Differences under about 2-3 % are not resolved; instruction counts
(valgrind --tool=callgrind) are the measure for smaller ones.
"""
import argparse
import random
import re
import statistics
import subprocess


def fastest_ms(binary, preset, runs):
    out = subprocess.run([binary, preset, str(runs)], capture_output=True, text=True, check=True).stdout
    m = re.search(r"\(median\), ([0-9.]+) ms \(fastest\)", out)
    if not m:
        raise SystemExit(f"{binary}: unexpected output {out!r}")
    return float(m.group(1))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("binaries", nargs="+", help="builds of examples/profile_run (the first is the reference)")
    ap.add_argument("--preset", default="fs-table-5-1-45kmh-2dof")
    ap.add_argument("--pairs", type=int, default=150)
    ap.add_argument("--runs", type=int, default=5, help="runs per invocation (its fastest is kept)")
    a = ap.parse_args()
    times = {b: [] for b in a.binaries}
    for _ in range(a.pairs):
        order = a.binaries[:]
        random.shuffle(order)
        for b in order:
            times[b].append(fastest_ms(b, a.preset, a.runs))
    ref = times[a.binaries[0]]
    for b in a.binaries:
        v = sorted(times[b])
        n = len(v)
        ratio = statistics.median(r / x for r, x in zip(ref, times[b]))
        print(f"{a.preset} {b}: fastest of {a.runs}, p10 {v[n // 10]:.3f} ms, p25 {v[n // 4]:.3f} ms, "
              f"median {v[n // 2]:.3f} ms; speed vs the first, median of {n} pairs: {ratio:.3f}x")


if __name__ == "__main__":
    main()
