#!/usr/bin/env bash
# Writes the seed corpora from the repository's own inputs: effect files, the bad-input corpus,
# the acceptance shaders and the demo scenes. Run from the repository root: fuzz/seed.sh
set -euo pipefail
c=fuzz/corpus
mkdir -p "$c/effect_ron" "$c/legalize" "$c/compile_shader" "$c/scene"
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
for f in effects/scenes/*.ron; do
    cp "$f" "$c/scene/$(basename "$f")"
done
echo "seeded: $(ls "$c/effect_ron" | wc -l) effects, $(ls "$c/legalize" | wc -l) shaders, $(ls "$c/scene" | wc -l) scenes"
