// The app in Debian's Chromium with software WebGL: loads cleanly, shows a moving crowd,
// regenerates on a panel change, picks a character and shows its inference, exports a BVH.
import { expect, test } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import {
  canvasPixels,
  collectErrors,
  distinctColours,
  meanAbsDiff,
  openApp,
  openQuality,
  pickSomeone,
  waitForGenerations,
  waitFrames,
} from './helpers';
import type { AppHandle } from '../../web/src/handle';

test('loads with no console errors and shows a crowd that moves', async ({ page }) => {
  const errors = collectErrors(page);
  await openApp(page);
  await waitFrames(page, 10);
  const stats = await page.evaluate(() => (window.eigengait as AppHandle).view.crowd.stats());
  expect(stats.characters).toBe(20);
  const first = await canvasPixels(page);
  // A blank canvas (or only sky and ground) has very few colours; characters add many.
  expect(distinctColours(first)).toBeGreaterThan(40);
  await waitFrames(page, 20);
  const later = await canvasPixels(page);
  expect(meanAbsDiff(first, later)).toBeGreaterThan(0.05);
  await openQuality(page);
  await expect(page.locator('#quality-table')).toBeVisible();
  await expect(page.locator('footer')).toContainText('mocap.cs.cmu.edu');
  expect(errors).toEqual([]);
});

test('changing alpha in the panel regenerates the crowd and updates the URL', async ({ page }) => {
  await openApp(page);
  const before = await page.evaluate(() => (window.eigengait as AppHandle).generation.done);
  const alpha = page.locator('.lil-controller', { hasText: 'alpha' }).locator('input').first();
  await alpha.fill('1.5');
  await alpha.press('Enter');
  await waitForGenerations(page, before + 1);
  expect(page.url()).toContain('alpha=1.5');
  expect(await page.evaluate(() => (window.eigengait as AppHandle).params().alpha)).toBe(1.5);
});

test('picking a character shows its inference, and its BVH downloads and parses', async ({
  page,
}) => {
  const errors = collectErrors(page);
  await openApp(page);
  expect(await pickSomeone(page, 20)).toBe(true);
  const info = page.locator('#inference-info');
  await expect(info).toContainText('Y =');
  await expect(info).toContainText('Winning sample');
  await expect(page.locator('#tab-character')).toBeVisible();
  const [download] = await Promise.all([
    page.waitForEvent('download', { timeout: 20000 }),
    page
      .locator('#export-character')
      .click()
      .then(() => page.locator('#export-go').click()),
  ]);
  expect(download.suggestedFilename()).toMatch(/\.bvh$/);
  const text = readFileSync(await download.path(), 'utf8');
  const { clip, skeleton } = new BVHLoader().parse(text);
  expect(skeleton.bones[0].name).toBe('Hips');
  expect(clip.tracks.length).toBeGreaterThan(20);
  expect(clip.duration).toBeGreaterThan(0.5);
  expect(errors).toEqual([]);
});

test('bad URL parameters are refused or clamped with a visible message', async ({ page }) => {
  await openApp(page, 'crowd=20&target=40&alpha=abc&k=9&nonsense=1');
  await expect(page.locator('.message', { hasText: 'alpha="abc" is not a number' })).toBeVisible();
  await expect(page.locator('.message', { hasText: 'k=9 is outside 0..5' })).toBeVisible();
  await expect(page.locator('.message', { hasText: 'unknown parameter "nonsense"' })).toBeVisible();
  expect(await page.evaluate(() => (window.eigengait as AppHandle).params())).toMatchObject({
    alpha: 2,
    k: 5,
  });
});

test('a worker failure shows an error and keeps the last good crowd', async ({ page }) => {
  await openApp(page);
  await page.evaluate(() =>
    (window.eigengait as AppHandle).runner.run({ method: 'no-such-method', target: 10 }, 4),
  );
  await expect(page.locator('.message.error', { hasText: 'generation failed' })).toBeVisible();
  expect(
    await page.evaluate(() => (window.eigengait as AppHandle).view.crowd.stats().characters),
  ).toBe(20);
  expect(await page.evaluate(() => (window.eigengait as AppHandle).result()?.y.length)).toBe(40);
  // The next good run still works.
  await page.evaluate(() => (window.eigengait as AppHandle).regenerate());
  await waitForGenerations(page, 2);
});

test('a model that fails to load says so on the page', async ({ page }) => {
  await page.route('**/models/gait.egm', (r) => r.fulfill({ status: 404, body: 'missing' }));
  await page.goto('./?crowd=20');
  await expect(page.locator('#fatal')).toContainText('The gait model could not be loaded');
  await expect(page.locator('#fatal')).toContainText('404');
});

test('a malformed value typed into the panel is refused with a message and not used', async ({
  page,
}) => {
  await openApp(page, 'crowd=20&target=40&method=sigma');
  const comps = page.locator('.lil-controller', { hasText: 'components moved' }).locator('input');
  await comps.fill('1,x');
  await comps.press('Enter');
  await expect(page.locator('.message', { hasText: 'comps="1,x"' })).toBeVisible();
  expect(await page.evaluate(() => (window.eigengait as AppHandle).params().comps)).toEqual([
    0, 1, 2,
  ]);
  await expect(comps).toHaveValue('0,1,2');
  const k = page.locator('.lil-controller', { hasText: 'k (sigmas)' }).locator('input');
  await k.fill('abc');
  await k.press('Enter');
  await expect(
    page.locator('.message', { hasText: 'k="abc" is not a number (allowed 0..5)' }),
  ).toBeVisible();
  await k.fill('7');
  await k.press('Enter');
  await expect(page.locator('.message', { hasText: 'k=7 is outside 0..5; using 5' })).toBeVisible();
  await expect.poll(() => page.evaluate(() => (window.eigengait as AppHandle).params().k)).toBe(5);
});

test('"Push 4 sigma" with fewer than 6 dims says which components it drops', async ({ page }) => {
  await openApp(page, 'crowd=20&target=40&dims=4');
  await page.evaluate(() => (document.getElementById('demo-sigma') as HTMLButtonElement).click());
  await expect(
    page.locator('.message', { hasText: 'comps 4,5 are not below dims=4; dropped' }),
  ).toBeVisible();
  expect(await page.evaluate(() => (window.eigengait as AppHandle).params())).toMatchObject({
    method: 'sigma',
    comps: [0, 1, 2, 3],
  });
});
