// The scalar WebAssembly build (for browsers without SIMD128, tiled search) against the SIMD one
// (i16 screen): the same sets for the same seed (GA and direct) and the same evaluations, bit
// for bit; and the probe that picks between them says yes in Node 20, which has SIMD.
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
      // The SIMD build searches with its i16 screen, the scalar build with the tiled search.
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
});
