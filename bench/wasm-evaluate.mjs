// The evaluation alone in WebAssembly: GaitModel.evaluate (alpha 2, 20 dims) on the 100,000
// individuals of one run (METHOD=ga by default, or direct; seed 1), ns per evaluation, median and
// fastest of 15 repeats per build, with every build given loaded into this one process and the
// repeats alternated build by build (separate Node processes here run at one of two speeds, about
// 1.5x apart). Checks that every build gives the first build's evaluations bit for bit.
// It keeps the exported call's own check and allocation per vector, which the samplers do not pay.
//   node bench/wasm-evaluate.mjs web/pkg OLD/web/pkg
// A benchmark, not a test.
import { readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { resolve } from 'node:path';

const MODEL = new URL('../public/models/gait.egm', import.meta.url).pathname;
const METHOD = process.env.METHOD ?? 'ga';
const REPEATS = 15;
const dirs = process.argv.slice(2).map((d) => resolve(d));
if (dirs.length === 0) {
  console.error('usage: node bench/wasm-evaluate.mjs PKG_DIR [PKG_DIR...]');
  process.exit(2);
}
const bytes = new Uint8Array(readFileSync(MODEL));
const builds = [];
for (const d of dirs) {
  const wasm = await import(`${d}/eigengait_wasm.js`);
  wasm.initSync({ module: readFileSync(`${d}/eigengait_wasm_bg.wasm`) });
  builds.push({ d, wasm, model: new wasm.GaitModel(bytes) });
}
const g = new builds[0].wasm.Generator(
  builds[0].model,
  JSON.stringify({ method: METHOD, target: 100000, seed: 1 }),
);
while (!g.step(1 << 20));
const xs = g.scores();
g.free();
const n = xs.length / 20;
const ns = builds.map(() => []);
let first = null;
for (let r = 0; r < REPEATS; r++)
  for (const [i, b] of builds.entries()) {
    const t0 = process.cpuUsage();
    const out = b.model.evaluate(xs, 2, 20);
    const t = process.cpuUsage(t0);
    ns[i].push(((t.user + t.system) * 1000) / n);
    first ??= out;
    if (out.length !== first.length || out.some((v, k) => v !== first[k]))
      throw new Error(`${b.d}: evaluations differ from ${dirs[0]}'s`);
  }
const cells = ns.map((xs, i) => {
  const s = [...xs].sort((a, b) => a - b);
  return `${dirs[i]}: median ${s[s.length >> 1].toFixed(1)} ns (fastest ${s[0].toFixed(1)})`;
});
console.log(
  `evaluate, ${METHOD} individuals (${n}, CPU ns each, load ${loadavg()[0].toFixed(1)}) | ${cells.join(' | ')}`,
);
