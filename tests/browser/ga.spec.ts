// The GA folder of the panel: shown in GA mode only; a smaller population N makes the GA breed,
// and the quality box says how many generations ran and why.
import { expect, test } from '@playwright/test';
import { collectErrors, openApp, openFolder, waitForGenerations } from './helpers';

test('the GA folder sets the population, and the quality box counts the generations', async ({
  page,
}) => {
  const errors = collectErrors(page);
  await openApp(page);
  const quality = page.locator('#quality-body');
  // The default N = 128 is more than the 40 asked for: generation 0 is the whole run.
  await expect(quality).toContainText('all from generation 0 (its N = 128 draws');
  await expect(quality).toContainText('% of genes copied');
  await openFolder(page, 'GA');
  const population = page
    .locator('.lil-controller', { hasText: 'population N' })
    .locator('input')
    .first();
  await expect(population).toBeVisible();
  await population.fill('8');
  await population.press('Enter');
  await waitForGenerations(page, 2);
  expect(page.url()).toContain('population=8');
  const text = (await quality.textContent()) ?? '';
  const generations = Number(/over (\d+) generations \(N = 8\)/.exec(text)?.[1]);
  // 40 distinct gaits from populations of 8 need at least 5 generations.
  expect(generations).toBeGreaterThanOrEqual(5);
  await page
    .locator('.lil-controller', { hasText: 'generation mode' })
    .locator('select')
    .selectOption({ label: 'direct sampler' });
  await waitForGenerations(page, 3);
  await expect(population).toBeHidden();
  await expect(quality).toContainText('direct sampler: 40 gaits (no generations');
  expect(errors).toEqual([]);
});
