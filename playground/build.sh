#!/usr/bin/env bash
# Builds the compiler for the browser: the effectc-playground crate for wasm32-unknown-unknown
# (release), bound to JavaScript by wasm-bindgen, into target/playground-pkg/ (or $1), where
# `effectc playground -o DIR` finds it.
#
# Needs: rustup target add wasm32-unknown-unknown
#        cargo install wasm-bindgen-cli --version 0.2.130   (the wasm-bindgen crate's version)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-target/playground-pkg}"
want="0.2.130"
have="$(wasm-bindgen --version 2>/dev/null | awk '{print $2}' || true)"
if [ "$have" != "$want" ]; then
  echo "playground/build.sh: needs wasm-bindgen $want (found: ${have:-none}):" >&2
  echo "    cargo install wasm-bindgen-cli --version $want" >&2
  exit 1
fi
target_dir="${CARGO_TARGET_DIR:-target}"
# Panic messages carry source paths: the checkout's and cargo's folders are written relative,
# so the package names no absolute path of the machine that built it.
cargo_home="${CARGO_HOME:-$HOME/.cargo}"
export CARGO_ENCODED_RUSTFLAGS="--remap-path-prefix=$PWD=.$(printf '\x1f')--remap-path-prefix=$cargo_home=cargo"
cargo build -p effectc-playground --target wasm32-unknown-unknown --release
wasm-bindgen --target web --no-typescript --out-dir "$out" \
  "$target_dir/wasm32-unknown-unknown/release/effectc_playground.wasm"
ls -l "$out"
