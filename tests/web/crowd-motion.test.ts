// Root motion, spacing and picking: the CPU formula the GPU pass mirrors keeps feet planted,
// keeps characters apart and finds the character under the cursor.
import { describe, expect, it } from 'vitest';
import { buildCharacters, checkIndividuals, gaitScalars } from '../../web/src/crowd/characters';
import { CAPSULE, pickCharacter, rayCapsule } from '../../web/src/crowd/picking';
import { MAX_SPEED, MIN_SPEED, rootPlace, SPACING, YAW_OFFSET } from '../../web/src/crowd/plaza';
import { bonesFragment } from '../../web/src/crowd/shaders';
import { syntheticModel } from './helpers/synthetic-model';

const model = syntheticModel();
const dims = 6;
const ind = { ...model.randomIndividuals(300, dims, 11), dims };
const gait = gaitScalars(model.scalarBasis(dims), model.sampleCount, ind);
const set = buildCharacters(2000, ind, gait, model.sampleCount, 5);
const p = set.params;
const omega = set.layout.omega;

describe('root motion', () => {
  it('moves each character by its own stride per cycle, so feet do not slide', () => {
    let checked = 0;
    for (let c = 0; c < set.count; c++) {
      const i = set.individual[c];
      const natural = p.scale[c] * gait.forward[i] * p.cadence[c];
      if (natural <= MIN_SPEED || natural >= MAX_SPEED) continue;
      // Arc length over one cycle of the gait equals the (height-scaled) forward displacement.
      const cycle = 1 / p.cadence[c];
      const a = rootPlace(p.theta0[c], p.radius[c], omega, 3.0);
      const b = rootPlace(p.theta0[c], p.radius[c], omega, 3.0 + cycle);
      const arc = p.radius[c] * Math.abs(b.yaw - a.yaw);
      expect(arc / (p.scale[c] * gait.forward[i])).toBeCloseTo(1, 4);
      checked++;
    }
    expect(checked).toBeGreaterThan(set.count * 0.9);
  });

  it('faces where it walks', () => {
    for (const c of [0, 17, 1999]) {
      const dt = 1e-4;
      const a = rootPlace(p.theta0[c], p.radius[c], omega, 10);
      const b = rootPlace(p.theta0[c], p.radius[c], omega, 10 + dt);
      const len = Math.hypot(b.x - a.x, b.z - a.z);
      // The gait travels along local +Z; a yaw about +Y takes +Z to (sin yaw, 0, cos yaw).
      expect((b.x - a.x) / len).toBeCloseTo(Math.sin(a.yaw), 4);
      expect((b.z - a.z) / len).toBeCloseTo(Math.cos(a.yaw), 4);
    }
  });

  it('is the formula the bone pass is compiled with', () => {
    expect(bonesFragment).toContain(`cos(${(YAW_OFFSET / 2).toFixed(16)})`);
    expect(bonesFragment).toMatch(
      /vec3 root = vec3\(radius \* sinTheta, 0\.0, radius \* cosTheta\)/,
    );
  });

  it('keeps every pair of characters apart at all times', () => {
    expect(set.layout.crowded).toBe(0);
    for (const t of [0, 41.5]) {
      const places = Array.from({ length: set.count }, (_, c) =>
        rootPlace(p.theta0[c], p.radius[c], omega, t),
      );
      let worst = Infinity;
      for (let a = 0; a < set.count; a++) {
        for (let b = a + 1; b < set.count; b++) {
          const d =
            Math.hypot(places[a].x - places[b].x, places[a].z - places[b].z) /
            Math.max(p.scale[a], p.scale[b]);
          worst = Math.min(worst, d);
        }
      }
      expect(worst).toBeGreaterThanOrEqual(SPACING * 0.999);
    }
  });
});

describe('picking', () => {
  it('finds the character a ray from the camera is aimed at', () => {
    const t = 7.25;
    for (const c of [3, 250, 1800]) {
      const place = rootPlace(p.theta0[c], p.radius[c], omega, t);
      const target = [place.x, 1.0 * p.scale[c], place.z];
      // From straight above nobody stands in the way.
      const hit = pickCharacter(
        { origin: [target[0], 50, target[2]], direction: [0, -1, 0] },
        set.count,
        p.theta0,
        p.radius,
        p.scale,
        omega,
        t,
      );
      expect(hit).toBe(c);
    }
  });

  it('misses empty ground and measures the capsule', () => {
    const down = {
      origin: [0, 10, 0] as [number, number, number],
      direction: [0, -1, 0] as [number, number, number],
    };
    expect(pickCharacter(down, set.count, p.theta0, p.radius, p.scale, omega, 0)).toBe(-1); // the plaza's middle is free
    const side = {
      origin: [-5, 1, 0] as [number, number, number],
      direction: [1, 0, 0] as [number, number, number],
    };
    expect(rayCapsule(side, 0, 0, CAPSULE.bottom, CAPSULE.top, 0.3)).toBeCloseTo(4.7, 6);
    expect(rayCapsule(side, 0, 0.31, CAPSULE.bottom, CAPSULE.top, 0.3)).toBe(Infinity);
  });
});

describe('bad individuals', () => {
  const ok = {
    scores: new Float64Array(6),
    sample: new Int32Array([0, -1]),
    y: new Float64Array(2),
    dims: 3,
  };
  it('are refused with a message naming the parameter', () => {
    expect(() => checkIndividuals({ ...ok, dims: 0 }, 8, 64)).toThrow(
      /dims must be an integer in 1..64, got 0/,
    );
    expect(() => checkIndividuals({ ...ok, sample: new Int32Array([0]) }, 8, 64)).toThrow(
      /sample has 1 entries, y has 2/,
    );
    expect(() => checkIndividuals({ ...ok, scores: new Float64Array(5) }, 8, 64)).toThrow(
      /expected count 2 x dims 3/,
    );
    expect(() => checkIndividuals({ ...ok, sample: new Int32Array([0, 8]) }, 8, 64)).toThrow(
      /sample\[1\] = 8 is outside -1..7/,
    );
    expect(() =>
      checkIndividuals({ ...ok, scores: new Float64Array([0, 0, NaN, 0, 0, 0]) }, 8, 64),
    ).toThrow(/scores\[2\]/);
    expect(checkIndividuals(ok, 8, 64)).toBe(2);
  });
});
