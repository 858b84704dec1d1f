// The plain words the quality box and the scatter's legend use for a run: how many generations
// the GA took and why, and how many individuals came from generation 0.
import { describe, expect, it } from 'vitest';
import { DEFAULTS } from '../../web/src/params';
import { runSummary, titleLine } from '../../web/src/qualityview';
import { generatedLegend } from '../../web/src/teaching/scatter';

describe('runSummary', () => {
  it('says a GA run that ended in generation 0 did so because N covered the target', () => {
    expect(runSummary(40, { generations: 1 }, { ...DEFAULTS, population: 1024 })).toBe(
      'fuzzy GA: 40 gaits, all from generation 0 (its N = 1024 draws were enough for the target)',
    );
  });
  it('counts the generations of a GA that bred, with its population', () => {
    expect(runSummary(500, { generations: 76 }, { ...DEFAULTS, population: 8 })).toBe(
      'fuzzy GA: 500 gaits over 76 generations (N = 8)',
    );
    expect(runSummary(500, {}, DEFAULTS)).toBe('fuzzy GA: 500 gaits');
  });
  it('keeps the run in view when the quality box is folded: its title line', () => {
    expect(titleLine({ generations: 5 }, DEFAULTS)).toBe('Crowd quality · GA, 5 generations');
    expect(titleLine({ generations: 1 }, DEFAULTS)).toBe('Crowd quality · GA, 1 generation');
    expect(titleLine({}, { ...DEFAULTS, method: 'sigma', k: 4 })).toBe(
      'Crowd quality · sigma k = 4',
    );
  });
  it('claims no generations for the samplers that have none', () => {
    expect(runSummary(40, { generations: 0 }, { ...DEFAULTS, method: 'direct' })).toMatch(
      /^direct sampler: 40 gaits \(no generations/,
    );
    expect(runSummary(12, { generations: 0 }, { ...DEFAULTS, method: 'sigma', k: 4 })).toBe(
      'raw sigma multiples, k = 4: 12 gaits',
    );
  });
});

describe('generatedLegend', () => {
  const labels = (items: Array<[string, string]>) => items.map(([label]) => label);
  it('splits generation 0 from the later generations', () => {
    expect(labels(generatedLegend(500, 8, 76))).toEqual(['gen. 0 (8)', 'gen. 1-75 (492)']);
    expect(labels(generatedLegend(20, 15, 2))).toEqual(['gen. 0 (15)', 'gen. 1 (5)']);
  });
  it('shows generation 0 alone when it filled the target, and no split without generations', () => {
    expect(labels(generatedLegend(40, 40, 1))).toEqual(['gen. 0 (40)']);
    expect(labels(generatedLegend(40, null, 0))).toEqual(['generated (40)']);
  });
});
