// The teacher's views: solo (one walker, large), compare (two walkers in step), playback
// (speed=0 holds the picture), a pick that survives regeneration, presentation mode, and the
// fixed bugs: walk uses the GA's own start, threshold at the top of its range works, a first
// run that fails says so. Small crowds and frame counts (software WebGL).
import { expect, test, type Page } from '@playwright/test';
import {
  canvasPixels,
  collectErrors,
  meanAbsDiff,
  openApp,
  pickSomeone,
  SMALL,
  waitForGenerations,
  waitFrames,
} from './helpers';

const eg = (page: Page, f: string) =>
  page.evaluate(`(() => { const eg = window.eigengait; return ${f}; })()`);

async function yMean(page: Page): Promise<number> {
  return (await eg(
    page,
    'eg.result().y.reduce((s, v) => s + v, 0) / eg.result().y.length',
  )) as number;
}

test('the solo view shows the picked character alone, at least half the view high', async ({
  page,
}) => {
  const errors = collectErrors(page);
  await openApp(page, `${SMALL}&view=solo&pick=3`);
  await waitFrames(page, 5);
  expect(await eg(page, 'eg.views.current()')).toBe('solo');
  expect(await eg(page, 'eg.views.screen.count')).toBe(1);
  // The walker's joints projected through the perspective camera: from the head to the lowest foot.
  const e = (await eg(page, 'eg.views.screen.extentOf(0)')) as {
    top: number;
    bottom: number;
    height: number;
  };
  expect((e.bottom - e.top) / e.height).toBeGreaterThanOrEqual(0.5);
  // And it is on screen, not cut off.
  expect(e.top).toBeGreaterThan(0);
  expect(e.bottom).toBeLessThan(e.height);
  await expect(page.locator('#screen-labels')).toContainText('side (orthographic)');
  await expect(page.locator('#screen-labels')).toContainText('front (orthographic)');
  await expect(page.locator('#screen-labels')).toContainText('Generated #3');
  // Back to the crowd from the bar.
  await page.locator('#view-crowd').click();
  expect(page.url()).not.toContain('view=');
  expect(errors).toEqual([]);
});

test('speed=0 gives identical frames 1.5 s apart, and space plays again', async ({ page }) => {
  await openApp(page, `${SMALL}&speed=0`);
  await waitFrames(page, 5);
  const a = await canvasPixels(page);
  await page.waitForTimeout(1500);
  const b = await canvasPixels(page);
  expect(meanAbsDiff(a, b)).toBe(0);
  // A frame step moves the picture and stays paused.
  await page.locator('#frame-forward').click();
  await waitFrames(page, 3);
  const c = await canvasPixels(page);
  expect(meanAbsDiff(b, c)).toBeGreaterThan(0);
  await page.keyboard.press('Space');
  await waitFrames(page, 10);
  expect(meanAbsDiff(c, await canvasPixels(page))).toBeGreaterThan(0.05);
  expect(page.url()).not.toContain('speed=');
});

test('the compare view shows the picked individual beside its real sample, in step', async ({
  page,
}) => {
  const errors = collectErrors(page);
  await openApp(page, `${SMALL}&view=compare&pick=2&speed=0.5`);
  await waitFrames(page, 5);
  expect(await eg(page, 'eg.views.screen.count')).toBe(2);
  for (const i of [0, 1]) {
    const e = (await eg(page, `eg.views.screen.extentOf(${i})`)) as {
      top: number;
      bottom: number;
      height: number;
    };
    expect((e.bottom - e.top) / e.height).toBeGreaterThan(0.3);
  }
  // Each half of the canvas shows a walker: many colours in both (a plain floor has few).
  const px = await canvasPixels(page);
  const colours = (x0: number, x1: number) => {
    const seen = new Set<number>();
    for (let y = 20; y < 60; y++)
      for (let x = x0; x < x1; x++) {
        const i = (y * 160 + x) * 4;
        seen.add(((px[i] >> 4) << 8) | ((px[i + 1] >> 4) << 4) | (px[i + 2] >> 4));
      }
    return seen.size;
  };
  expect(colours(0, 80)).toBeGreaterThan(12);
  expect(colours(80, 160)).toBeGreaterThan(12);
  await expect(page.locator('#screen-labels')).toContainText('Real sample CMU');
  expect(errors).toEqual([]);
});

