// Time to first crowd on page load (called by bench/crowd.sh): the built app (dist/, vite
// preview) opened in headless Chromium, fresh browser each run; the page's performance marks
// (web/src/main.ts) give when the model file had arrived, the WebAssembly module and model were
// ready on the page, the page had built its views (the first run already going in the worker),
// the worker was ready, the first generation's result was in and the first
// frame showing it was drawn, in ms since navigation start. Median of RUNS (range in brackets).
// Usage: node bench/first-crowd.mjs [runs=5] [query=target=500]   (needs `vite build` first;
// FIRST_CROWD_DIST=dir serves another build, e.g. a baseline's, for a side-by-side run)
import { spawn } from 'node:child_process';
import { launch } from './crowd-lib.mjs';

const args = Object.fromEntries(process.argv.slice(2).map((a) => a.split('=')));
const RUNS = Number(args.runs ?? 5);
const QUERY = args.query ?? '';
const PORT = Number(process.env.FIRST_CROWD_PORT ?? 5186);
const MARKS = [
  'model-fetched',
  'wasm-ready',
  'views-built',
  'worker-ready',
  'first-result',
  'first-frame',
];

const server = spawn(
  'node_modules/.bin/vite',
  [
    'preview',
    '--port',
    String(PORT),
    '--strictPort',
    '--logLevel',
    'warn',
    ...(process.env.FIRST_CROWD_DIST ? ['--outDir', process.env.FIRST_CROWD_DIST] : []),
  ],
  { stdio: ['ignore', 'inherit', 'inherit'] },
);
const url = `http://127.0.0.1:${PORT}/`;
try {
  for (let k = 0; k < 100; k++) {
    try {
      if ((await fetch(url)).ok) break;
    } catch {
      /* not up yet */
    }
    await new Promise((r) => setTimeout(r, 200));
  }
  const rows = [];
  for (let r = 0; r < RUNS; r++) {
    const { browser, page } = await launch({ width: 640, height: 400 });
    await page.goto(`${url}${QUERY ? `?${QUERY}` : ''}`, { waitUntil: 'domcontentloaded' });
    await page.waitForFunction(
      () => performance.getEntriesByName('eigengait:first-frame').length > 0,
      null,
      { timeout: 120000 },
    );
    rows.push(
      await page.evaluate(
        (marks) =>
          Object.fromEntries(
            marks.map((m) => [m, performance.getEntriesByName(`eigengait:${m}`)[0].startTime]),
          ),
        MARKS,
      ),
    );
    await browser.close();
  }
  const med = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
  console.log(
    `Time to first crowd (ms since navigation; median of ${RUNS}, range in brackets${QUERY ? `; ?${QUERY}` : ''})`,
  );
  let prev = null;
  for (const m of MARKS) {
    const v = rows.map((row) => row[m]);
    const step = prev ? med(rows.map((row) => row[m] - row[prev])) : med(v);
    console.log(
      `${m.padStart(14)}: ${med(v).toFixed(0).padStart(6)} (${Math.min(...v).toFixed(0)}-${Math.max(...v).toFixed(0)})  step ${step.toFixed(0)}`,
    );
    prev = m;
  }
} finally {
  server.kill('SIGTERM');
}
