#!/usr/bin/env bash
# Writes the seed corpora from the repository's own inputs: effect files, the bad-input corpus,
# the acceptance shaders and the demo scenes. Run from the repository root: fuzz/seed.sh
set -euo pipefail
c=fuzz/corpus
mkdir -p "$c/effect_ron" "$c/legalize" "$c/compile_shader" "$c/scene" "$c/wgsl_effect" "$c/spirv_effect"
for f in effects/*.ron tests/bad/*/effect.ron; do
    cp "$f" "$c/effect_ron/$(echo "$f" | tr / _)"
done
for f in tests/acceptance/*.vert tests/acceptance/*.frag tests/acceptance/*/*.vert tests/acceptance/*/*.frag effects/*.vert effects/*.frag tests/bad/*/shader.*; do
    [ -f "$f" ] || continue
    name=$(echo "$f" | tr / _)
    cp "$f" "$c/legalize/$name"
    # compile_shader's first byte picks the stage: even = vertex, odd = fragment.
    case "$f" in
        *.frag|*.fs) prefix='\x01' ;;
        *) prefix='\x00' ;;
    esac
    { printf "$prefix"; cat "$f"; } > "$c/compile_shader/$name"
done
# wgsl_effect's first byte picks the variant (odd: feature ENV).
for f in effects/wgsl/*.wgsl tests/bad/wgsl_*/effect.wgsl tests/bad/*/effect.wgsl; do
    [ -f "$f" ] || continue
    { printf '\x00'; cat "$f"; } > "$c/wgsl_effect/$(echo "$f" | tr / _)"
done
# spirv_effect's first byte: odd = the effect's fragment stage; even = a shader alone, bit 1 the
# stage. The seeds are the library compiled by glslangValidator, and the bad corpus's modules.
if command -v glslangValidator >/dev/null; then
    tmp=$(mktemp -d)
    root=$(pwd)
    for v in effects/*.vert; do
        n=$(basename "$v" .vert)
        (cd "$tmp" && glslangValidator -V -R --amb --aml -l "$root/$v" "$root/effects/$n.frag" >/dev/null) || continue
        { printf '\x01'; cat "$tmp/frag.spv"; } > "$c/spirv_effect/$n.frag"
        { printf '\x00'; cat "$tmp/vert.spv"; } > "$c/spirv_effect/$n.vert"
    done
    rm -rf "$tmp"
fi
for f in tests/bad/spirv_*/shader.*.spv; do
    [ -f "$f" ] || continue
    { printf '\x01'; cat "$f"; } > "$c/spirv_effect/$(echo "$f" | tr / _)"
done
for f in effects/scenes/*.ron; do
    cp "$f" "$c/scene/$(basename "$f")"
done
echo "seeded: $(ls "$c/effect_ron" | wc -l) effects, $(ls "$c/legalize" | wc -l) shaders, $(ls "$c/scene" | wc -l) scenes, $(ls "$c/wgsl_effect" | wc -l) WGSL and $(ls "$c/spirv_effect" | wc -l) SPIR-V stages"