test('a regeneration keeps the pick, and in sigma mode the same sample pushed further', async ({
  page,
}) => {
  await openApp(page);
  expect(await pickSomeone(page, 20)).toBe(true);
  const pick = (await eg(page, 'eg.params().pick')) as number;
  expect(pick).toBeGreaterThanOrEqual(0);
  expect(page.url()).toContain(`pick=${pick}`);
  const done = (await eg(page, 'eg.generation.done')) as number;
  const alpha = page.locator('.lil-controller', { hasText: 'alpha' }).locator('input').first();
  await alpha.fill('1.5');
  await alpha.press('Enter');
  await waitForGenerations(page, done + 1);
  expect(await eg(page, 'eg.picking.picked()?.character')).toBe(pick);
  await expect(page.locator('#inference-info')).toContainText(`Character ${pick}`);
  // Sigma mode, compare view: individual 5 is sample 0 pushed -k along PC2 at every k.
  await page.goto(`./?${SMALL}&method=sigma&k=1&comps=0,1,2&view=compare&pick=5`);
  await waitForGenerations(page, 1);
  await expect(page.locator('#screen-labels')).toContainText('−1σ on PC3');
  // The panel is put away while one gait is shown; the bar brings it back.
  await page.locator('#show-controls').click();
  const k = page.locator('.lil-controller', { hasText: 'k (sigmas)' }).locator('input').first();
  await k.fill('4');
  await k.press('Enter');
  await waitForGenerations(page, 2);
  expect(await eg(page, 'eg.views.current()')).toBe('compare');
  await expect(page.locator('#screen-labels')).toContainText('−4σ on PC3');
  await expect(page.locator('#screen-labels')).toContainText('at k = 0 (real)');
});

test('gait=walk starts the GA like the default: Y mean within 0.1', async ({ page }) => {
  await openApp(page, 'crowd=20&target=200');
  const plain = await yMean(page);
  await openApp(page, 'crowd=20&target=200&gait=walk');
  const walk = await yMean(page);
  expect(Math.abs(walk - plain)).toBeLessThan(0.1);
});

test('threshold=1 becomes the top of the core range, 0.999, and makes a crowd', async ({
  page,
}) => {
  await openApp(page, `${SMALL}&threshold=1`);
  expect(await eg(page, 'eg.params().threshold')).toBe(0.999);
  await expect(page.locator('.message').first()).toContainText(
    'threshold=1 is outside 0.001..0.999',
  );
  expect(await eg(page, 'eg.result().y.length')).toBe(40);
  expect(await eg(page, 'Math.min(...eg.result().y)')).toBeGreaterThanOrEqual(0.999);
});

test('presentation mode hides the panels and enlarges the text; P leaves it', async ({ page }) => {
  await openApp(page, `${SMALL}&present=1`);
  await expect(page.locator('#side')).toBeHidden();
  await expect(page.locator('header')).toBeHidden();
  await expect(page.locator('#gui .lil-root')).toHaveClass(/lil-closed/);
  await expect(page.locator('#playback')).toBeVisible();
  const size = () => page.evaluate(() => parseFloat(getComputedStyle(document.body).fontSize));
  expect(await size()).toBeGreaterThanOrEqual(20);
  const box = await page.locator('canvas.scene').boundingBox();
  expect(box?.width ?? 0).toBeGreaterThan(900);
  await page.keyboard.press('p');
  await expect(page.locator('#side')).toBeVisible();
  expect(page.url()).not.toContain('present=');
});

test('a first run that fails says so on the scene instead of an empty plaza', async ({ page }) => {
  // Halfway between walk and run at Y >= 0.99 nothing is reachable: the run gives up.
  await page.goto(`./?${SMALL}&gait=blend&mix=0.5&threshold=0.99`);
  await expect(page.locator('#no-crowd')).toContainText('No crowd yet', { timeout: 60000 });
  await expect(page.locator('#no-crowd')).toContainText('gave up');
  await expect(page.locator('.message.error')).toContainText('There is no crowd yet');
  await expect(page.locator('.message.error')).not.toContainText('last good crowd');
  // The breakdown measures on the page's own model: a first run that failed must not leave it
  // waiting for a crowd that never comes.
  await expect(page.locator('#breakdown-text')).toContainText('Measured on', { timeout: 60000 });
});
