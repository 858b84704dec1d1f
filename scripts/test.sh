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
  # The three model kinds the app offers (docs/figures-model.md says why these parameters).
  for kind in "gait:--features time" "gait-fourier:--features fourier --harmonics 8" \
    "gait-wavelet:--features wavelet --wavelet db2 --levels 5"; do
    name=${kind%%:*}
    # shellcheck disable=SC2086 # the flags are meant to split
    cargo run --quiet --release --manifest-path rust/Cargo.toml --bin eigengait -- \
      model build --data ../shared/data/cmu --out "$tmp/$name.egm" ${kind#*:} > /dev/null
    if ! cmp -s "$tmp/$name.egm" "public/models/$name.egm"; then
      echo "FAIL: the model rebuilt from ../shared/data/cmu differs from public/models/$name.egm;"
      echo "      run: cargo run --release --manifest-path rust/Cargo.toml --bin eigengait -- model build --out public/models/$name.egm ${kind#*:}"
      exit 1
    fi
    echo "model: rebuilt model is byte-identical to public/models/$name.egm"
  done
else
  echo "SKIPPED: ../shared/data/cmu is absent, so the committed models were not rebuilt and compared"
fi

echo "== vitest"
# The wasm-vs-CLI tests run the native binary on the same seed.
cargo build --quiet --release --manifest-path rust/Cargo.toml --bin eigengait
node_modules/.bin/vitest run

echo "== playwright"
node_modules/.bin/vite build --logLevel warn
node_modules/.bin/playwright test
