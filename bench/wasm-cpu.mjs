// Generation in WebAssembly alone, as CPU time (steadier than wall time on a loaded machine):
// GA and direct sampler, 100,000 accepted, seeds 1-5, ROUNDS times, from each build of web/pkg
// given, the median and fastest per build. Give both builds to one process (seeds alternated
// build by build, so a change in the load falls on both alike; separate processes here ran at
// one of two speeds about 1.3-1.5x apart), and run it in both orders:
//   ROUNDS=3 node bench/wasm-cpu.mjs web/pkg OLD/web/pkg; ROUNDS=3 node bench/wasm-cpu.mjs OLD/web/pkg web/pkg
// A benchmark, not a test. ROUNDS=2 by default.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { loadavg } from 'node:os';

const MODEL = new URL('../public/models/gait.egm', import.meta.url).pathname;
const ROUNDS = Number(process.env.ROUNDS ?? 2);
const dirs = process.argv.slice(2).map((d) => resolve(d));
if (dirs.length === 0) {
  console.error('usage: node bench/wasm-cpu.mjs PKG_DIR [PKG_DIR...]');
  process.exit(2);
}

async function load(dir) {
  const wasm = await import(`${dir}/eigengait_wasm.js`);
  wasm.initSync({ module: readFileSync(`${dir}/eigengait_wasm_bg.wasm`) });
  return { wasm, model: new wasm.GaitModel(new Uint8Array(readFileSync(MODEL))) };
}

/** CPU ms of the process through the constructor and the steps of one run. */
function cpuMs({ wasm, model }, method, seed) {
  const t0 = process.cpuUsage();
  const g = new wasm.Generator(model, JSON.stringify({ method, target: 100000, seed }));
  while (!g.step(1 << 20));
  const t = process.cpuUsage(t0);
  g.free();
  return (t.user + t.system) / 1000;
}

const builds = [];
for (const d of dirs) builds.push(await load(d));
for (const method of ['ga', 'direct']) {
  const runs = builds.map(() => []);
  for (let r = 0; r < ROUNDS; r++)
    for (let seed = 1; seed <= 5; seed++)
      for (const [i, b] of builds.entries()) runs[i].push(cpuMs(b, method, seed));
  const cells = runs.map((xs, i) => {
    const s = [...xs].sort((a, b) => a - b);
    return `${dirs[i]}: median ${s[Math.floor(s.length / 2)].toFixed(1)} ms (fastest ${s[0].toFixed(1)})`;
  });
  console.log(
    `${method} (100,000, CPU ms, load ${loadavg()[0].toFixed(1)}) | ${cells.join(' | ')}`,
  );
}
