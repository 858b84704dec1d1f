// Table 1 of the paper reproduced: generations, evaluations and seconds to reach 1,000 /
// 10,000 / 100,000 accepted individuals (paper defaults: n 20, alpha 2, threshold 0.01, GA),
// natively (the release CLI, one thread and every core) and in WebAssembly under Node
// (web/pkg, one thread), beside the paper's Pentium M figures and the figures this project
// printed before issue 12 (docs/figures-ga.md); then the direct sampler beside the GA, and the
// native thread scaling with a check that every thread count gives the same set.
// Each figure is the median of REPEATS runs on seeds 1..REPEATS, with the range.
// A benchmark, not a test. Usage: node bench/generate.mjs [--repeats R] [--threads 1,2]
//   --threads LIST: only the thread scaling, at those thread counts.
//   BASELINE_CLI=path/to/an/older/eigengait BASELINE_PKG=path/to/its/web/pkg: time that build too,
//   in the same run, side by side (its own seeds' sets, so evaluations may differ).
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { cpus, loadavg, tmpdir } from 'node:os';
import { join } from 'node:path';
import { performance } from 'node:perf_hooks';

const root = new URL('..', import.meta.url);
const at = (p) => new URL(p, root).pathname;
const arg = process.argv.indexOf('--repeats');
const REPEATS = arg > 0 ? Number(process.argv[arg + 1]) : 5;
const TARGETS = [1000, 10000, 100000];
const PAPER = { 1000: [77, '34 s'], 10000: [787, '5 min 38 s'], 100000: [7698, '55 min 10 s'] };
// What docs/figures-ga.md printed before issue 12 (best of 3 seeds, same machine kind).
const OLD = { 1000: [0.00077, 0.0014], 10000: [0.0091, 0.016], 100000: [0.075, 0.156] };
// What it printed after issue 12's first round (f32 screen natively, tiled f64 in wasm; median
// of 5 seeds at load average 10.6): native 1 thread, wasm.
const ROUND1 = { 1000: [0.0005, 0.0009], 10000: [0.014, 0.0214], 100000: [0.089, 0.235] };
const MODEL = at('public/models/gait.egm');
const CORES = cpus().length;

async function loadWasm(dir) {
  const wasm = await import(join(dir, 'eigengait_wasm.js'));
  wasm.initSync({ module: readFileSync(join(dir, 'eigengait_wasm_bg.wasm')) });
  return { wasm, model: new wasm.GaitModel(new Uint8Array(readFileSync(MODEL))) };
}
const mine = await loadWasm(at('web/pkg'));
const base = process.env.BASELINE_PKG ? await loadWasm(process.env.BASELINE_PKG) : null;
const { wasm, model } = mine;

function native(method, target, seed, threads, cli = at('rust/target/release/eigengait'), out) {
  const args = ['generate', '--model', MODEL, '--method', method, '--target', String(target)];
  args.push('--seed', String(seed));
  if (threads) args.push('--threads', String(threads));
  if (out) args.push('--out', out);
  return JSON.parse(execFileSync(cli, args, { encoding: 'utf8' }));
}

function inWasm(method, target, seed, { wasm, model } = mine) {
  const t0 = performance.now();
  const g = new wasm.Generator(model, JSON.stringify({ method, target, seed }));
  while (!g.step(1 << 20));
  const seconds = (performance.now() - t0) / 1000;
  const r = JSON.parse(g.reportJson());
  g.free();
  return { ...r, seconds };
}

/** Median run of REPEATS (seeds 1..REPEATS), with the fastest and slowest seconds. */
function median(run) {
  const rs = [];
  for (let seed = 1; seed <= REPEATS; seed++) rs.push(run(seed));
  rs.sort((a, b) => a.seconds - b.seconds);
  return { ...rs[Math.floor(rs.length / 2)], min: rs[0].seconds, max: rs.at(-1).seconds };
}

const pad = (s, n) => String(s).padStart(n);
const secs = (s) => (s < 0.1 ? `${(s * 1000).toFixed(1)} ms` : `${s.toFixed(3)} s`);
const spread = (r) => `${secs(r.seconds)} (${secs(r.min)}-${secs(r.max)})`;

/** Thread scaling natively (100,000 accepted): for each seed every thread count in turn (so a
 * change in the machine's load falls on all of them alike), the median per count, and whether
 * seed 1 gives the same set file on every count; with BASELINE_CLI, that build's too. */
