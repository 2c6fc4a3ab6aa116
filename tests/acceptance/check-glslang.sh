#!/bin/sh
# Validate every acceptance shader (excluding rejected/) with glslangValidator
# in plain validation mode. Stage comes from the extension; .vs/.fs are not
# known to glslang, so they get an explicit -S. Files without a #version line
# are validated twice: as glslang's default (ES 1.00) and with -d (desktop 1.10),
# because classic desktop drivers read them as GLSL 1.10. Vulkan GLSL files (vk*) are
# validated with -V (Vulkan semantics), since plain validation refuses descriptor sets.
GLSLANG=${GLSLANG:-glslangValidator}
dir=$(cd "$(dirname "$0")" && pwd)
pass=0
fail=0

check() { # file, extra args...
    f=$1; shift
    if out=$("$GLSLANG" "$@" "$f" 2>&1); then
        pass=$((pass + 1))
    else
        fail=$((fail + 1))
        echo "FAIL: $(basename "$f") $*"
        echo "$out" | sed 's/^/    /'
    fi
}

for f in "$dir"/*.vert "$dir"/*.frag "$dir"/*.vs "$dir"/*.fs; do
    [ -e "$f" ] || continue
    case $f in
        *.vs) stage="-S vert" ;;
        *.fs) stage="-S frag" ;;
        *)    stage="" ;;
    esac
    if [ "${f##*/vk}" != "$f" ]; then
        # Vulkan GLSL (vk450_*, vk460_*): validated with Vulkan's rules, SPIR-V discarded.
        check "$f" $stage -V -o /dev/null
    elif grep -q '^[[:space:]]*#[[:space:]]*version' "$f"; then
        check "$f" $stage
    else
        check "$f" $stage
        if out=$("$GLSLANG" -d $stage "$f" 2>&1); then :; else
            fail=$((fail + 1)); pass=$((pass - 1))
            echo "FAIL: $(basename "$f") -d (desktop 1.10)"
            echo "$out" | sed 's/^/    /'
        fi
    fi
done

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
