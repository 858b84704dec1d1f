// The crowd on screen: a crowd grown past the size it was first drawn at draws every character.
import { expect, test } from '@playwright/test';
import type { AppHandle } from '../../web/src/handle';
import { canvasPixels, meanAbsDiff, openApp, waitFrames } from './helpers';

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
