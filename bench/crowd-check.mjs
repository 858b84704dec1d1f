// Checks the GPU crowd against the CPU: the joints' world positions that the GPU passes compute
// (read back from the bone texture) must match three.js's own bones posed by the baseline from the
// same basis, characters and time. Exits 1 when they differ by more than 3 mm (float32 sums and
// SwiftShader's sin/cos give about 1 mm at the hands; a wrong layout or formula is centimetres off).
// Usage: node bench/crowd-check.mjs [model=synthetic|real]
import { launch, openDemo, startVite } from './crowd-lib.mjs';

const model = (process.argv.find((a) => a.startsWith('model=')) ?? 'model=synthetic').slice(6);
const server = await startVite();
const { browser, page } = await launch({ width: 320, height: 200 });
let worst;
try {
  await openDemo(page, server.url, `n=40&distinct=1&mode=baseline&model=${model}`);
  worst = await page.evaluate(() => {
    const d = window.crowdDemo;
    for (let k = 0; k < 45; k++) {
      d.crowd.update(1 / 30);
      d.baseline.update(1 / 30);
    }
    d.scene.updateMatrixWorld(true);
    const p = new d.camera.position.constructor();
    let err = 0,
      at = '',
      rootErr = 0;
    const r = new d.camera.position.constructor();
    for (let c = 0; c < 40; c++) {
      const bones = d.crowd.readBones(c);
      const cpu = d.baseline.bones(c);
      cpu[0].getWorldPosition(r);
      const g0 = [bones[4], bones[5], bones[6]];
      rootErr = Math.max(rootErr, Math.hypot(g0[0] - r.x, g0[1] - r.y, g0[2] - r.z));
      for (let j = 0; j < cpu.length; j++) {
        cpu[j].getWorldPosition(p);
        // Relative to the root, so the plaza's large coordinates do not hide or inflate pose errors.
        const g = [
          bones[(2 * j + 1) * 4] - g0[0],
          bones[(2 * j + 1) * 4 + 1] - g0[1],
          bones[(2 * j + 1) * 4 + 2] - g0[2],
        ];
        const e = Math.hypot(g[0] - (p.x - r.x), g[1] - (p.y - r.y), g[2] - (p.z - r.z));
        if (e > err) {
          err = e;
          at = `character ${c} joint ${j}`;
        }
      }
    }
    return { err, at, rootErr, time: d.crowd.time };
  });
} finally {
  await browser.close();
  server.stop();
}
console.log(
  `crowd check (${model} model): GPU vs CPU joint positions, 40 characters x 23 joints at t = ${worst.time.toFixed(2)} s: ` +
    `largest difference relative to the root ${(worst.err * 1000).toFixed(3)} mm (${worst.at}); ` +
    `root position ${(worst.rootErr * 1000).toFixed(3)} mm`,
);
if (!(worst.err < 3e-3 && worst.rootErr < 3e-3)) {
  console.error('FAIL: the GPU poses differ from the CPU ones');
  process.exit(1);
}
