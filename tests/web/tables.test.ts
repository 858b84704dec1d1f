// The teaching views' tables from the model summary, and the plain-TypeScript evaluation function.
import { describe, expect, it } from 'vitest';
import { infer, membership } from '../../web/src/fuzzy';
import { tablesFromSummary } from '../../web/src/tables';

const summary = {
  sample_count: 3,
  component_count: 2,
  explained_variance_ratio: [0.75, 0.25],
  sigma: [1, 0.5],
  scores: [
    [0, 0],
    [2, 1],
    [-1, 3],
  ],
  samples: [
    { source: '07_01.bvh', subject: '07', label: 'walk' },
    { source: '09_02.bvh', subject: '09', label: 'run' },
    { source: '02_01.bvh', subject: '02', label: 'walk' },
  ],
};

describe('tablesFromSummary', () => {
  it('reads scores row-major, sigma, explained variance and sample sources', () => {
    const t = tablesFromSummary(JSON.stringify(summary));
    expect([...t.scores]).toEqual([0, 0, 2, 1, -1, 3]);
    expect([...t.sigma]).toEqual([1, 0.5]);
    expect(t.explained).toEqual([0.75, 0.25]);
    expect(t.samples[1]).toEqual({ file: '09_02.bvh', subject: '09', gait: 'run' });
  });

  it('says what is wrong with a bad summary', () => {
    expect(() => tablesFromSummary('{')).toThrow(/not JSON/);
    expect(() => tablesFromSummary(JSON.stringify({ ...summary, sigma: [1] }))).toThrow(
      /sigma should be 2 finite numbers/,
    );
    expect(() =>
      tablesFromSummary(
        JSON.stringify({
          ...summary,
          scores: [
            [0, 0],
            [1, 'x'],
            [0, 0],
          ],
        }),
      ),
    ).toThrow(/scores\[1\]/);
    expect(() => tablesFromSummary(JSON.stringify({ ...summary, component_count: 0 }))).toThrow(
      /component_count/,
    );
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
    const t = tablesFromSummary(JSON.stringify(summary));
    // Against sample 1 (2, 1): M = 1 - 0.5/2 = 0.75 and 1 - 0.25/1 = 0.75; sample 0 (0, 0): 0 on dim 0.
    const r = infer(t, [1.5, 1.25], 2, 2);
    expect(r.winner).toBe(1);
    expect(r.y).toBeCloseTo(0.75, 12);
    expect(r.mu[0]).toBe(0);
    expect([...r.winnerMemberships].map((v) => +v.toFixed(9))).toEqual([0.75, 0.75]);
    expect(infer(t, [50, 50], 2, 2)).toMatchObject({ y: 0, winner: -1 });
  });
});
