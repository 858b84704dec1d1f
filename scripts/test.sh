#!/usr/bin/env bash
# `npm test`: every test. Formatting and lint first (scripts/lint.sh, fast), then Rust (cargo
# test), the model rebuilt from ../shared/data and compared with the committed one, vitest (real
# WebAssembly under Node), Playwright in Chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --browser
bash scripts/build-wasm.sh

bash scripts/lint.sh

echo "== cargo test"
cargo test --release --manifest-path rust/Cargo.toml --workspace 2>&1

echo "== model rebuilt from the raw data"
if [ -d ../shared/data/cmu ]; then
  tmp=$(mktemp -d)
  cargo run --quiet --release --manifest-path rust/Cargo.toml --bin eigengait -- \
    model build --data ../shared/data/cmu --out "$tmp/model.egm"
  if ! cmp -s "$tmp/model.egm" public/models/gait.egm; then
    echo "FAIL: the model rebuilt from ../shared/data/cmu differs from public/models/gait.egm;"
    echo "      run: cargo run --release --manifest-path rust/Cargo.toml --bin eigengait -- model build"
    exit 1
  fi
  echo "model: rebuilt model is byte-identical to public/models/gait.egm"
else
  echo "SKIPPED: ../shared/data/cmu is absent, so the committed model was not rebuilt and compared"
fi

echo "== vitest"
# The wasm-vs-CLI tests run the native binary on the same seed.
cargo build --quiet --release --manifest-path rust/Cargo.toml --bin eigengait
node_modules/.bin/vitest run

echo "== playwright"
node_modules/.bin/vite build --logLevel warn
node_modules/.bin/playwright test
