// The export dialog in the browser: a picked character downloads as a 30 fps BVH (Frame Time
// 1/30, a whole number of frames a cycle) and as a GLB that three.js's GLTFLoader reads, and in
// a set as a zip of GLBs with the options and frame counts in its manifest; the
// choice is remembered across a reload; a bad frame rate is refused in the dialog, naming it.
import { expect, type Page, test } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { strFromU8, unzipSync } from 'fflate';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import type { SkinnedMesh } from 'three';
import type { AppHandle } from '../../web/src/handle';
import { collectErrors, openApp, pickSomeone } from './helpers';

/** The first group of `pattern` in `text`; fails the test when the line is missing. */
function field(text: string, pattern: RegExp): string {
  const m = pattern.exec(text);
  expect(m, String(pattern)).not.toBeNull();
  return m?.[1] ?? '';
}

/** The picked character's cycle duration in seconds, from the core's features. */
async function pickedDuration(page: Page): Promise<number> {
  return page.evaluate(() => {
    const g = window.eigengait as AppHandle;
    const m = (g.picking.picked() as { member: { scores: number[]; sample: number } }).member;
    const f = g.model.features(
      Float64Array.from(m.scores),
      m.sample,
      m.sample >= 0 ? 'sample' : 'mean',
    );
    return f[f.length - 2];
  });
}

async function downloadFromDialog(page: Page): Promise<{ name: string; bytes: Buffer }> {
  const [download] = await Promise.all([
    page.waitForEvent('download', { timeout: 20000 }),
    page.locator('#export-go').click(),
  ]);
  await expect(page.locator('#export-dialog')).not.toBeVisible();
  return { name: download.suggestedFilename(), bytes: readFileSync(await download.path()) };
}

function parseGlb(bytes: Buffer): Promise<GLTF> {
  const data = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  return new Promise((resolve, reject) =>
    new GLTFLoader().parse(data as ArrayBuffer, '', resolve, reject),
  );
}

test('the export dialog writes a 30 fps BVH and a GLB of a picked character', async ({ page }) => {
  const errors = collectErrors(page);
  await openApp(page);
  expect(await pickSomeone(page, 20)).toBe(true);
  const character = await page.evaluate(
    () => (window.eigengait as AppHandle).picking.picked()?.character,
  );
  const duration = await pickedDuration(page);

  await page.locator('#export-character').click();
  await expect(page.locator('#export-dialog')).toBeVisible();
  await expect(page.locator('#export-title')).toHaveText(`Export character ${character}`);
  await page.locator('#export-format').selectOption('bvh');
  await page.locator('#export-fps').selectOption('30');
  await page.locator('#export-cycles').fill('2');
  const bvh = await downloadFromDialog(page);
  expect(bvh.name).toMatch(new RegExp(`^character-${character}-.*\\.bvh$`));
  const text = bvh.bytes.toString('utf8');
  const frameTime = Number(field(text, /Frame Time:\s*(\S+)/));
  expect(frameTime).toBeCloseTo(1 / 30, 9);
  const frames = Number(field(text, /Frames:\s*(\d+)/));
  expect(frames).toBe(2 * Math.round(duration * 30));
  const lines = text.trimEnd().split('\n');
  expect(lines.length - lines.findIndex((l) => l.startsWith('Frame Time')) - 1).toBe(frames);

  await page.locator('#export-character').click();
  // Remembered from the last use.
  await expect(page.locator('#export-cycles')).toHaveValue('2');
  await page.locator('#export-format').selectOption('glb');
  await expect(page.locator('#export-units')).toBeDisabled();
  await page.locator('#export-fps').selectOption('60');
  await expect(page.locator('#export-keep')).toHaveValue('stride');
  await page.locator('#export-keep').selectOption('speed');
  const glb = await downloadFromDialog(page);
  expect(glb.name).toMatch(new RegExp(`^character-${character}-.*\\.glb$`));
  const gltf = await parseGlb(glb.bytes);
  let skinned = 0;
  gltf.scene.traverse((o) => {
    if ((o as SkinnedMesh).isSkinnedMesh) {
      skinned++;
      expect((o as SkinnedMesh).skeleton.bones).toHaveLength(23);
    }
  });
  expect(skinned).toBeGreaterThan(0);
  expect(gltf.animations).toHaveLength(1);
  const n = Math.round(duration * 60);
  expect(gltf.animations[0].duration).toBeCloseTo((2 * n) / 60, 4);

  // The same character in a set, the set as a zip of GLBs with the options in the manifest.
  await page.locator('#add-to-set').click();
  await page.locator('#tabs [data-tab="set"]').click();
  await page.locator('#set-zip').click();
  await expect(page.locator('#export-format')).toHaveValue('glb');
  await expect(page.locator('#export-keep')).toHaveValue('speed');
  const zip = await downloadFromDialog(page);
  const files = unzipSync(new Uint8Array(zip.bytes));
  const manifestName = Object.keys(files).find((f) => f.endsWith('/manifest.json')) ?? '';
  const manifest = JSON.parse(strFromU8(files[manifestName]));
  expect(manifest.export).toMatchObject({ format: 'glb', fps: 60, cycles: 2, keep: 'speed' });
  expect(manifest.motions[0]).toMatchObject({ fps: 60, frames: 2 * n, frames_per_cycle: n });
  const member = files[manifestName.replace('manifest.json', manifest.motions[0].file)];
  expect(manifest.motions[0].file).toMatch(/^001-.*\.glb$/);
  const fromZip = await parseGlb(Buffer.from(member));
  expect(fromZip.animations[0].duration).toBeCloseTo((2 * n) / 60, 4);
  expect(errors).toEqual([]);
});

test('the dialog refuses a bad frame rate, naming it, and remembers the last good choice', async ({
  page,
}) => {
  await openApp(page);
  expect(await pickSomeone(page, 20)).toBe(true);
  await page.locator('#export-character').click();
  await page.locator('#export-fps').selectOption('custom');
  await page.locator('#export-fps-custom').fill('500');
  await page.locator('#export-go').click();
  await expect(page.locator('#export-error')).toContainText('fps');
  await expect(page.locator('#export-error')).toContainText('240');
  await expect(page.locator('#export-dialog')).toBeVisible();
  await page.locator('#export-fps-custom').fill('25');
  await page.locator('#export-format').selectOption('bvh');
  const bvh = await downloadFromDialog(page);
  expect(Number(field(bvh.bytes.toString('utf8'), /Frame Time:\s*(\S+)/))).toBeCloseTo(1 / 25, 9);

  await page.reload();
  await page.waitForFunction(() => (window.eigengait?.generation.done ?? 0) >= 1);
  expect(await pickSomeone(page, 20)).toBe(true);
  await page.locator('#export-character').click();
  await expect(page.locator('#export-fps')).toHaveValue('custom');
  await expect(page.locator('#export-fps-custom')).toHaveValue('25');
  await page.locator('#export-cancel').click();
  await expect(page.locator('#export-dialog')).not.toBeVisible();
});
