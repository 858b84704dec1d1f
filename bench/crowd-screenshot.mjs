// Screenshots of the crowd demo for looking at the mannequins: node bench/crowd-screenshot.mjs OUT_DIR [query]
import { launch, openDemo, startVite } from './crowd-lib.mjs';

const out = process.argv[2] ?? '/tmp';
const query = process.argv[3] ?? 'n=60';
const server = await startVite();
const { browser, page } = await launch();
try {
  await openDemo(page, server.url, query);
  const views = [
    ['wide', null],
    ['close', [4, 1.6, 4]],
    ['side', [0.01, 1.0, 3.5]],
  ];
  for (const [name, eye] of views) {
    await page.evaluate((eye) => {
      const d = window.crowdDemo;
      if (eye) {
        const p = d.crowd.worldPosition(0);
        d.controls.target.copy(p);
        d.camera.position.set(p.x + eye[0], eye[1], p.z + eye[2]);
      }
      for (let k = 0; k < 20; k++) d.frame(1 / 30);
    }, eye);
    await page.screenshot({ path: `${out}/crowd-${name}.png` });
  }
} finally {
  await browser.close();
  server.stop();
}
