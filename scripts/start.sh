#!/usr/bin/env bash
# `npm start`: installs what is missing, builds the WebAssembly module, serves the app.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build-wasm.sh
echo "Eigengait: open http://localhost:5173/"
exec node_modules/.bin/vite --port 5173 "$@"
