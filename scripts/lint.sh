#!/usr/bin/env bash
# `npm run lint` (and the first step of `npm test`): formatting and lint of everything, Rust and
# TypeScript, failing on the first finding. Fix formatting with
#   cargo fmt --all --manifest-path rust/Cargo.toml   and   node_modules/.bin/biome check --write
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo fmt --check"
cargo fmt --all --manifest-path rust/Cargo.toml --check

echo "== biome check (format and lint: web/src, tests, bench, configs)"
node_modules/.bin/biome check

echo "== tsc (strict, no unused locals or parameters)"
if [ ! -f web/pkg/eigengait_wasm.d.ts ]; then
  echo "FAIL: web/pkg is missing; the TypeScript types of the wasm module come from it: run bash scripts/build-wasm.sh"
  exit 1
fi
node_modules/.bin/tsc -p tsconfig.json

echo "== cargo clippy (every crate and target, warnings are errors)"
# The release profile, like cargo test --release: one target/release tree for both.
cargo clippy --quiet --release --manifest-path rust/Cargo.toml --workspace --all-targets -- -D warnings

echo "== cargo clippy for WebAssembly (the SIMD and the scalar build compile different kernels)"
# The same flags and target folders as scripts/build-wasm.sh, so its caches serve both.
RUSTFLAGS="-C target-feature=+simd128" cargo clippy --quiet --release \
  --manifest-path rust/Cargo.toml -p eigengait-wasm -p eigengait-core \
  --target wasm32-unknown-unknown -- -D warnings
RUSTFLAGS="" CARGO_TARGET_DIR=rust/target/wasm-scalar cargo clippy --quiet --release \
  --manifest-path rust/Cargo.toml -p eigengait-wasm -p eigengait-core \
  --target wasm32-unknown-unknown -- -D warnings
