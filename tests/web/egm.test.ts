// The model-file reader of the teaching views, and the plain-TypeScript evaluation function.
import { describe, expect, it } from 'vitest';
import { explainedVariance, ModelFileError, readModelTables } from '../../web/src/egm';
import { infer, membership } from '../../web/src/fuzzy';
import { writeEgm } from './helpers/egm';

const m = 3, k = 2, d = 5;
const ramp = (n: number, from: number) => Float32Array.from({ length: n }, (_, i) => from + i);
const header = { samples: [{ file: '07_01.bvh', label: 'walk' }, { file: '09_02.bvh', subject: '09', label: 'run' }, {}] };
const scores = Float32Array.from([0, 0, 2, 1, -1, 3]);
const bytes = writeEgm(header, [ramp(d, 100), ramp(k * d, 200), Float32Array.from([3, 1]), Float32Array.from([1, 0.5]), scores]);

describe('readModelTables', () => {
  it('finds eigenvalues, sigma, scores and sample sources after the header', () => {
    const t = readModelTables(bytes, m, k, d);
    expect([...t.eigenvalues]).toEqual([3, 1]);
    expect([...t.sigma]).toEqual([1, 0.5]);
    expect([...t.scores]).toEqual([...scores]);
    expect(t.samples).toEqual([
      { file: '07_01.bvh', subject: '07', gait: 'walk' },
      { file: '09_02.bvh', subject: '09', gait: 'run' },
      { file: 'sample 2', subject: '?', gait: '?' },
    ]);
  });

  it('says what is wrong with a bad file', () => {
    expect(() => readModelTables(new Uint8Array(10), m, k, d)).toThrow(/does not start with "EGM1"/);
    expect(() => readModelTables(bytes.subarray(0, bytes.length - 4), m, k, d)).toThrow(ModelFileError);
    expect(() => readModelTables(bytes, m, k, d + 1)).toThrow(/too short for 3 samples x 2 components of 6 values/);
  });

  it('gives explained variance shares that sum to one', () => {
    expect(explainedVariance(Float32Array.from([3, 1]))).toEqual([0.75, 0.25]);
  });
});

describe('fuzzy inference (paper eqs. 6-9)', () => {
  it('has triangles of half-width alpha * sigma', () => {
    expect(membership(1, 1, 2, 0.5)).toBe(1);
    expect(membership(1.5, 1, 2, 0.5)).toBeCloseTo(0.5, 12);
    expect(membership(0, 1, 2, 0.5)).toBe(0);
    expect(membership(3, 1, 2, 0.5)).toBe(0);
  });

  it('takes the min over dimensions and the max over samples', () => {
    const t = readModelTables(bytes, m, k, d);
    // Against sample 1 (2, 1): M = 1 - 0.5/2 = 0.75 and 1 - 0.25/1 = 0.75; sample 0 (0, 0): 0 on dim 0.
    const r = infer(t, [1.5, 1.25], 2, 2);
    expect(r.winner).toBe(1);
    expect(r.y).toBeCloseTo(0.75, 6);
    expect(r.mu[0]).toBe(0);
    expect([...r.winnerMemberships].map((v) => +v.toFixed(6))).toEqual([0.75, 0.75]);
    const none = infer(t, [50, 50], 2, 2);
    expect(none).toMatchObject({ y: 0, winner: -1 });
  });
});
