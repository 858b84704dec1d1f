// Time to first crowd on page load (called by bench/crowd.sh): the built app (dist/, vite
// preview) opened in headless Chromium, fresh browser each run; the page's performance marks
// (web/src/main.ts) give when the model file had arrived, the WebAssembly module and model were
// ready on the page, the page had built its views, the worker was ready (it starts with the
// page's script and compiles its module meanwhile; it gets the model after the page checked it),
// the first generation's result was in and the first frame showing it was drawn, in ms since
// navigation start. Each phase is also given as a step from the mark it waits for (the first
// result waits for both the views and the worker). Median of the runs (range in brackets).
// Usage: node bench/first-crowd.mjs [runs=5] [rounds=1] [query=target=500]   (needs `vite build`)
//   FIRST_CROWD_DIST=dir serves another build instead of dist/;
//   FIRST_CROWD_BASELINE=dir also loads that build (a baseline's dist), interleaved with this one:
//   each round loads `runs` pages of one, then of the other, alternating which goes first.
import { spawn } from 'node:child_process';
import { launch } from './crowd-lib.mjs';

const args = Object.fromEntries(process.argv.slice(2).map((a) => a.split('=')));
const RUNS = Number(args.runs ?? 5);
const ROUNDS = Number(args.rounds ?? 1);
const QUERY = args.query ?? '';
const PORT = Number(process.env.FIRST_CROWD_PORT ?? 5186);
/** Each mark and the mark its step is counted from (null: navigation start). */
const MARKS = [
  ['model-fetched', null],
  ['wasm-ready', 'model-fetched'],
  ['views-built', 'wasm-ready'],
  ['worker-ready', 'wasm-ready'],
  ['first-result', ['views-built', 'worker-ready']],
  ['first-frame', 'first-result'],
];
const BUILDS = [
  { name: 'this build', dir: process.env.FIRST_CROWD_DIST ?? null },
  ...(process.env.FIRST_CROWD_BASELINE
    ? [{ name: 'baseline', dir: process.env.FIRST_CROWD_BASELINE }]
    : []),
];

async function serve(dir) {
  const server = spawn(
    'node_modules/.bin/vite',
    [
      'preview',
      '--port',
      String(PORT),
      '--strictPort',
      '--logLevel',
      'warn',
      ...(dir ? ['--outDir', dir] : []),
    ],
    { stdio: ['ignore', 'inherit', 'inherit'] },
  );
  const url = `http://127.0.0.1:${PORT}/`;
  for (let k = 0; k < 100; k++) {
    try {
      if ((await fetch(url)).ok) break;
    } catch {
      /* not up yet */
    }
    await new Promise((r) => setTimeout(r, 200));
  }
  return {
    url,
    stop: () =>
      new Promise((resolve) => {
        server.once('exit', resolve);
        server.kill('SIGTERM');
      }),
  };
}

async function load(url) {
  const { browser, page } = await launch({ width: 640, height: 400 });
  try {
    await page.goto(`${url}${QUERY ? `?${QUERY}` : ''}`, { waitUntil: 'domcontentloaded' });
    await page.waitForFunction(
      () => performance.getEntriesByName('eigengait:first-frame').length > 0,
      null,
      { timeout: 120000 },
    );
    return await page.evaluate(
      (marks) =>
        Object.fromEntries(
          marks.map((m) => [m, performance.getEntriesByName(`eigengait:${m}`)[0].startTime]),
        ),
      MARKS.map(([m]) => m),
    );
  } finally {
    await browser.close();
  }
}

const rows = BUILDS.map(() => []);
for (let round = 0; round < ROUNDS; round++) {
  const order = BUILDS.map((_, b) => b);
  if (round % 2 === 1) order.reverse();
  for (const b of order) {
    const server = await serve(BUILDS[b].dir);
    try {
      for (let r = 0; r < RUNS; r++) rows[b].push(await load(server.url));
    } finally {
      await server.stop();
    }
  }
}

const med = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
const from = (row, prev) =>
  prev === null ? 0 : Array.isArray(prev) ? Math.max(...prev.map((p) => row[p])) : row[prev];
const n = RUNS * ROUNDS;
console.log(
  `Time to first crowd (ms since navigation; median of ${n} page loads${ROUNDS > 1 ? ` in ${ROUNDS} interleaved rounds` : ''}, range in brackets${QUERY ? `; ?${QUERY}` : ''})`,
);
const cell = (v) =>
  `${med(v).toFixed(0).padStart(6)} (${Math.min(...v).toFixed(0)}-${Math.max(...v).toFixed(0)})`;
console.log(
  `${'mark'.padStart(14)}  ${BUILDS.map((b) => `${b.name}: at (range), step`.padEnd(34)).join('  ')}`,
);
for (const [m, prev] of MARKS) {
  const cells = rows.map((rs) => {
    const at = cell(rs.map((row) => row[m]));
    const step = med(rs.map((row) => row[m] - from(row, prev))).toFixed(0);
    return `${at.padEnd(20)} step ${step.padStart(5)}`.padEnd(34);
  });
  const since =
    prev === null ? 'navigation' : Array.isArray(prev) ? `later of ${prev.join(', ')}` : prev;
  console.log(`${m.padStart(14)}  ${cells.join('  ')}  (step from ${since})`);
}
