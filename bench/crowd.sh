#!/usr/bin/env bash
# The crowd benchmark (called by `npm run bench`): instanced GPU crowd vs one SkinnedMesh per
# character, 500 / 2,000 / 10,000 characters with distinct gaits; then the time to first crowd
# on page load (bench/first-crowd.mjs). Uses the real model when
# web/pkg and public/models/gait.egm exist, else the synthetic stand-in (it says which).
set -euo pipefail
cd "$(dirname "$0")/.."
model=synthetic
if [ -f web/pkg/eigengait_wasm.js ] && [ -f public/models/gait.egm ]; then model=real; fi
echo "== crowd benchmark ($model model)"
node bench/crowd-check.mjs "model=$model"
node bench/crowd.mjs "model=$model" "$@"
# Time to first crowd on page load (the built app; vite build first).
node_modules/.bin/vite build --logLevel error
node bench/first-crowd.mjs
