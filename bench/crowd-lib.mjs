// Shared by the crowd benchmark and the screenshot script: a vite dev server on a free port
// and Debian's Chromium through playwright-core (software WebGL, see ../shared/TOOLCHAIN.md).
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from '../scripts/chromium.mjs';

function freePort() {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
    s.on('error', reject);
  });
}

/** Starts vite (dev) for the demo page (bench/crowd-demo); resolves to { url, stop }. */
export async function startVite() {
  const port = await freePort();
  const child = spawn(
    'node_modules/.bin/vite',
    [
      '--config',
      'bench/crowd-demo/vite.config.mjs',
      '--port',
      String(port),
      '--strictPort',
      '--logLevel',
      'warn',
    ],
    { stdio: ['ignore', 'inherit', 'inherit'] },
  );
  const url = `http://127.0.0.1:${port}/`;
  for (let k = 0; k < 100; k++) {
    try {
      if ((await fetch(url)).ok) break;
    } catch {
      /* not up yet */
    }
    await new Promise((r) => setTimeout(r, 200));
  }
  return { url, stop: () => child.kill('SIGTERM') };
}

export async function launch(viewport = { width: 960, height: 600 }) {
  const browser = await chromium.launch({
    executablePath: CHROMIUM_PATH,
    args: CHROMIUM_ARGS,
  });
  const newPage = async () => {
    const page = await browser.newPage({ viewport });
    page.on('console', (m) => {
      if (m.type() === 'error') console.error('page:', m.text());
    });
    page.on('pageerror', (e) => console.error('page error:', e.message));
    return page;
  };
  return { browser, page: await newPage(), newPage };
}

/** Opens the demo page with manual frame stepping and waits until the crowd exists. */
export async function openDemo(page, base, query) {
  await page.goto(`${base}?manual=1&${query}`, {
    waitUntil: 'domcontentloaded',
    timeout: 120000,
  });
  await page.waitForFunction(
    () => window.crowdDemo !== undefined || document.getElementById('status')?.textContent,
    null,
    { timeout: 120000 },
  );
  const err = await page.evaluate(() =>
    window.crowdDemo ? '' : document.getElementById('status').textContent,
  );
  if (err) throw new Error(err);
}
