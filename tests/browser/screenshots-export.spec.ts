// Not a test: takes the README's export-dialog screenshot when SCREENSHOTS=1
// (SCREENSHOTS=1 node_modules/.bin/playwright test screenshots-export). Skipped otherwise.
import { test } from '@playwright/test';
import { openApp, pickSomeone } from './helpers';

test.skip(!process.env.SCREENSHOTS, 'set SCREENSHOTS=1 to write docs/screenshots/*.png');

test('the export dialog', async ({ page }) => {
  await openApp(page);
  await pickSomeone(page, 20);
  await page.locator('#export-character').click();
  await page.locator('#export-format').selectOption('glb');
  await page.locator('#export-dialog').screenshot({ path: 'docs/screenshots/export-dialog.png' });
});
