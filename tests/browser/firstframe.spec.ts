// The first crowd on page load: the frame that first shows it compiles no program (they are
// all compiled and linked by the frames before the result, with the crowd's stand-in), the
// stand-in leaves the ground as the stage first laid it, and a crowd grown past the size it was
// first drawn at draws every character and frees the buffers it outgrew.
import { expect, type Page, test } from '@playwright/test';
import type { AppHandle } from '../../web/src/handle';
import { collectErrors, openApp, SMALL, waitFrames } from './helpers';

/** Holds the worker's script until `release` is called, so no result can come before the page
 *  has drawn the frames it draws before one. */
async function holdWorker(page: Page): Promise<() => void> {
  let release = () => {};
  const held = new Promise<void>((r) => {
    release = r;
  });
  await page.route('**/assets/worker-*.js', async (route) => {
    await held;
    await route.continue();
  });
  return release;
}

/** Waits until the page's handle exists and its view has drawn `n` frames. */
async function waitForFrames(page: Page, n: number): Promise<void> {
  await page.waitForFunction((k) => (window.eigengait?.view.frames() ?? 0) >= k, n, {
    timeout: 60000,
  });
}

test('the frame that first shows the crowd compiles no program', async ({ page }) => {
  const errors = collectErrors(page);
  await page.addInitScript(() => {
    const made: number[] = [];
    (window as unknown as { programsMadeAt: number[] }).programsMadeAt = made;
    const create = WebGL2RenderingContext.prototype.createProgram;
    WebGL2RenderingContext.prototype.createProgram = function (this: WebGL2RenderingContext) {
      made.push(performance.now());
      return create.call(this);
    };
  });
  const release = await holdWorker(page);
  await page.goto(`./?${SMALL}`);
  // The stand-in's frame (a timeout after the links) must come before the result for the
  // result's frame to find every program made; held here, the order does not hang on the load.
  await waitForFrames(page, 1);
  release();
  await page.waitForFunction(
    () => performance.getEntriesByName('eigengait:first-frame').length > 0,
    null,
    { timeout: 60000 },
  );
  const { before, after, framesAtResult } = await page.evaluate(() => {
    const mark = performance.getEntriesByName('eigengait:first-result')[0] as PerformanceMark;
    const made = (window as unknown as { programsMadeAt: number[] }).programsMadeAt;
    return {
      before: made.filter((t) => t < mark.startTime).length,
      after: made.filter((t) => t >= mark.startTime).length,
      framesAtResult: (mark.detail as { frames: number }).frames,
    };
  });
  expect(
    framesAtResult,
    'the stand-in frame was drawn before the first result',
  ).toBeGreaterThanOrEqual(1);
  // The scene's three, the crowd's shadow and its two pose passes.
  expect(before).toBeGreaterThanOrEqual(6);
  expect(after).toBe(0);
  expect(errors).toEqual([]);
});

test('before the first result the ground is as the stage laid it, wider than the camera is far', async ({
  page,
}) => {
  const errors = collectErrors(page);
  const release = await holdWorker(page);
  await page.goto(`./?${SMALL}`);
  await waitForFrames(page, 2);
  const before = await page.evaluate(() => {
    const view = (window.eigengait as AppHandle).view;
    const ground = view.crowd.mesh.parent?.getObjectByName('ground');
    const c = view.camera.position;
    return {
      results: window.eigengait?.generation.done ?? -1,
      radius: ground?.scale.x ?? 0,
      camera: Math.hypot(c.x, c.z),
    };
  });
  release();
  expect(before.results, 'the worker was held, so no result was in yet').toBe(0);
  // createStage fits a 20 m plaza: ground radius 3 x (20 + 5) m. The stand-in (a 5 m plaza) made
  // it 30 m, and the default camera stood off the ground's edge.
  expect(before.radius).toBe(75);
  expect(before.radius).toBeGreaterThan(before.camera * 1.5);
  await page.waitForFunction(() => (window.eigengait?.generation.done ?? 0) >= 1, null, {
    timeout: 60000,
  });
  expect(errors).toEqual([]);
});

test('a crowd grown past the size it was first drawn at draws every character and leaks no GPU buffer', async ({
  page,
}) => {
  const errors = collectErrors(page);
  await page.addInitScript(() => {
    // GPU buffers made less those deleted: a growth that freed the new attributes' buffers
    // instead of the old ones left the old four alive.
    const live = { buffers: 0 };
    (window as unknown as { live: typeof live }).live = live;
    const proto = WebGL2RenderingContext.prototype;
    const create = proto.createBuffer,
      remove = proto.deleteBuffer;
    proto.createBuffer = function (this: WebGL2RenderingContext) {
      live.buffers++;
      return create.call(this);
    };
    proto.deleteBuffer = function (this: WebGL2RenderingContext, b: WebGLBuffer | null) {
      if (b) live.buffers--;
      return remove.call(this, b);
    };
  });
  await openApp(page, 'crowd=2&target=40');
  await waitFrames(page, 2);
  const liveBuffers = () =>
    page.evaluate(() => (window as unknown as { live: { buffers: number } }).live.buffers);
  const before = await liveBuffers();
  // The first draws had room for 512 characters at most (the crowd's first size, 500, rounded
  // up); 600 is more.
  await page.evaluate(() => (window.eigengait as AppHandle).view.crowd.setCount(600));
  await waitFrames(page, 2);
  expect(await liveBuffers(), 'GPU buffers alive after the growth as before it').toBe(before);
  const drawn = await page.evaluate(() => {
    const view = (window.eigengait as AppHandle).view;
    const stats = view.crowd.stats();
    // three counts an instanced draw's triangles from the instance count it drew (after its cap).
    // The frame's last render is the scene's: the crowd (and its shadow), and the ground.
    const ground = view.crowd.mesh.parent?.getObjectByName('ground') as
      | { geometry: { index: { count: number } } }
      | undefined;
    return {
      triangles: view.renderer.info.render.triangles,
      ground: (ground?.geometry.index.count ?? 0) / 3,
      perCharacter: stats.triangles,
      crowdDraws: stats.drawCalls - 2, // less the two pose passes
      characters: stats.characters,
    };
  });
  expect(drawn.characters).toBe(600);
  // The old code drew at most 500 characters' triangles per crowd draw.
  expect(drawn.triangles).toBe(drawn.crowdDraws * 600 * drawn.perCharacter + drawn.ground);
  expect(errors).toEqual([]);
});
