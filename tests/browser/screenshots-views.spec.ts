// Not a test: takes the README's screenshots of the teacher's views at a projector's 1024 x 768
// when SCREENSHOTS=1 (SCREENSHOTS=1 node_modules/.bin/playwright test screenshots-views).
import { test, type Page } from '@playwright/test';
import { openApp, waitFrames } from './helpers';

const OUT = 'docs/screenshots';
test.skip(!process.env.SCREENSHOTS, 'set SCREENSHOTS=1 to write docs/screenshots/*.png');
test.use({ viewport: { width: 1024, height: 768 } });
test.setTimeout(240000);

async function shot(page: Page, query: string, name: string) {
  await openApp(page, query);
  await waitFrames(page, 30);
  await page.screenshot({ path: `${OUT}/${name}.png` });
}

test('solo, compare and presentation views', async ({ page }) => {
  await shot(page, 'view=solo&pick=3', 'view-solo');
  await shot(page, 'view=compare&pick=3', 'view-compare');
  await shot(page, 'method=sigma&k=4&comps=0-5&view=compare&pick=1', 'view-compare-sigma');
  await shot(page, 'view=solo&pick=10&present=1', 'view-present');
});

test('the crowd coloured by a measured figure, and the measured breakdown', async ({ page }) => {
  await openApp(page, 'crowd=300&target=300&method=sigma&k=4&comps=0-5&color=range');
  // Every individual's figure is measured before the colours are set.
  await page.waitForFunction(
    () => document.getElementById('colour-key')?.textContent?.includes('Teal: inside'),
    null,
    { timeout: 120000 },
  );
  await waitFrames(page, 10);
  await page.screenshot({ path: `${OUT}/view-colour-range.png` });
  const text = page.locator('#breakdown-text');
  await text.scrollIntoViewIfNeeded();
  await page.waitForFunction(
    () => !document.getElementById('breakdown-text')?.textContent?.startsWith('Measuring'),
    null,
    { timeout: 120000 },
  );
  // Tall enough that the whole section shows below the side panel's sticky tabs.
  await page.setViewportSize({ width: 1024, height: 1600 });
  await page.locator('#teaching-breakdown').evaluate((el) => el.scrollIntoView({ block: 'end' }));
  await waitFrames(page, 3);
  await page.locator('#teaching-breakdown').screenshot({ path: `${OUT}/teaching-breakdown.png` });
});
