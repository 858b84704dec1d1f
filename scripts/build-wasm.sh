#!/usr/bin/env bash
# Builds the WebAssembly facade into web/pkg (wasm-bindgen --target web, then wasm-opt).
set -euo pipefail
cd "$(dirname "$0")/.."
RUSTFLAGS="-C target-feature=+simd128" cargo build --quiet --release \
  --manifest-path rust/Cargo.toml -p eigengait-wasm --target wasm32-unknown-unknown
wasm-bindgen --target web --out-dir web/pkg \
  rust/target/wasm32-unknown-unknown/release/eigengait_wasm.wasm
node_modules/.bin/wasm-opt -O3 --enable-bulk-memory --enable-nontrapping-float-to-int \
  --enable-sign-ext --enable-reference-types --enable-multivalue --enable-simd \
  web/pkg/eigengait_wasm_bg.wasm -o web/pkg/eigengait_wasm_bg.wasm
