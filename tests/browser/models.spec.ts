// The app on each model kind (time, Fourier, wavelet): it loads the file the URL names, shows a
// moving crowd and the harmonics view, and the panel's model selector reloads onto another kind.
import { expect, test } from '@playwright/test';
import type { AppHandle } from '../../web/src/handle';
import {
  canvasPixels,
  collectErrors,
  distinctColours,
  openApp,
  openFolder,
  pickSomeone,
  SMALL,
  waitFrames,
} from './helpers';

for (const kind of ['time', 'fourier', 'wavelet']) {
  test(`runs on the ${kind} model`, async ({ page }) => {
    const errors = collectErrors(page);
    await openApp(page, `${SMALL}&model=${kind}`);
    await waitFrames(page, 10);
    const loaded = await page.evaluate(() => (window.eigengait as AppHandle).features());
    expect(loaded.kind).toBe(kind);
    const stats = await page.evaluate(() => (window.eigengait as AppHandle).view.crowd.stats());
    expect(stats.characters).toBe(20);
    expect(distinctColours(await canvasPixels(page))).toBeGreaterThan(40);
    const kept = page.locator('#harmonics-kept');
    await expect(kept).toContainText(
      kind === 'time' ? 'harmonics 1-32' : kind === 'fourier' ? 'harmonics 1-8' : 'wavelet levels',
    );
    expect(errors).toEqual([]);
  });
}

test('the harmonics view follows a picked character on a Fourier model', async ({ page }) => {
  const errors = collectErrors(page);
  await openApp(page, `${SMALL}&model=fourier`);
  const view = page.locator('#teaching-harmonics');
  await expect(view).toHaveAttribute('data-showing', 'mean');
  expect(await pickSomeone(page, 20)).toBe(true);
  await expect(view).toHaveAttribute('data-showing', 'picked');
  // Picking opens the character's tab; the view is on the method tab.
  await page.locator('button[data-tab="method"]').click();
  await page.locator('#harmonics-channel').selectOption({ label: 'RightArm rotation x (rad)' });
  await expect(page.locator('#harmonics-kept')).toContainText('harmonics 1-8');
  expect(errors).toEqual([]);
});

test('the panel model selector reloads the page onto the chosen model', async ({ page }) => {
  await openApp(page);
  await openFolder(page, 'Model');
  const select = page.locator('.lil-controller', { hasText: 'PCA of' }).locator('select');
  await Promise.all([
    page.waitForEvent('load'),
    select.selectOption({ label: 'Fourier series (H = 8)' }),
  ]);
  await page.waitForFunction(() => (window.eigengait?.generation.done ?? 0) >= 1, null, {
    timeout: 60000,
  });
  expect(page.url()).toContain('model=fourier');
  expect(await page.evaluate(() => (window.eigengait as AppHandle).features().kind)).toBe(
    'fourier',
  );
});

test('the harmonics view, for a look', async ({ page }) => {
  test.skip(
    !process.env.SCREENSHOTS,
    'SCREENSHOTS=1 writes docs/screenshots/teaching-harmonics.png',
  );
  await page.setViewportSize({ width: 1400, height: 1000 });
  await openApp(page, `${SMALL}&model=fourier`);
  await page.locator('#teaching-harmonics').scrollIntoViewIfNeeded();
  await page
    .locator('#teaching-harmonics')
    .screenshot({ path: 'docs/screenshots/teaching-harmonics.png' });
});
