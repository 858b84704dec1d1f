#!/usr/bin/env bash
# `npm run bench`: figures, not tests. Each benchmark prints its own table.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build-wasm.sh
for b in bench/*.sh; do [ -f "$b" ] && bash "$b"; done
