// The default layout on a projector (1024 x 768) against a large screen (1920 x 1080): on the
// narrow scene the quality box starts folded to its summary and the control panel keeps only
// the generation and crowd folders open, and the camera centres the crowd in the part of the
// scene the panel leaves free (folding the panel gives it the whole scene back), and the page's
// header takes two lines; on a large screen everything starts open and the scene shows below
// the open panel.
import { expect, test, type Page } from '@playwright/test';
import type { AppHandle } from '../../web/src/handle';
import { collectErrors, openApp, waitFrames } from './helpers';

async function layout(page: Page) {
  return page.evaluate(() => {
    const eg = window.eigengait as AppHandle;
    const gui = (document.getElementById('gui') as HTMLElement).getBoundingClientRect();
    const scene = eg.view.renderer.domElement.getBoundingClientRect();
    const folders = [
      ...document.querySelectorAll('#gui .lil-gui.lil-root > .lil-children > .lil-gui'),
    ]
      .filter((f) => (f as HTMLElement).style.display !== 'none')
      .map((f) => ({
        title: f.querySelector(':scope > .lil-title')?.textContent?.trim() ?? '',
        open: !f.classList.contains('lil-closed'),
      }));
    // Where the plaza's centre (the crowd walks around it; the camera looks at it) is drawn,
    // in pixels from the scene's left: the world point (0, 0.9, 0) through view and projection.
    const cam = eg.view.camera;
    cam.updateMatrixWorld();
    const m = cam.projectionMatrix.clone().multiply(cam.matrixWorldInverse).elements;
    const [x, w] = [m[4] * 0.9 + m[12], m[7] * 0.9 + m[15]];
    const centreX = ((x / w + 1) / 2) * scene.width;
    return {
      qualityOpen: (document.getElementById('quality') as HTMLDetailsElement).open,
      folders,
      panelRight: gui.right - scene.left,
      sceneWidth: scene.width,
      centreX,
    };
  });
}

test('at 1024 x 768 the quality box and the secondary folders start folded, the crowd stands clear of the panel', async ({
  page,
}) => {
  const errors = collectErrors(page);
  await page.setViewportSize({ width: 1024, height: 768 });
  await openApp(page, 'crowd=40&target=200');
  await waitFrames(page, 3);
  const l = await layout(page);
  expect(l.qualityOpen).toBe(false);
  expect(l.folders).toEqual([
    { title: 'Model', open: false },
    { title: 'Generation', open: true },
    { title: 'GA', open: false },
    { title: 'Crowd', open: true },
  ]);
  // The free part of the scene is right of the panel; the crowd's centre is drawn in its middle.
  expect(Math.abs(l.centreX - (l.panelRight + l.sceneWidth) / 2)).toBeLessThan(2);
  // The quality box still opens, and folding the panel gives the crowd the whole scene again.
  await page.locator('#quality summary').click();
  expect(
    await page.evaluate(() => (document.getElementById('quality') as HTMLDetailsElement).open),
  ).toBe(true);
  await page.locator('#gui .lil-gui.lil-root > .lil-title').click();
  await waitFrames(page, 2);
  const folded = await layout(page);
  expect(Math.abs(folded.centreX - folded.sceneWidth / 2)).toBeLessThan(2);
  expect(errors).toEqual([]);
});

test('at 1024 x 768 the page header takes two lines and still gives the sample counts, and the scene shows below the panel', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1024, height: 768 });
  await openApp(page, 'crowd=40&target=200');
  const what = page.locator('#what');
  await expect(what).toHaveText(/\d+ real CMU walks and \d+ runs/);
  await expect(what).toHaveText(/none of them captured.*genetic algorithm.*fuzzy.*Click one/);
  // The description is inline beside the title: one client rectangle per line. Whether the
  // words fit two lines hangs on the font's width, so the header is pinned to DejaVu Sans (what
  // Debian's Chromium, the one the tests run, takes for system-ui): a wider system font elsewhere
  // would wrap a third line with the same words. The old words took three lines in it.
  const pinned = await page.evaluate(() => {
    const ctx = document.createElement('canvas').getContext('2d') as CanvasRenderingContext2D;
    const width = (font: string) => {
      ctx.font = font;
      return ctx.measureText('none of them captured').width;
    };
    // A font that is not installed falls back to the next in the list.
    if (width('15px "DejaVu Sans", monospace') === width('15px monospace')) return false;
    const style = document.createElement('style');
    style.textContent = 'header h1, header p { font-family: "DejaVu Sans" !important; }';
    document.head.append(style);
    return true;
  });
  expect(pinned, 'DejaVu Sans (fonts-dejavu-core) is installed to measure the header in').toBe(
    true,
  );
  expect(await what.evaluate((p) => p.getClientRects().length)).toBeLessThanOrEqual(2);
  await waitFrames(page, 3);
  expect(await stageShowsBelowPanel(page)).toBe(0);
});

/** Pixels of the page's screenshot in the box (CSS px) that are exactly `rgb`. The whole page
 *  is taken: a clipped screenshot is composited apart and did not show the fault. */
async function screenPixelsOf(
  page: Page,
  box: { x: number; y: number; width: number; height: number },
  rgb: [number, number, number],
): Promise<number> {
  const png = (await page.screenshot()).toString('base64');
  return page.evaluate(
    async ({ png, box, rgb }) => {
      const img = new Image();
      img.src = `data:image/png;base64,${png}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const ctx = c.getContext('2d') as CanvasRenderingContext2D;
      ctx.drawImage(img, 0, 0);
      const d = ctx.getImageData(
        Math.round(box.x),
        Math.round(box.y),
        Math.round(box.width),
        Math.round(box.height),
      ).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4)
        if (d[i] === rgb[0] && d[i + 1] === rgb[1] && d[i + 2] === rgb[2]) n++;
      return n;
    },
    { png, box, rgb },
  );
}

/** Pixels below the open panel, down to the playback bar, where the screen shows the stage's
 *  own background (made a colour the scene never has) instead of the canvas. */
async function stageShowsBelowPanel(page: Page): Promise<number> {
  await page.addStyleTag({ content: '#stage { background: #ff00ff !important; }' });
  await waitFrames(page, 2);
  const below = await page.evaluate(() => {
    const gui = (document.getElementById('gui') as HTMLElement).getBoundingClientRect();
    const bar = (document.getElementById('playback') as HTMLElement).getBoundingClientRect();
    return { x: gui.left, y: gui.bottom + 2, width: gui.width, height: bar.top - gui.bottom - 4 };
  });
  expect(below.height).toBeGreaterThan(50);
  return screenPixelsOf(page, below, [255, 0, 255]);
}

test('at 1920 x 1080 everything starts open, and the scene shows below the panel', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1920, height: 1080 });
  await openApp(page, 'crowd=40&target=200');
  await waitFrames(page, 3);
  const l = await layout(page);
  expect(l.qualityOpen).toBe(true);
  expect(l.folders.map((f) => f.title)).toEqual(['Model', 'Generation', 'GA', 'Crowd']);
  expect(l.folders.every((f) => f.open)).toBe(true);
  expect(await stageShowsBelowPanel(page)).toBe(0);
});
