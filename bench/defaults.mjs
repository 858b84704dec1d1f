// Which GA defaults teach: for each population N and alpha, the run the app makes (target 500,
// seed 1, the app's other defaults) and what a teacher would see of it: generations, Y mean,
// spread, and the naturalness figures of 32 individuals spread through the set (as the app's
// quality box measures them). A measurement, not a test; results in docs/figures-ga.md.
// Usage: node bench/defaults.mjs [N,N,...] [alpha,alpha,...]   (needs web/pkg)
//        node bench/defaults.mjs blend   the walk-run blend's GA start (target 2,000) instead
import { readFileSync } from 'node:fs';

const root = new URL('..', import.meta.url);
const at = (p) => new URL(p, root).pathname;
const wasm = await import(at('web/pkg/eigengait_wasm.js'));
wasm.initSync({ module: readFileSync(at('web/pkg/eigengait_wasm_bg.wasm')) });
const model = new wasm.GaitModel(new Uint8Array(readFileSync(at('public/models/gait.egm'))));

if (process.argv[2] === 'blend') {
  // Y mean and share of run winners of the GA with a blend, beside the plain GA, per N.
  const runs = JSON.parse(model.summaryJson()).samples.map((x) => x.label === 'run');
  console.log('| N | b | generations | evaluations | Y mean | run winners |');
  console.log('| ---: | ---: | ---: | ---: | ---: | ---: |');
  for (const population of [1024, 128]) {
    for (const blend of [null, 0, 0.5, 1]) {
      const gen = new wasm.Generator(
        model,
        JSON.stringify({ target: 2000, seed: 1, blend, population }),
      );
      while (!gen.step(4000)) {}
      const y = gen.y();
      const sample = gen.sample();
      const r = JSON.parse(gen.reportJson());
      const mean = y.reduce((s, v) => s + v, 0) / y.length;
      const run = [...sample].filter((j) => runs[j]).length / sample.length;
      console.log(
        `| ${population} | ${blend ?? 'none'} | ${r.generations} | ${r.evaluations} | ${mean.toFixed(2)} | ${run.toFixed(2)} |`,
      );
      gen.free();
    }
  }
  process.exit(0);
}

const list = (s, d) => (s ? s.split(',').map(Number) : d);
const populations = list(process.argv[2], [64, 128, 256, 512, 1024]);
const alphas = list(process.argv[3], [0.5, 1, 2, 4]);
const TARGET = 500;
const MEASURED = 32;
const mean = (xs) => xs.reduce((s, v) => s + v, 0) / Math.max(1, xs.length);

console.log(
  '| N | alpha | generations | evaluations | Y mean | bred (after gen. 0) | spread (sigma) | distance to winner (sigma) | range excess (deg) | penetration (cm) | sliding (cm) |',
);
console.log('|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|');
for (const population of populations) {
  for (const alpha of alphas) {
    const params = {
      method: 'ga',
      target: TARGET,
      seed: 1,
      alpha,
      threshold: 0.01,
      dims: 20,
      population,
    };
    const gen = new wasm.Generator(model, JSON.stringify(params));
    // The first step is generation 0 alone, as the app's worker does it.
    gen.step(1);
    const first = gen.accepted;
    while (!gen.step(4000)) {}
    const r = JSON.parse(gen.reportJson());
    const y = gen.y();
    const scores = gen.scores();
    const sample = gen.sample();
    const n = y.length;
    const figs = [];
    for (let c = 0; c < MEASURED; c++) {
      const i = Math.floor(((c + 0.5) * n) / MEASURED);
      const s = sample[i];
      figs.push(
        JSON.parse(
          model.metricsJson(scores.slice(i * 20, (i + 1) * 20), s, s >= 0 ? 'sample' : 'mean'),
        ),
      );
    }
    console.log(
      `| ${population} | ${alpha} | ${r.generations} | ${r.evaluations} | ${mean([...y]).toFixed(2)} | ${n - first} | ${r.mean_pairwise_distance.toFixed(2)} | ${r.mean_distance_to_winner.toFixed(2)} | ${mean(figs.map((f) => f.range_excess_deg)).toFixed(2)} | ${mean(figs.map((f) => f.penetration_cm)).toFixed(2)} | ${mean(figs.map((f) => f.sliding_cm)).toFixed(2)} |`,
    );
    gen.free();
  }
}
