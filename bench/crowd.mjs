// Crowd benchmark: per-frame CPU ms (JS + wasm) and draw calls of the instanced GPU crowd beside
// a baseline of one three.js SkinnedMesh per character posed on the CPU, in headless Chromium
// (SwiftShader). Usage: node bench/crowd.mjs [model=synthetic|real] [sizes=500,2000,10000]
//   [modes=instanced,baseline] [frames=20]
import { launch, openDemo, startVite } from './crowd-lib.mjs';

const args = Object.fromEntries(process.argv.slice(2).map((a) => a.split('=')));
const model = args.model ?? 'synthetic';
const sizes = (args.sizes ?? '500,2000,10000').split(',').map(Number);
const frames = {
  instanced: Number(args.frames ?? 20),
  baseline: (n) => (n >= 10000 ? 3 : n >= 2000 ? 6 : 12),
};

/** Runs in the page: steps frames, timing update and render with performance.now, gl.finish excluded. */
function measure([count, warm, pixels]) {
  const d = window.crowdDemo;
  const { renderer } = d;
  if (pixels) renderer.setSize(pixels[0], pixels[1]);
  const gl = renderer.getContext();
  renderer.info.autoReset = false;
  const upd = [],
    ren = [],
    calls = [];
  for (let k = 0; k < warm + count; k++) {
    renderer.info.reset();
    const t0 = performance.now();
    if (d.baseline) d.baseline.update(1 / 60);
    else d.crowd.update(1 / 60);
    const t1 = performance.now();
    renderer.render(d.scene, d.camera);
    const t2 = performance.now();
    // Wait for SwiftShader here, outside the timed part, so its work does not leak into the next frame.
    gl.finish();
    if (k >= warm) {
      upd.push(t1 - t0);
      ren.push(t2 - t1);
      calls.push(renderer.info.render.calls);
    }
  }
  const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
  return {
    update: median(upd),
    render: median(ren),
    total: median(upd.map((u, i) => u + ren[i])),
    calls: median(calls),
    triangles: renderer.info.render.triangles,
    frames: count,
  };
}

const server = await startVite();
const rows = [];
try {
  for (const mode of (args.modes ?? 'instanced,baseline').split(',')) {
    for (const n of sizes) {
      const started = Date.now();
      // A fresh browser each time: after a large crowd SwiftShader's GPU process can stall the next page.
      const { browser, page } = await launch({ width: 640, height: 400 });
      await openDemo(
        page,
        server.url,
        `n=${n}&distinct=1&aa=0&model=${model}${mode === 'baseline' ? '&mode=baseline' : ''}`,
      );
      const count = mode === 'instanced' ? frames.instanced : frames.baseline(n);
      const full = await page.evaluate(measure, [count, 3, null]);
      const tiny = await page.evaluate(measure, [count, 2, [1, 1]]);
      await browser.close();
      rows.push({ mode, n, full, tiny, seconds: (Date.now() - started) / 1000 });
      const r = rows[rows.length - 1];
      console.log(
        `${mode.padEnd(9)} ${String(n).padStart(6)}  cpu ${r.full.total.toFixed(2).padStart(8)} ms ` +
          `(update ${r.full.update.toFixed(2)}, render ${r.full.render.toFixed(2)})  1x1: ${r.tiny.total.toFixed(2).padStart(8)} ms  ` +
          `draw calls ${r.full.calls}  frames ${r.full.frames}  [${r.seconds.toFixed(0)} s]`,
      );
    }
  }
} finally {
  server.stop();
}
console.log(
  `\ncrowd benchmark (${model} model, headless Chromium + SwiftShader, 640x400 canvas; median of N frames after warm-up)`,
);
console.log(
  'mode       chars   cpu ms/frame  update  render   1x1 canvas  draw calls  triangles/frame  frames',
);
for (const r of rows) {
  console.log(
    `${r.mode.padEnd(9)} ${String(r.n).padStart(6)}   ${r.full.total.toFixed(2).padStart(10)}  ${r.full.update.toFixed(2).padStart(6)}  ` +
      `${r.full.render.toFixed(2).padStart(6)}   ${r.tiny.total.toFixed(2).padStart(10)}  ${String(r.full.calls).padStart(10)}  ` +
      `${String(r.full.triangles).padStart(15)}  ${String(r.full.frames).padStart(6)}`,
  );
}
console.log(
  'cpu ms = performance.now() around crowd update + renderer.render, gl.finish() excluded (SwiftShader runs in the GPU',
);
console.log(
  "process; finishing each frame outside the timed part keeps its work out of the next frame's CPU figure).",
);
console.log(
  'The baseline runs fewer frames (3 at 10,000 characters); draw calls count shadow-map passes too.',
);
