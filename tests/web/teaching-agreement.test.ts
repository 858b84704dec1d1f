// The teaching views explain the core's numbers: what the inference view shows of
// GaitModel.inferenceJson must be the Y and winning sample that GaitModel.evaluate (what the
// samplers use) gives, with bars whose lowest is that Y (the real WebAssembly module, in Node).
import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { type Inference, inferenceFigures } from '../../web/src/teaching/inference';
import { tablesFromSummary } from '../../web/src/tables';

const WASM = new URL('../../web/pkg/eigengait_wasm_bg.wasm', import.meta.url);
const JS = new URL('../../web/pkg/eigengait_wasm.js', import.meta.url);
const MODEL = new URL('../../public/models/gait.egm', import.meta.url);
const ready = existsSync(WASM) && existsSync(JS) && existsSync(MODEL);
if (!ready)
  console.log(
    'SKIPPED teaching-agreement: needs web/pkg (bash scripts/build-wasm.sh) and public/models/gait.egm',
  );

describe.skipIf(!ready)('teaching inference agrees with the core', async () => {
  const wasm = ready ? await import(/* @vite-ignore */ JS.href) : null;
  if (wasm) wasm.initSync({ module: readFileSync(WASM) });
  const model = wasm ? new wasm.GaitModel(new Uint8Array(readFileSync(MODEL))) : null;

  it('shows the Y and winning sample of the core on points near, between and far from the samples', () => {
    const t = tablesFromSummary(model.summaryJson());
    const dims = Math.min(20, t.componentCount);
    let seed = 99;
    const rnd = () => {
      seed = (seed * 1664525 + 1013904223) % 4294967296;
      return seed / 4294967296;
    };
    const count = 300;
    const x = new Float64Array(count * dims);
    for (let n = 0; n < count; n++) {
      const j = Math.floor(rnd() * t.sampleCount);
      const spread = n % 3; // 0: near a sample, 1: a little off, 2: far off
      for (let i = 0; i < dims; i++)
        x[n * dims + i] =
          t.scores[j * t.componentCount + i] + (rnd() - 0.5) * t.sigma[i] * [0.3, 1.5, 12][spread];
    }
    for (const alpha of [1, 2, 3]) {
      const core: Float64Array = model.evaluate(x, alpha, dims);
      let accepted = 0;
      for (let n = 0; n < count; n++) {
        const r: Inference = JSON.parse(
          model.inferenceJson(x.subarray(n * dims, (n + 1) * dims), alpha, dims),
        );
        const { bars, lowest, closest } = inferenceFigures(r, dims);
        expect(r.y).toBe(core[2 * n]);
        expect(r.mu.length).toBe(t.sampleCount);
        if (core[2 * n] > 0) {
          expect(r.winner).toBe(core[2 * n + 1]);
          expect(bars.length).toBe(dims);
          expect(bars[lowest]).toBeCloseTo(r.y, 12);
          expect(r.mu[closest[0]]).toBeCloseTo(r.y, 12);
          accepted++;
        } else {
          expect(core[2 * n + 1]).toBe(-1);
          expect([r.winner, bars.length, closest.length]).toEqual([null, 0, 0]);
        }
      }
      // The point set must exercise both outcomes, or the comparison says little.
      expect(accepted).toBeGreaterThan(10);
      expect(accepted).toBeLessThan(count);
    }
  });
});
