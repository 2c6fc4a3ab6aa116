#!/usr/bin/env python3
"""One `effectc compile` process against one naga CLI process on the same Vulkan-flavoured
GLSL 450 fragment shader (bench/vulkan.frag), run interleaved (A B C A B C ...) so all see the
same machine; prints the median wall time of each and its ratio to naga's.

    cargo build --release --bin effectc
    python3 bench/vs-naga.py [ROUNDS] [EFFECTC] [SHADER]

naga (`naga --input-kind glsl --shader-stage frag SHADER OUT.wgsl`; naga 30's CLI does not take
the stage from a bare `.frag`) parses, validates and writes one WGSL file. `effectc compile
--force` also legalizes the GLSL, parses and validates the WGSL it wrote again, writes SPIR-V
and a cache manifest, each file synced and renamed into place; `--target wgsl` leaves the
SPIR-V out, the closer comparison. Two ways of running each:

- replace: every run writes into the same output folder (file), replacing the last run's
  outputs, as a rebuild does;
- fresh: every run writes into a new, empty folder (a new file for naga), made before the
  clock starts, as a first build does.

EFFECTC defaults to $CARGO_TARGET_DIR/release/effectc (target/release/effectc).
"""
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROUNDS = int(sys.argv[1]) if len(sys.argv) > 1 else 30
TARGET = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
EFFECTC = sys.argv[2] if len(sys.argv) > 2 else os.path.join(TARGET, "release", "effectc")
SHADER = sys.argv[3] if len(sys.argv) > 3 else os.path.join(ROOT, "bench", "vulkan.frag")
NAGA = shutil.which("naga") or "/usr/local/bin/naga"


def naga(out):
    return [NAGA, "--input-kind", "glsl", "--shader-stage", "frag", SHADER,
            os.path.join(out, "naga.wgsl")]


def effectc(*targets):
    return lambda out: [EFFECTC, "compile", "--force", *targets, "-o", out, SHADER]


COMMANDS = {
    "naga": naga,
    "effectc": effectc(),
    "effectc --target wgsl": effectc("--target", "wgsl"),
}


def timed(cmd):
    start = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=ROOT)
    return time.perf_counter() - start


def main():
    if not os.path.exists(EFFECTC):
        sys.exit(f"no {EFFECTC}: build first (cargo build --release --bin effectc)")
    scratch = tempfile.mkdtemp(prefix="vs-naga-")
    kept = {name: os.path.join(scratch, f"replace-{i}") for i, name in enumerate(COMMANDS)}
    for name, cmd in COMMANDS.items():  # warm the page cache; leave outputs to replace
        os.makedirs(kept[name])
        timed(cmd(kept[name]))
    times = {(mode, name): [] for mode in ("replace", "fresh") for name in COMMANDS}
    for r in range(ROUNDS):
        for name, cmd in COMMANDS.items():
            times[("replace", name)].append(timed(cmd(kept[name])))
            fresh = os.path.join(scratch, f"fresh-{r}-{len(times)}-{name.replace(' ', '_')}")
            os.makedirs(fresh)
            times[("fresh", name)].append(timed(cmd(fresh)))
    shutil.rmtree(scratch, ignore_errors=True)
    print(f"{os.path.relpath(SHADER, ROOT)}, median wall time of {ROUNDS} interleaved rounds")
    print(f"{'outputs':<8} {'command':<24} {'median ms':>10} {'/ naga':>8}")
    for mode in ("replace", "fresh"):
        base = statistics.median(times[(mode, "naga")])
        for name in COMMANDS:
            m = statistics.median(times[(mode, name)])
            print(f"{mode:<8} {name:<24} {m * 1000:>10.2f} {m / base:>8.2f}")


if __name__ == "__main__":
    main()
