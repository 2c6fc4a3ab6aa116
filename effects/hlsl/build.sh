#!/usr/bin/env bash
# build.sh -- compile every effects/hlsl/*.hlsl to SPIR-V with glslang:
#   NAME.hlsl -> NAME.vert.spv (entry vsMain) and NAME.frag.spv (entry psMain).
#
# Usage: bash effects/hlsl/build.sh            (writes next to the .hlsl files)
#        OUT=/tmp/h bash effects/hlsl/build.sh (writes into $OUT, created if missing)
# Needs glslangValidator; checks every module with spirv-val when it is installed.
# The .spv files are build outputs: do not commit them.
#
# The commands, for NAME.hlsl:
#   glslangValidator -D -V -S vert -e vsMain --shift-sampler-binding 4 NAME.hlsl -o NAME.vert.spv
#   glslangValidator -D -V -S frag -e psMain --shift-sampler-binding 4 NAME.hlsl -o NAME.frag.spv
#   -D: the input is HLSL; -V: SPIR-V for Vulkan; -S: the stage; -e: the entry point (the only
#   one in the module).  register(tN) and register(sN) both map to binding N, so the sampler
#   shift moves the samplers to N+4 to keep them apart in one module; effectc remaps every
#   binding to its own model anyway.  No -g (glslang's OpLine debug info breaks naga's reader),
#   no -g0 (effectc binds by the debug names), no --iy/--invert-y (effectc keeps SPIR-V's clip
#   space, y up).
set -euo pipefail

src="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="${OUT:-$src}"
mkdir -p "$out"

shopt -s nullglob
files=("$src"/*.hlsl)
if [ ${#files[@]} -eq 0 ]; then
    echo "build.sh: no .hlsl files in $src" >&2
    exit 1
fi

for hlsl in "${files[@]}"; do
    name="$(basename "$hlsl" .hlsl)"
    for pair in vert:vsMain frag:psMain; do
        stage="${pair%%:*}"
        entry="${pair##*:}"
        spv="$out/$name.$stage.spv"
        # glslang prints the input file name on stdout, then its messages; show only the
        # messages.  Any message fails the build: glslang 12 exits 0 after some of them
        # ("Missing functionality: matrix swizzle") and writes invalid SPIR-V.
        if ! log="$(glslangValidator -D -V -S "$stage" -e "$entry" --shift-sampler-binding 4 \
                "$hlsl" -o "$spv" 2>&1)"; then
            printf 'build.sh: glslangValidator failed on %s (%s, %s):\n%s\n' \
                "$hlsl" "$stage" "$entry" "$log" >&2
            exit 1
        fi
        log="$(printf '%s\n' "$log" | grep -vxF "$hlsl" || true)"
        if [ -n "$log" ]; then
            printf 'build.sh: glslangValidator on %s (%s, %s):\n%s\n' \
                "$hlsl" "$stage" "$entry" "$log" >&2
            exit 1
        fi
        if command -v spirv-val >/dev/null 2>&1; then
            spirv-val "$spv"
        fi
        echo "$spv"
    done
done
