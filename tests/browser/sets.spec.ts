// Curated sets in the browser: add a picked character, the set survives a reload, downloads as
// a zip with a manifest, and a bad import leaves the sets as they were. Same URL, same crowd.
import { expect, test } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { strFromU8, unzipSync } from 'fflate';
import { openApp, pickSomeone } from './helpers';
import type { AppHandle } from '../../web/src/handle';

test('a picked character goes into a set that survives a reload and downloads as a zip', async ({
  page,
}) => {
  await openApp(page);
  expect(await pickSomeone(page, 20)).toBe(true);
  await page.locator('#add-to-set').click();
  await page.locator('#tabs [data-tab="set"]').click();
  await page.locator('#set-name').fill('Classroom walkers');
  await page.locator('#set-name').press('Enter');
  await expect(page.locator('#set-members li')).toHaveCount(1);

  await page.reload();
  await page.waitForFunction(() => (window.eigengait?.generation.done ?? 0) >= 1);
  await page.locator('#tabs [data-tab="set"]').click();
  await expect(page.locator('#set-name')).toHaveValue('Classroom walkers');
  await expect(page.locator('#set-members li')).toHaveCount(1);

  const [download] = await Promise.all([
    page.waitForEvent('download', { timeout: 20000 }),
    page
      .locator('#set-zip')
      .click()
      .then(() => page.locator('#export-go').click()),
  ]);
  expect(download.suggestedFilename()).toBe('Classroom-walkers.zip');
  const files = unzipSync(new Uint8Array(readFileSync(await download.path())));
  const names = Object.keys(files);
  expect(names.filter((n) => n.endsWith('.bvh'))).toHaveLength(1);
  const manifest = JSON.parse(strFromU8(files['Classroom-walkers/manifest.json']));
  expect(manifest.motions).toHaveLength(1);
  expect(manifest.motions[0]).toMatchObject({ seed: 1, dims: 20, fps: manifest.export.fps });
  expect(manifest.motions[0].frames).toBeGreaterThan(0);
  expect(manifest.export).toHaveProperty('inPlace');
  expect(manifest.motions[0].quality).toHaveProperty('penetration_cm');
  expect(strFromU8(files[`Classroom-walkers/${manifest.motions[0].file}`])).toMatch(/^HIERARCHY/);
});

test('a bad import file gets a message naming the field and keeps the current sets', async ({
  page,
}) => {
  await openApp(page);
  await page.locator('#tabs [data-tab="set"]').click();
  const before = await page.locator('#set-choose option').count();
  await page.locator('#sets-import').setInputFiles({
    name: 'broken.json',
    mimeType: 'application/json',
    buffer: Buffer.from('{"version":1,"sets":[{"name":"x","members":[{"id":"a"}]}]}'),
  });
  await expect(
    page.locator('.message.error', { hasText: 'sets[0].members[0].scores' }),
  ).toBeVisible();
  await expect(page.locator('.message.error')).toContainText('Your sets are unchanged');
  expect(await page.locator('#set-choose option').count()).toBe(before);
});

test('the same URL rebuilds exactly the same crowd', async ({ page }) => {
  const fingerprint = () =>
    page.evaluate(() => {
      const r = (window.eigengait as AppHandle).result();
      return {
        scores: Array.from(r?.scores ?? []),
        sample: Array.from(r?.sample ?? []),
      };
    });
  await openApp(page, 'crowd=20&target=40&seed=7&alpha=1.8');
  const a = await fingerprint();
  await openApp(page, 'crowd=20&target=40&seed=7&alpha=1.8');
  expect(await fingerprint()).toEqual(a);
  await openApp(page, 'crowd=20&target=40&seed=8&alpha=1.8');
  expect(await fingerprint()).not.toEqual(a);
});
