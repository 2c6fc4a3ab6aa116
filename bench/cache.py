#!/usr/bin/env python3
"""A cold compile of the effect library against an unchanged one, side by side in one run.

cold: `effectc compile --force effects/*.ron -o DIR` (every effect compiled and written).
unchanged: `effectc compile effects/*.ron -o DIR` on the same folder, nothing changed since: the
cache checks every input and output hash and compiles nothing.
The two are interleaved, cold then unchanged, ROUNDS times; medians and their ratio are printed.

Usage: cargo build --release -p effectc && python3 bench/cache.py [ROUNDS]
"""
import glob
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EFFECTC = os.path.join(ROOT, "target", "release", "effectc")
ROUNDS = int(sys.argv[1]) if len(sys.argv) > 1 else 20


def timed(args):
    start = time.perf_counter()
    subprocess.run([EFFECTC, "compile", *args], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL, cwd=ROOT)
    return time.perf_counter() - start


def main():
    effects = sorted(glob.glob(os.path.join(ROOT, "effects", "*.ron")))
    with tempfile.TemporaryDirectory() as out:
        timed(["--force", *effects, "-o", out])  # warm the page cache
        cold, unchanged = [], []
        for _ in range(ROUNDS):
            cold.append(timed(["--force", *effects, "-o", out]))
            unchanged.append(timed([*effects, "-o", out]))
    c, u = statistics.median(cold) * 1e3, statistics.median(unchanged) * 1e3
    print(f"{len(effects)} effects, median of {ROUNDS} interleaved runs")
    print(f"cold (--force)      {c:8.1f} ms")
    print(f"unchanged (cached)  {u:8.1f} ms")
    print(f"unchanged / cold = {u / c:.3f}   (target: at most 0.333)")


if __name__ == "__main__":
    main()
