#!/usr/bin/env bash
# Model load time in WebAssembly (see bench/model-wasm.mjs). Run by `npm run bench`.
set -euo pipefail
cd "$(dirname "$0")/.."
node bench/model-wasm.mjs
