// Shared steps of the browser tests: open the app with a small crowd, wait for generations and
// frames (never for a frame rate), read the canvas, collect console errors.
import type { Page } from '@playwright/test';
import type { AppHandle } from '../../web/src/handle';

/** A small scene for software WebGL: 20 characters from 40 generated gaits. */
export const SMALL = 'crowd=20&target=40';

export function collectErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  return errors;
}

export async function openApp(page: Page, query = SMALL): Promise<void> {
  await page.goto(`./?${query}`);
  await waitForGenerations(page, 1);
}

export async function waitForGenerations(page: Page, n: number): Promise<void> {
  await page.waitForFunction((k) => (window.eigengait?.generation.done ?? 0) >= k, n, {
    timeout: 60000,
  });
}

export async function waitFrames(page: Page, n: number): Promise<void> {
  const start = await page.evaluate(() => (window.eigengait as AppHandle).view.frames());
  await page.waitForFunction((s) => (window.eigengait as AppHandle).view.frames() >= s, start + n, {
    timeout: 60000,
  });
}

/** The scene canvas's pixels, downscaled to 160 x 100, as RGBA bytes. */
export async function canvasPixels(page: Page): Promise<number[]> {
  return page.evaluate(() => {
    const src = document.querySelector('canvas.scene') as HTMLCanvasElement;
    const c = document.createElement('canvas');
    c.width = 160;
    c.height = 100;
    const ctx = c.getContext('2d') as CanvasRenderingContext2D;
    ctx.drawImage(src, 0, 0, 160, 100);
    return Array.from(ctx.getImageData(0, 0, 160, 100).data);
  });
}

export function distinctColours(px: number[]): number {
  const seen = new Set<number>();
  for (let i = 0; i < px.length; i += 4)
    seen.add(((px[i] >> 3) << 10) | ((px[i + 1] >> 3) << 5) | (px[i + 2] >> 3));
  return seen.size;
}

export function meanAbsDiff(a: number[], b: number[]): number {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += Math.abs(a[i] - b[i]);
  return s / a.length;
}

/** Clicks the characters that are on screen, one after another, until one is picked. */
export async function pickSomeone(page: Page, count: number): Promise<boolean> {
  const box = await page.locator('canvas.scene').boundingBox();
  if (!box) throw new Error('the scene canvas is not on the page');
  // The crowd keeps walking between finding a character on screen and the click landing, and at
  // some moments most of a small crowd is behind the panels: try again a few frames later.
  for (let round = 0; round < 6; round++) {
    for (let i = 0; i < count; i++) {
      const at = await page.evaluate((k) => (window.eigengait as AppHandle).view.screenOf(k), i);
      if (!at) continue;
      // Skip characters hidden behind the panel, the quality box or a message.
      const free = await page.evaluate(
        ([x, y]) => document.elementFromPoint(x, y)?.classList.contains('scene') ?? false,
        [box.x + at[0], box.y + at[1]],
      );
      if (!free) continue;
      await page.mouse.click(box.x + at[0], box.y + at[1]);
      if (await page.evaluate(() => (window.eigengait as AppHandle).picking.picked() !== null))
        return true;
    }
    await waitFrames(page, 15);
  }
  return false;
}

/** Opens a folder of the control panel by clicking its title, as a user would, if it is folded
 *  (on a narrow scene, as the tests' 960 x 600 window gives, the model and GA folders start so). */
export async function openFolder(page: Page, title: string): Promise<void> {
  const folder = page.locator('#gui .lil-gui.lil-root > .lil-children > .lil-gui', {
    has: page.locator(':scope > .lil-title', { hasText: title }),
  });
  if (await folder.evaluate((f) => f.classList.contains('lil-closed')))
    await folder.locator(':scope > .lil-title').click();
}

/** Unfolds the crowd-quality box by clicking its summary if it is folded (a narrow scene). */
export async function openQuality(page: Page): Promise<void> {
  if (!(await page.evaluate(() => (document.getElementById('quality') as HTMLDetailsElement).open)))
    await page.locator('#quality summary').click();
}
