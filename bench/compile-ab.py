#!/usr/bin/env python3
"""Compares the in-process compile time of the effect library between two builds of
compiler/examples/compile_times, run interleaved (A B A B ...) so both see the same machine.

    python3 bench/compile-ab.py BASELINE_BINARY NEW_BINARY [ROUNDS] [REPS]

Each round runs each binary once over effects/ (REPS calls per effect, the median kept); the
figure per effect is the median over rounds. Prints a table and the medians over the library.
"""
import statistics
import subprocess
import sys


def run(binary, reps):
    out = subprocess.run([binary, "effects", str(reps)], capture_output=True, text=True, check=True)
    times = {}
    for line in out.stdout.splitlines():
        name, value = line.split()
        times[name] = float(value)
    return times


def main():
    a, b = sys.argv[1], sys.argv[2]
    rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    reps = int(sys.argv[4]) if len(sys.argv) > 4 else 100
    runs = {a: [], b: []}
    for _ in range(rounds):
        for binary in (a, b):
            runs[binary].append(run(binary, reps))
    names = sorted(runs[a][0])
    med = {x: {n: statistics.median(r[n] for r in runs[x]) for n in names} for x in (a, b)}
    print(f"{'effect':24} {'baseline ms':>12} {'new ms':>10} {'ratio':>7}")
    for n in names:
        print(f"{n:24} {med[a][n]:12.3f} {med[b][n]:10.3f} {med[b][n] / med[a][n]:7.3f}")
    ma, mb = statistics.median(med[a].values()), statistics.median(med[b].values())
    print(f"{'median':24} {ma:12.3f} {mb:10.3f} {mb / ma:7.3f}")


if __name__ == "__main__":
    main()
