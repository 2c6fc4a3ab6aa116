#!/usr/bin/env python3
"""effectc against glslangValidator on the same GLSL files, side by side in one run.

effectc: one process compiling the whole effect library (`effectc compile effects/*.ron`:
24 stages legalized, validated, written as WGSL + SPIR-V + 12 bundles).
glslangValidator: plain validation of the same 24 stage files, one process per file (how build
scripts call it); it writes nothing, so it does less work than effectc.

Usage: cargo build --release -p effectc && python3 bench/vs-glslang.py [ROUNDS]
Prints the median wall time of ROUNDS runs (default 20) of each, and the ratio.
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


def timed(cmds):
    start = time.perf_counter()
    for cmd in cmds:
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=ROOT)
    return time.perf_counter() - start


def main():
    if not os.path.exists(EFFECTC):
        sys.exit("build first: cargo build --release -p effectc")
    effects = sorted(glob.glob(os.path.join(ROOT, "effects", "*.ron")))
    stages = sorted(glob.glob(os.path.join(ROOT, "effects", "*.vert")) + glob.glob(os.path.join(ROOT, "effects", "*.frag")))
    out = tempfile.mkdtemp()
    effectc = [[EFFECTC, "compile", *effects, "-o", out]]
    glslang = [["glslangValidator", f] for f in stages]
    timed(effectc), timed(glslang)  # warm the caches
    a, b = [], []
    for _ in range(ROUNDS):  # interleaved, so both see the same machine state
        a.append(timed(effectc))
        b.append(timed(glslang))
    ma, mb = statistics.median(a) * 1000, statistics.median(b) * 1000
    print(f"{len(effects)} effects, {len(stages)} GLSL stages, median of {ROUNDS} runs")
    print(f"{'command':<58} {'median ms':>10}")
    print(f"{'effectc compile effects/*.ron (1 process, WGSL+SPIR-V+bundle)':<58} {ma:>10.1f}")
    print(f"{'glslangValidator FILE (24 processes, validation only)':<58} {mb:>10.1f}")
    print(f"effectc / glslangValidator = {ma / mb:.3f}")


if __name__ == "__main__":
    main()
