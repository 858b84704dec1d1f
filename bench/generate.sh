#!/usr/bin/env bash
# Table 1 reproduced, native and WebAssembly (see bench/generate.mjs). Run by `npm run bench`.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --quiet --release --manifest-path rust/Cargo.toml --bin eigengait
node bench/generate.mjs "$@"
