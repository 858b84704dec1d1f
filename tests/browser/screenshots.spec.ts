// Not a test: takes the README's screenshots from the running app when SCREENSHOTS=1
// (SCREENSHOTS=1 node_modules/.bin/playwright test screenshots). Skipped otherwise.
import { test, type Page } from '@playwright/test';
import { openApp, pickSomeone, waitFrames } from './helpers';

const OUT = 'docs/screenshots';
test.skip(!process.env.SCREENSHOTS, 'set SCREENSHOTS=1 to write docs/screenshots/*.png');
test.use({ viewport: { width: 1400, height: 860 } });
test.setTimeout(240000);

/** Waits until every individual's measured figure is in and the crowd is coloured by it. */
async function coloured(page: Page) {
  await page.waitForFunction(
    () => document.getElementById('colour-key')?.textContent?.includes('Teal: inside'),
    null,
    { timeout: 120000 },
  );
}

test('crowd and teaching views', async ({ page }) => {
  await openApp(page, 'crowd=300&target=300');
  await waitFrames(page, 40);
  await page.screenshot({ path: `${OUT}/crowd.png` });
  await pickSomeone(page, 300);
  await page.locator('#teaching-inference').screenshot({ path: `${OUT}/teaching-inference.png` });
  // Back to the method views, which now mark the picked individual.
  await page.locator('#tabs [data-tab="method"]').click();
  await waitFrames(page, 3);
  for (const id of ['teaching-scree', 'teaching-scatter', 'teaching-membership']) {
    await page.locator(`#${id}`).screenshot({ path: `${OUT}/${id}.png` });
  }
});

test('breaking beyond 3 sigma, then the fuzzy GA at the same settings', async ({ page }) => {
  await openApp(page, 'crowd=200&target=200&method=sigma&k=4&comps=0-5&color=range');
  await coloured(page);
  await waitFrames(page, 40);
  await page.screenshot({ path: `${OUT}/sigma-k4.png` });
  await openApp(page, 'crowd=200&target=200&method=ga&k=4&comps=0-5&color=range');
  await coloured(page);
  await waitFrames(page, 40);
  await page.screenshot({ path: `${OUT}/ga-same-settings.png` });
});
