#!/usr/bin/env python3
"""One `effectc compile` process against one naga CLI process on the same Vulkan-flavoured
GLSL 450 fragment shader (bench/vulkan.frag), run interleaved (A B C A B C ...) so all see the
same machine; prints the median wall time of each and its ratio to naga's.

    cargo build --release --bin effectc
    python3 bench/vs-naga.py [--rounds N] [--shader FILE] [EFFECTC ...]

naga (`naga --input-kind glsl --shader-stage frag SHADER OUT.wgsl`; naga 30's CLI does not take
the stage from a bare `.frag`) parses, validates and writes one WGSL file. `effectc compile
--force` also legalizes the GLSL, runs the effect checks and lints, writes SPIR-V
and a cache manifest, each file renamed into place; `--target wgsl` leaves the SPIR-V out, the
closer comparison, and `--verify` adds the read-back of the written WGSL (parsed and validated
again, which naga's CLI does not do). Two ways of running each:

- replace: every run writes into the same output folder (file), replacing the last run's
  outputs, as a rebuild does;
- fresh: every run writes into a new, empty folder (a new file for naga), made before the
  clock starts, as a first build does.

EFFECTC defaults to $CARGO_TARGET_DIR/release/effectc (target/release/effectc); give several
(two builds, before and after a change) to time them in the same rounds.
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TARGET = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
NAGA = shutil.which("naga") or "/usr/local/bin/naga"


def timed(cmd):
    start = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=ROOT)
    return time.perf_counter() - start


def main():
    args = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    args.add_argument("--rounds", type=int, default=30)
    args.add_argument("--shader", default=os.path.join(ROOT, "bench", "vulkan.frag"))
    args.add_argument("effectc", nargs="*", default=[os.path.join(TARGET, "release", "effectc")])
    args = args.parse_args()
    shader = os.path.abspath(args.shader)
    commands = {"naga": lambda out: [NAGA, "--input-kind", "glsl", "--shader-stage", "frag",
                                     shader, os.path.join(out, "naga.wgsl")]}
    for i, binary in enumerate(args.effectc):
        if not os.path.exists(binary):
            sys.exit(f"no {binary}: build first (cargo build --release --bin effectc)")
        label = "effectc" if len(args.effectc) == 1 else f"effectc[{i}]"
        for targets in ([], ["--target", "wgsl"], ["--target", "wgsl", "--verify"]):
            commands[" ".join([label, *targets])] = (
                lambda out, b=binary, t=targets: [b, "compile", "--force", *t, "-o", out, shader])
    scratch = tempfile.mkdtemp(prefix="vs-naga-")
    kept = {name: os.path.join(scratch, f"replace-{i}") for i, name in enumerate(commands)}
    for name, cmd in commands.items():  # warm the page cache; leave outputs to replace
        os.makedirs(kept[name])
        timed(cmd(kept[name]))
    times = {(mode, name): [] for mode in ("replace", "fresh") for name in commands}
    for r in range(args.rounds):
        for i, (name, cmd) in enumerate(commands.items()):
            times[("replace", name)].append(timed(cmd(kept[name])))
            fresh = os.path.join(scratch, f"fresh-{r}-{i}")
            os.makedirs(fresh)
            times[("fresh", name)].append(timed(cmd(fresh)))
    shutil.rmtree(scratch, ignore_errors=True)
    if len(args.effectc) > 1:
        for i, binary in enumerate(args.effectc):
            print(f"effectc[{i}] = {binary}")
    print(f"{os.path.relpath(shader, ROOT)}, median wall time of {args.rounds} interleaved rounds")
    print(f"{'outputs':<8} {'command':<36} {'median ms':>10} {'/ naga':>8}")
    for mode in ("replace", "fresh"):
        base = statistics.median(times[(mode, "naga")])
        for name in commands:
            m = statistics.median(times[(mode, name)])
            print(f"{mode:<8} {name:<36} {m * 1000:>10.2f} {m / base:>8.2f}")


if __name__ == "__main__":
    main()
