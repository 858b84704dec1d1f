// The cancel button: a run that cannot reach its target is stopped, the progress goes away, the
// last good crowd keeps walking with no error, and the next parameter change regenerates.
import { expect, test, type Page } from '@playwright/test';
import {
  canvasPixels,
  collectErrors,
  meanAbsDiff,
  openApp,
  SMALL,
  waitForGenerations,
  waitFrames,
} from './helpers';
import type { AppHandle } from '../../web/src/handle';

async function setThreshold(page: Page, value: string) {
  const input = page
    .locator('.lil-controller', { hasText: 'selection threshold' })
    .locator('input')
    .first();
  await input.fill(value);
  await input.press('Enter');
}

test('cancel stops a long run and keeps the last good crowd', async ({ page }) => {
  const errors = collectErrors(page);
  // Halfway between walk and run the GA starts between the samples.
  await openApp(page, `${SMALL}&gait=blend&mix=0.5`);
  const firstScores = () =>
    page.evaluate(() =>
      Array.from((window.eigengait as AppHandle).result()?.scores.slice(0, 20) ?? []),
    );
  const before = await firstScores();
  // Y >= 0.99 asks for gaits within 1% of a rule's width from a sample on all 20 components,
  // and a blend of 0.5 draws halfway between a walk and a run: no draw gets there (natively
  // none in 2,000,000), so the run is certainly going when cancel is clicked.
  await setThreshold(page, '0.99');
  const status = page.locator('#status');
  await expect(status).toBeVisible();
  await expect(page.locator('#status-text')).toContainText('generation');
  await page.locator('#cancel').click();
  await expect(status).toBeHidden();
  expect(await page.evaluate(() => (window.eigengait as AppHandle).runner.running)).toBe(false);
  // The crowd from the finished run stays, and keeps moving.
  expect(await firstScores()).toEqual(before);
  expect(
    await page.evaluate(() => (window.eigengait as AppHandle).view.crowd.stats().characters),
  ).toBe(20);
  const a = await canvasPixels(page);
  await waitFrames(page, 10);
  expect(meanAbsDiff(a, await canvasPixels(page))).toBeGreaterThan(0.05);
  await expect(page.locator('.message.error')).toHaveCount(0);
  // The next change runs once the cancelled run has stopped.
  const done = await page.evaluate(() => {
    const eg = window.eigengait as AppHandle;
    (window as { kept?: unknown }).kept = eg.result();
    return eg.generation.done;
  });
  await setThreshold(page, '0.01');
  await waitForGenerations(page, done + 1);
  expect(
    await page.evaluate(() => {
      const eg = window.eigengait as AppHandle;
      return eg.result() !== (window as { kept?: unknown }).kept && eg.result()?.y.length === 40;
    }),
  ).toBe(true);
  expect(page.url()).not.toContain('threshold');
  expect(errors).toEqual([]);
});
