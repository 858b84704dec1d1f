#!/usr/bin/env bash
# Builds the WebAssembly facade into web/pkg (wasm-bindgen --target web, then wasm-opt): the
# SIMD128 module (eigengait_wasm_bg.wasm) and a scalar one for browsers without SIMD
# (eigengait_wasm_scalar_bg.wasm, its own target dir so the two builds keep their caches). Both
# come from the same source with the same exports, so the one JavaScript glue loads either
# (checked below); the page picks by WebAssembly.validate (web/src/wasmurl.ts).
set -euo pipefail
cd "$(dirname "$0")/.."
OPT=(--enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext
  --enable-reference-types --enable-multivalue)
RUSTFLAGS="-C target-feature=+simd128" cargo build --quiet --release \
  --manifest-path rust/Cargo.toml -p eigengait-wasm --target wasm32-unknown-unknown
wasm-bindgen --target web --out-dir web/pkg \
  rust/target/wasm32-unknown-unknown/release/eigengait_wasm.wasm
node_modules/.bin/wasm-opt -O3 "${OPT[@]}" --enable-simd \
  web/pkg/eigengait_wasm_bg.wasm -o web/pkg/eigengait_wasm_bg.wasm

RUSTFLAGS="" CARGO_TARGET_DIR=rust/target/wasm-scalar cargo build --quiet --release \
  --manifest-path rust/Cargo.toml -p eigengait-wasm --target wasm32-unknown-unknown
scalar=$(mktemp -d)
trap 'rm -rf "$scalar"' EXIT
wasm-bindgen --target web --out-dir "$scalar" \
  rust/target/wasm-scalar/wasm32-unknown-unknown/release/eigengait_wasm.wasm
if ! cmp -s "$scalar/eigengait_wasm.js" web/pkg/eigengait_wasm.js; then
  echo "build-wasm: the scalar build's JavaScript glue differs from the SIMD build's; one glue cannot load both" >&2
  exit 1
fi
node_modules/.bin/wasm-opt -O3 "${OPT[@]}" \
  "$scalar/eigengait_wasm_bg.wasm" -o web/pkg/eigengait_wasm_scalar_bg.wasm
