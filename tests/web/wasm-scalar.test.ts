// The scalar WebAssembly build (for browsers without SIMD128, tiled search) against the SIMD one
// (8-bit screen): the same sets for the same seed (GA and direct, at several alphas, dims and
// thresholds) and the same evaluations, bit for bit, on points of every kind the screen could
// get wrong; and the probe that picks between them says yes in Node 20, which has SIMD.
import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { hasSimd } from '../../web/src/wasmurl';
import { load, ready, skipNote } from './wasm-native';

const SCALAR = new URL('../../web/pkg/eigengait_wasm_scalar_bg.wasm', import.meta.url);
const JS = new URL('../../web/pkg/eigengait_wasm.js', import.meta.url);
const here = ready && existsSync(SCALAR);
if (!here) skipNote('wasm-scalar (and web/pkg/eigengait_wasm_scalar_bg.wasm)');

describe.skipIf(!here)('scalar WebAssembly build', async () => {
  const simd = await load();
  // A second instance of the glue (its own module state) holding the scalar module.
  type Wasm = typeof import('../../web/pkg/eigengait_wasm.js');
  const scalar: Wasm = here
    ? await import(/* @vite-ignore */ `${JS.href}?scalar`)
    : (null as never);
  if (here) scalar.initSync({ module: readFileSync(SCALAR) });
  const model = here
    ? new scalar.GaitModel(
        new Uint8Array(readFileSync(new URL('../../public/models/gait.egm', import.meta.url))),
      )
    : (null as never);

  it('the probe finds SIMD in Node 20', () => {
    expect(hasSimd()).toBe(true);
  });

  for (const method of ['ga', 'direct']) {
    it(`${method}: the same individuals as the SIMD build on the same seed`, () => {
      const params = JSON.stringify({ method, target: 3000, seed: 42 });
      const a = new simd.wasm.Generator(simd.model, params);
      const b = new scalar.Generator(model, params);
      // The SIMD build searches with its 8-bit screen, the scalar build with the tiled search.
      expect([a.kernel, b.kernel]).toEqual(['simd128', 'tiled']);
      while (!a.step(1000));
      while (!b.step(1000));
      expect(b.accepted).toBe(3000);
      expect(Array.from(b.scores())).toEqual(Array.from(a.scores()));
      expect(Array.from(b.y())).toEqual(Array.from(a.y()));
      expect(Array.from(b.sample())).toEqual(Array.from(a.sample()));
      expect(b.evaluations).toBe(a.evaluations);
      const xs = a.scores();
      expect(Array.from(model.evaluate(xs, 2, 20))).toEqual(
        Array.from(simd.model.evaluate(xs, 2, 20)),
      );
      a.free();
      b.free();
    });
  }

  // The direct sampler's box count and the GA away from the defaults: narrow boxes (alpha 0.7,
  // 5 dims, where the grid's steps are coarse against the boxes), a high threshold.
  for (const extra of [
    { method: 'direct', alpha: 0.7, dims: 5 },
    { method: 'direct', threshold: 0.9 },
    { method: 'ga', alpha: 0.7, dims: 5, threshold: 0.5 },
  ]) {
    it(`${JSON.stringify(extra)}: the same individuals as the SIMD build`, () => {
      const params = JSON.stringify({ ...extra, target: 2000, seed: 7 });
      const a = new simd.wasm.Generator(simd.model, params);
      const b = new scalar.Generator(model, params);
      while (!a.step(1000));
      while (!b.step(1000));
      expect(Array.from(b.scores())).toEqual(Array.from(a.scores()));
      expect(Array.from(b.sample())).toEqual(Array.from(a.sample()));
      expect(b.evaluations).toBe(a.evaluations);
      a.free();
      b.free();
    });
  }

  it('evaluations agree bit for bit on points the 8-bit grid cannot separate', () => {
    const { scores, sigma } = JSON.parse(model.summaryJson()) as {
      scores: number[][];
      sigma: number[];
    };
    // A fixed stream (mulberry32), so a failure repeats.
    let state = 12345;
    const rand = () => {
      state = (state + 0x6d2b79f5) | 0;
      let t = Math.imul(state ^ (state >>> 15), 1 | state);
      t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
      return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
    };
    const pick = () => scores[Math.floor(rand() * scores.length)];
    for (const [alpha, dims] of [
      [2, 20],
      [0.7, 5],
      [3, 7],
      [2, 64],
    ]) {
      const w = sigma.slice(0, dims).map((s) => alpha * s);
      const xs: number[] = [];
      for (let v = 0; v < 4000; v++) {
        const [a, b] = [pick(), pick()];
        for (let i = 0; i < dims; i++) {
          const kinds = [
            a[i] + (rand() - 0.5) * w[i], // near a sample
            a[i], // on a sample
            0.5 * (a[i] + b[i]), // halfway between two: ties
            0.5 * (a[i] + b[i]) + (rand() - 0.5) * 2e-9 * w[i], // a hair from halfway
            a[i] + (i === v % dims ? (rand() < 0.5 ? -1 : 1) * (1 - 1e-12) * w[i] : 0), // a box border
            3 * (a[i] + b[i]), // far out
            i === v % dims ? 1e9 : a[i], // huge
          ];
          xs.push(kinds[v % kinds.length]);
        }
      }
      const got = Array.from(simd.model.evaluate(xs, alpha, dims));
      expect(got).toEqual(Array.from(model.evaluate(xs, alpha, dims)));
      // Not vacuous: most points have a winner, some none.
      const winners = got.filter((_, k) => k % 2 === 1 && got[k] >= 0).length;
      expect(winners).toBeGreaterThan(1000);
      expect(winners).toBeLessThan(4000);
    }
  });
});