function scaling(counts) {
  const dir = mkdtempSync(join(tmpdir(), 'eg-threads-'));
  const clis = [['this build', at('rust/target/release/eigengait')]];
  if (process.env.BASELINE_CLI) clis.push(['baseline build', process.env.BASELINE_CLI]);
  console.log(
    `\nThread scaling natively (100,000 accepted, median of ${REPEATS} seeds, interleaved; seed 1 for the set check; ${CORES} cores on this machine, load average ${loadavg()[0].toFixed(1)})`,
  );
  console.log(
    `${pad('method', 7)} | ${pad('build', 14)} | ${counts.map((c) => pad(`${c} thread${c > 1 ? 's' : ''}`, 24)).join(' ')} | same set for every count`,
  );
  for (const m of ['ga', 'direct']) {
    for (const [name, cli] of clis) {
      const runs = counts.map(() => []);
      for (let seed = 1; seed <= REPEATS; seed++)
        for (const [i, c] of counts.entries())
          runs[i].push(native(m, 100000, seed, c, cli).seconds);
      const med = runs.map((r) => r.sort((a, b) => a - b)[Math.floor(r.length / 2)]);
      const cells = med.map((t) => pad(`${secs(t)} x${(med[0] / t).toFixed(2)}`, 24));
      const sets = counts.map((c) => {
        const out = join(dir, `${m}-${c}.json`);
        native(m, 100000, 1, c, cli, out);
        return readFileSync(out, 'utf8');
      });
      console.log(
        `${pad(m, 7)} | ${pad(name, 14)} | ${cells.join(' ')} | ${sets.every((x) => x === sets[0])}`,
      );
    }
  }
  console.log(
    `(x: speed-up over 1 thread; this machine has ${CORES} cores, shared with whatever else runs on it (load average ${loadavg()[0].toFixed(1)}), so a second thread shows at most what a free second core gives and more threads than cores only share them)`,
  );
}

// --threads 1,2: the thread scaling alone (for a quiet machine), at those counts.
const only = process.argv.indexOf('--threads');
if (only > 0) {
  scaling(process.argv[only + 1].split(',').map(Number));
  process.exit(0);
}

console.log(
  `Table 1 reproduced (GA, n 20, alpha 2, threshold 0.01; model: ${model.sampleCount} samples; median of ${REPEATS} seeds, range in brackets; ${CORES} cores, load average ${loadavg()[0].toFixed(1)})`,
);
console.log(
  `${pad('target', 7)} | ${pad('paper gens', 10)} ${pad('paper time', 11)} | ${pad('gens', 4)} ${pad('evals', 7)} | ${pad('native 1 thread', 26)} ${pad(`native ${CORES} threads`, 26)} | ${pad('wasm', 26)} | ${pad('before: native, wasm', 20)} | ${pad('first round: native, wasm', 25)}${base ? ` | ${pad('baseline build: native, wasm (same run)', 44)}` : ''}`,
);
for (const t of TARGETS) {
  const one = median((s) => native('ga', t, s, 1));
  const all = median((s) => native('ga', t, s, CORES));
  const w = median((s) => inWasm('ga', t, s));
  let b = '';
  if (base) {
    const bn = median((s) => native('ga', t, s, 0, process.env.BASELINE_CLI));
    const bw = median((s) => inWasm('ga', t, s, base));
    b = ` | ${pad(spread(bn), 22)} ${pad(spread(bw), 21)}`;
  }
  console.log(
    `${pad(t, 7)} | ${pad(PAPER[t][0], 10)} ${pad(PAPER[t][1], 11)} | ${pad(one.generations, 4)} ${pad(one.evaluations, 7)} | ${pad(spread(one), 26)} ${pad(spread(all), 26)} | ${pad(spread(w), 26)} | ${pad(`${secs(OLD[t][0])}, ${secs(OLD[t][1])}`, 20)} | ${pad(`${secs(ROUND1[t][0])}, ${secs(ROUND1[t][1])}`, 25)}${b}`,
  );
}

console.log(
  '\nDirect sampler beside the GA (100,000 accepted; spread = mean pairwise distance in sigma units, coverage = supports holding an individual)',
);
console.log(
  `${pad('method', 7)} | ${pad('evals', 7)} ${pad('accept', 6)} | ${pad('native 1 thread', 26)} ${pad('wasm', 26)}${base ? ` | ${pad('baseline build: native, wasm', 44)}` : ''} | ${pad('spread', 6)} ${pad('covered', 7)}`,
);
for (const m of ['ga', 'direct']) {
  const n = median((s) => native(m, 100000, s, 1)),
    w = median((s) => inWasm(m, 100000, s));
  let b = '';
  if (base) {
    const bn = median((s) => native(m, 100000, s, 0, process.env.BASELINE_CLI));
    const bw = median((s) => inWasm(m, 100000, s, base));
    b = ` | ${pad(spread(bn), 22)} ${pad(spread(bw), 21)}`;
  }
  console.log(
    `${pad(m, 7)} | ${pad(n.evaluations, 7)} ${pad(n.acceptance_rate.toFixed(3), 6)} | ${pad(spread(n), 26)} ${pad(spread(w), 26)}${b} | ${pad(n.mean_pairwise_distance.toFixed(2), 6)} ${pad(`${n.supports_covered}/${model.sampleCount}`, 7)}`,
  );
}
console.log(
  '(native seconds: generation only, as the CLI reports; wasm seconds: wall time of constructor + steps)',
);

scaling([...new Set([1, 2, 4, CORES])].sort((a, b) => a - b));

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
