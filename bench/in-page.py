#!/usr/bin/env python3
"""The compiler in the browser against the compiler natively: for every library effect, the
median of 100 in-page compiles (the playground's wasm build, headless Chromium) and of 100
in-process native compiles (`compiler/examples/compile_times`, release), run interleaved in
rounds so both see the same machine; and the showcase export's time from navigation to its first
frame. Chromium's performance.now() has a 0.1 ms step in a page that is not cross-origin
isolated, so the page's medians come in steps of 0.1 ms.

    cargo build --release -p effectc-compiler --example compile_times
    cargo build --release -p effectc
    bash playground/build.sh
    python3 bench/in-page.py [--rounds N]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TARGET = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True, cwd=ROOT).stdout


def main():
    args = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    args.add_argument("--rounds", type=int, default=3)
    args = args.parse_args()
    effectc = os.path.join(TARGET, "release", "effectc")
    native = os.path.join(TARGET, "release", "examples", "compile_times")
    scratch = tempfile.mkdtemp(prefix="in-page-")
    play, showcase = os.path.join(scratch, "play"), os.path.join(scratch, "showcase")
    run([effectc, "playground", "-o", play])
    run([effectc, "web", "effects/scenes/showcase.ron", "-o", showcase])
    page, here, first = {}, {}, []
    for _ in range(args.rounds):
        for line in run([native, "effects", "100"]).splitlines():
            name, ms = line.split()[0], line.split()[-1]
            try:
                here.setdefault(name, []).append(float(ms))
            except ValueError:
                pass
        result = json.loads(run(["node", "bench/in-page.mjs", play, showcase, "100"]))
        for name, times in result["compile"].items():
            page.setdefault(name, []).append(statistics.median(times))
        first.extend(result["firstFrame"])
    print(f"median of {args.rounds} rounds of 100 compiles each")
    print(f"{'effect':<22} {'native ms':>10} {'in page ms':>11} {'ratio':>6}")
    ratios = []
    for name in sorted(page):
        if name not in here:
            continue
        n, p = statistics.median(here[name]), statistics.median(page[name])
        ratios.append(p / n)
        print(f"{name:<22} {n:>10.3f} {p:>11.3f} {p / n:>6.2f}")
    print(f"{'median ratio':<22} {'':>10} {'':>11} {statistics.median(ratios):>6.2f}")
    print(f"showcase export, navigation to first frame: median {statistics.median(first):.0f} ms "
          f"({min(first)}-{max(first)} ms, {len(first)} loads)")


if __name__ == "__main__":
    main()
