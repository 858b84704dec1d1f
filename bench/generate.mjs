// Table 1 of the paper reproduced: generations, evaluations and seconds to reach 1,000 /
// 10,000 / 100,000 accepted individuals (paper defaults: n 20, alpha 2, threshold 0.01, GA),
// natively (the release CLI) and in WebAssembly under Node (web/pkg), beside the paper's
// Pentium M figures; then the direct sampler beside the GA on speed, spread and coverage.
// Each figure is the best of REPEATS runs on seeds 1..REPEATS. A benchmark, not a test.
// Usage: node bench/generate.mjs [--repeats R]   (needs web/pkg and rust/target/release/eigengait)
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { performance } from 'node:perf_hooks';

const root = new URL('..', import.meta.url);
const at = (p) => new URL(p, root).pathname;
const arg = process.argv.indexOf('--repeats');
const REPEATS = arg > 0 ? Number(process.argv[arg + 1]) : 3;
const TARGETS = [1000, 10000, 100000];
const PAPER = { 1000: [77, '34 s'], 10000: [787, '5 min 38 s'], 100000: [7698, '55 min 10 s'] };

const wasm = await import(at('web/pkg/eigengait_wasm.js'));
wasm.initSync({ module: readFileSync(at('web/pkg/eigengait_wasm_bg.wasm')) });
const model = new wasm.GaitModel(new Uint8Array(readFileSync(at('public/models/gait.egm'))));

function native(method, target, seed) {
  const out = execFileSync(
    at('rust/target/release/eigengait'),
    [
      'generate',
      '--model',
      at('public/models/gait.egm'),
      '--method',
      method,
      '--target',
      String(target),
      '--seed',
      String(seed),
    ],
    { encoding: 'utf8' },
  );
  return JSON.parse(out);
}

function inWasm(method, target, seed) {
  const t0 = performance.now();
  const g = new wasm.Generator(model, JSON.stringify({ method, target, seed }));
  while (!g.step(1 << 20));
  const seconds = (performance.now() - t0) / 1000;
  const r = JSON.parse(g.reportJson());
  g.free();
  return { ...r, seconds };
}

function best(run, method, target) {
  let b = null;
  for (let seed = 1; seed <= REPEATS; seed++) {
    const r = run(method, target, seed);
    if (!b || r.seconds < b.seconds) b = r;
  }
  return b;
}

const pad = (s, n) => String(s).padStart(n);
const secs = (s) => (s < 0.01 ? `${(s * 1000).toFixed(2)} ms` : `${s.toFixed(3)} s`);
const rate = (r) => `${(r.evaluations / r.seconds / 1e6).toFixed(2)} M/s`;

console.log(
  `Table 1 reproduced (GA, n 20, alpha 2, threshold 0.01; model: ${model.sampleCount} samples; best of ${REPEATS} seeds)`,
);
console.log(
  `${pad('target', 8)} | ${pad('paper gens', 10)} ${pad('paper time', 12)} | ${pad('gens', 5)} ${pad('evaluations', 11)} | ${pad('native', 10)} ${pad('evals/s', 10)} | ${pad('wasm', 10)} ${pad('evals/s', 10)} | ${pad('speed-up vs paper (wasm)', 24)}`,
);
const paperSeconds = { 1000: 34, 10000: 338, 100000: 3310 };
for (const t of TARGETS) {
  const n = best(native, 'ga', t),
    w = best(inWasm, 'ga', t);
  console.log(
    `${pad(t, 8)} | ${pad(PAPER[t][0], 10)} ${pad(PAPER[t][1], 12)} | ${pad(n.generations, 5)} ${pad(n.evaluations, 11)} | ${pad(secs(n.seconds), 10)} ${pad(rate(n), 10)} | ${pad(secs(w.seconds), 10)} ${pad(rate(w), 10)} | ${pad(Math.round(paperSeconds[t] / w.seconds).toLocaleString('en'), 24)}`,
  );
}

console.log(
  '\nDirect sampler beside the GA (100,000 accepted; spread = mean pairwise distance in sigma units, coverage = supports holding an individual)',
);
console.log(
  `${pad('method', 7)} | ${pad('evaluations', 11)} ${pad('accept', 7)} | ${pad('native', 10)} ${pad('wasm', 10)} | ${pad('spread', 7)} ${pad('covered', 9)}`,
);
for (const m of ['ga', 'direct']) {
  const n = best(native, m, 100000),
    w = best(inWasm, m, 100000);
  console.log(
    `${pad(m, 7)} | ${pad(n.evaluations, 11)} ${pad(n.acceptance_rate.toFixed(3), 7)} | ${pad(secs(n.seconds), 10)} ${pad(secs(w.seconds), 10)} | ${pad(n.mean_pairwise_distance.toFixed(2), 7)} ${pad(`${n.supports_covered}/${model.sampleCount}`, 9)}`,
  );
}
console.log(
  '(native seconds: generation only, as the CLI reports; wasm seconds: wall time of constructor + steps)',
);

// Baseline in the same run: the literal equations 6-9 (every rule, every dimension) in plain
// JavaScript against GaitModel.evaluate (the tiled search, no hint, no threshold) on the same
// 100,000 GA individuals; both must give the same Y.
{
  const g = new wasm.Generator(model, JSON.stringify({ target: 100000, seed: 1 }));
  while (!g.step(1 << 20));
  const xs = g.scores();
  g.free();
  const summary = JSON.parse(model.summaryJson());
  const m = model.sampleCount,
    n = 20,
    alpha = 2;
  const a = summary.scores.map((row) => row.slice(0, n));
  const w = summary.sigma.slice(0, n).map((s) => alpha * s);
  const literal = (off) => {
    let y = 0;
    for (let j = 0; j < m; j++) {
      let mu = 1;
      for (let i = 0; i < n; i++) {
        const d = Math.abs(xs[off + i] - a[j][i]);
        mu = Math.min(mu, d >= w[i] ? 0 : 1 - d / w[i]);
      }
      y = Math.max(y, mu);
    }
    return y;
  };
  const count = xs.length / n;
  let t0 = performance.now();
  const lit = new Float64Array(count);
  for (let v = 0; v < count; v++) lit[v] = literal(v * n);
  const tLit = (performance.now() - t0) / 1000;
  t0 = performance.now();
  const fast = model.evaluate(xs, alpha, n);
  const tFast = (performance.now() - t0) / 1000;
  let worst = 0;
  for (let v = 0; v < count; v++) worst = Math.max(worst, Math.abs(fast[2 * v] - lit[v]));
  console.log(
    `\nEvaluation baseline (${count.toLocaleString('en')} GA individuals, n 20, ${m} rules): literal eqs. 6-9 in JS ${secs(tLit)} ` +
      `(${(count / tLit / 1e6).toFixed(2)} M/s); GaitModel.evaluate ${secs(tFast)} (${(count / tFast / 1e6).toFixed(2)} M/s); largest |Y difference| ${worst.toExponential(1)}`,
  );
}
