// A browser without WebAssembly SIMD: the page's probe made to fail (WebAssembly.validate says
// no to it), the page loads the scalar module and still shows a generated crowd. The worker
// cannot be given the init script, so it keeps the SIMD module: this checks the page's choice
// and that the scalar module runs the page (the sets' equality is tests/web/wasm-scalar.test.ts).
import { expect, test } from '@playwright/test';
import { collectErrors, openApp, waitFrames } from './helpers';
import type { AppHandle } from '../../web/src/handle';

test('without SIMD the page loads the scalar module and shows a crowd', async ({ page }) => {
  const errors = collectErrors(page);
  const wasm: string[] = [];
  page.on('request', (r) => {
    if (r.url().endsWith('.wasm')) wasm.push(r.url());
  });
  await page.addInitScript(() => {
    const validate = WebAssembly.validate;
    // The probe is the only 31-byte module the page validates.
    WebAssembly.validate = (bytes: BufferSource) =>
      (bytes as Uint8Array).byteLength === 31 ? false : validate(bytes);
  });
  await openApp(page);
  await waitFrames(page, 5);
  const stats = await page.evaluate(() => (window.eigengait as AppHandle).view.crowd.stats());
  expect(stats.characters).toBe(20);
  expect(wasm.some((u) => u.includes('eigengait_wasm_scalar_bg'))).toBe(true);
  expect(errors).toEqual([]);
});
