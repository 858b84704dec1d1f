// The first crowd on page load: the frame that first shows it compiles no program (they are
// all compiled and linked by the frames before the result, with the crowd's stand-in), and a
// crowd grown past the size it was first drawn at draws every character.
import { expect, test } from '@playwright/test';
import type { AppHandle } from '../../web/src/handle';
import { canvasPixels, collectErrors, meanAbsDiff, openApp, waitFrames } from './helpers';

test('the frame that first shows the crowd compiles no program', async ({ page }) => {
  const errors = collectErrors(page);
  await page.addInitScript(() => {
    const made: number[] = [];
    (window as unknown as { programsMadeAt: number[] }).programsMadeAt = made;
    const create = WebGL2RenderingContext.prototype.createProgram;
    WebGL2RenderingContext.prototype.createProgram = function (this: WebGL2RenderingContext) {
      made.push(performance.now());
      return create.call(this);
    };
  });
  await openApp(page);
  await page.waitForFunction(
    () => performance.getEntriesByName('eigengait:first-frame').length > 0,
    null,
    { timeout: 60000 },
  );
  const { before, after } = await page.evaluate(() => {
    const result = performance.getEntriesByName('eigengait:first-result')[0].startTime;
    const made = (window as unknown as { programsMadeAt: number[] }).programsMadeAt;
    return {
      before: made.filter((t) => t < result).length,
      after: made.filter((t) => t >= result).length,
    };
  });
  // The scene's three, the crowd's shadow and its two pose passes.
  expect(before).toBeGreaterThanOrEqual(6);
  expect(after).toBe(0);
  expect(errors).toEqual([]);
});

test('a crowd grown past the size it was first drawn at draws every character', async ({
  page,
}) => {
  await openApp(page, 'crowd=2&target=40');
  // The first draws had 500 characters' attributes at most (the crowd's first size); 510 is more.
  await page.evaluate(() => {
    const eg = window.eigengait as AppHandle;
    eg.view.crowd.setCount(510);
    eg.view.setDriver({ advance: () => 0, draw: () => false });
    eg.view.follow(505);
  });
  // The crowd stands still; wait for the follow camera to settle.
  let still = await canvasPixels(page);
  for (let k = 0; k < 12; k++) {
    await waitFrames(page, 1);
    const next = await canvasPixels(page);
    const settled = meanAbsDiff(still, next) === 0;
    still = next;
    if (settled) break;
  }
  await page.evaluate(() => (window.eigengait as AppHandle).view.crowd.highlight(505));
  await waitFrames(page, 2);
  // Character 505 is drawn where the camera follows it, so its glow changes the picture (the old
  // code drew only the first 500 and nothing changed).
  expect(meanAbsDiff(still, await canvasPixels(page))).toBeGreaterThan(0.1);
});
