// The teacher's views' pure parts: colour by a measured figure against the data's band, which
// sigma move an individual is, and the breakdown's words from a measured curve.
import { describe, expect, it } from 'vitest';
import { DEFAULTS } from '../../web/src/params';
import {
  describeBreakdown as describeCurve,
  leavesBand,
  type Curve,
} from '../../web/src/teaching/breakdown';
import { sigmaMove } from '../../web/src/views/compare';
import { colourKey, naturalness, percentile } from '../../web/src/views/naturalness';

describe('naturalness colour', () => {
  it('is 1 inside the band and falls to 0 at redBeyond past its top', () => {
    expect(naturalness('range', 0, [0, 0])).toBe(1);
    expect(naturalness('range', 7.5, [0, 0])).toBeCloseTo(0.5);
    expect(naturalness('range', 40, [0, 0])).toBe(0);
    expect(naturalness('penetration', 1.2, [0.1, 1.5])).toBe(1);
    expect(naturalness('penetration', 3, [0.1, 1.5])).toBeCloseTo(0.5);
  });
  it('takes percentiles by linear interpolation', () => {
    expect(percentile([4, 1, 3, 2, 5], 0.5)).toBe(3);
    expect(percentile([0, 10], 0.95)).toBeCloseTo(9.5);
    expect(percentile([], 0.5)).toBe(0);
  });
  it('says which figure colours the crowd and where its ends are', () => {
    expect(colourKey('range', [0, 0])).toMatch(
      /^colour: joint-range excess, measured .*up to 0\.0 °.*15 ° or more beyond/,
    );
  });
});

describe('sigmaMove', () => {
  it('lists origin by origin, component by component, + before -', () => {
    const p = { ...DEFAULTS, comps: [0, 1, 2] };
    expect(sigmaMove(0, p)).toEqual({ origin: 0, component: 0, sign: 1 });
    expect(sigmaMove(5, p)).toEqual({ origin: 0, component: 2, sign: -1 });
    expect(sigmaMove(6, p)).toEqual({ origin: 1, component: 0, sign: 1 });
  });
});

describe('the breakdown text', () => {
  const curve: Curve[] = [0, 1, 2, 3, 4, 5].map((k) => ({
    k,
    y: Math.max(0, 1 - k / 2),
    figures: { range: 5 * k, penetration: 0.3 + 0.5 * k, sliding: 20 },
  }));
  const bands = { range: [0, 0], penetration: [0.1, 1.5], sliding: [5, 60] } as const;
  it('finds where each figure leaves the data band', () => {
    expect(leavesBand(curve, 'range', [0, 0])).toBe(1);
    expect(leavesBand(curve, 'penetration', [0.1, 1.5])).toBe(3);
    expect(leavesBand(curve, 'sliding', [5, 60])).toBeNull();
  });
  it('states the measured numbers, and what Y does and does not say', () => {
    const t = describeCurve(
      curve,
      { range: [0, 0], penetration: [0.1, 1.5], sliding: [5, 60] },
      DEFAULTS,
    );
    expect(t).toContain('5 / 10 / 15 / 20 / 25 ° for k = 1..5');
    expect(t).toContain(
      'joint-range excess at k = 1; ground penetration at k = 3; foot sliding stays inside it up to k = 5',
    );
    expect(t).toContain('Y is near 0 from k = 2');
    expect(bands.range[1]).toBe(0);
  });
});
