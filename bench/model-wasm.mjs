// Load time of the committed model in WebAssembly under Node (the bar: under 50 ms), beside a
// baseline that only copies the file's bytes into wasm-sized memory. A benchmark, not a test.
// Usage: node bench/model-wasm.mjs [MODEL]   (default public/models/gait.egm; needs web/pkg from
// scripts/build-wasm.sh). A Fourier or wavelet model maps its coefficients back on load.
import { readFileSync } from 'node:fs';
import { performance } from 'node:perf_hooks';

const root = new URL('..', import.meta.url);
const at = (p) => new URL(p, root).pathname;
const wasm = await import(at('web/pkg/eigengait_wasm.js'));
wasm.initSync({ module: readFileSync(at('web/pkg/eigengait_wasm_bg.wasm')) });
const bytes = new Uint8Array(readFileSync(process.argv[2] ?? at('public/models/gait.egm')));

const RUNS = 30;
const median = (xs) => xs.sort((a, b) => a - b)[xs.length >> 1];
const load = [];
const copy = [];
for (let i = 0; i < RUNS; i++) {
  let t0 = performance.now();
  const c = new Uint8Array(bytes.length);
  c.set(bytes);
  copy.push(performance.now() - t0);
  t0 = performance.now();
  const model = new wasm.GaitModel(bytes);
  load.push(performance.now() - t0);
  model.free();
}
console.log(`== model load in WebAssembly (${bytes.length} bytes, median of ${RUNS})`);
console.log(
  `new GaitModel(bytes): ${median(load).toFixed(2)} ms   (bar: 50 ms; first load ${load[0].toFixed(2)} ms)`,
);
console.log(`baseline, copying the bytes: ${median(copy).toFixed(3)} ms`);
