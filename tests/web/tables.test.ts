// The teaching views' tables from the model summary.
import { describe, expect, it } from 'vitest';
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
