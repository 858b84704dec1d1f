// Texture layouts: the basis and the instance data land where the GPU passes read them.
import { describe, expect, it } from 'vitest';
import {
  FLOATS_PER_FRAME,
  FRAMES,
  HEADER,
  instanceTexel,
  instanceTexels,
  MAX_WIDTH,
  packBasis,
  packInstances,
  SLOTS,
  texelGrid,
} from '../../web/src/crowd/packing';
import { buildCharacters, gaitScalars } from '../../web/src/crowd/characters';
import { syntheticModel } from './helpers/synthetic-model';

describe('basis texture', () => {
  const rows = 5;
  // Each value encodes its own float index, so any misplacement shows.
  const basis = Float32Array.from({ length: rows * FRAMES * FLOATS_PER_FRAME }, (_, k) => k);
  const packed = packBasis(basis, rows);

  it('puts float r*F*P + f*P + 3*slot + c at texel (f*SLOTS + slot, r), channel c', () => {
    expect(packed.width).toBe(FRAMES * SLOTS);
    expect(packed.width).toBeLessThanOrEqual(MAX_WIDTH);
    for (const [r, f, slot, c] of [
      [0, 0, 0, 0],
      [4, 63, 23, 2],
      [2, 17, 1, 1],
      [3, 40, 9, 0],
    ]) {
      const texel = (r * packed.width + f * SLOTS + slot) * 4 + c;
      expect(packed.data[texel]).toBe(
        r * FRAMES * FLOATS_PER_FRAME + f * FLOATS_PER_FRAME + 3 * slot + c,
      );
    }
  });

  it('covers every value exactly once', () => {
    const seen = new Set<number>();
    for (let t = 0; t < packed.data.length; t++) if (t % 4 !== 3) seen.add(packed.data[t]);
    expect(seen.size).toBe(basis.length);
  });

  it('refuses a basis of the wrong size', () => {
    expect(() => packBasis(basis.subarray(1), rows)).toThrow(/expected 5 rows/);
  });
});

describe('instance texture', () => {
  const model = syntheticModel();
  const dims = 5;
  const ind = { ...model.randomIndividuals(40, dims, 9), dims };
  const set = buildCharacters(
    1000,
    ind,
    gaitScalars(model.scalarBasis(dims), model.sampleCount, ind),
    model.sampleCount,
    4,
  );
  const { data, grid } = packInstances(set.params, set.count);

  it('wraps instances into rows no wider than MAX_WIDTH', () => {
    expect(grid.width).toBeLessThanOrEqual(MAX_WIDTH);
    expect(grid.perRow * grid.height).toBeGreaterThanOrEqual(set.count);
    expect(texelGrid(1, 46).width).toBe(Math.floor(MAX_WIDTH / 46) * 46);
  });

  it('holds each character header and scores where the shader reads them', () => {
    const read = (i: number, field: number) => {
      const [x, y] = instanceTexel(grid, i, Math.floor(field / 4));
      return data[(y * grid.width + x) * 4 + (field % 4)];
    };
    for (const i of [0, 1, 43, 44, 999]) {
      expect(read(i, HEADER.baseRow)).toBe(set.params.baseRow[i]);
      expect(read(i, HEADER.halfCos)).toBeCloseTo(Math.cos(set.params.theta0[i] / 2), 6);
      expect(read(i, HEADER.halfSin)).toBeCloseTo(Math.sin(set.params.theta0[i] / 2), 6);
      expect(read(i, HEADER.radius)).toBe(set.params.radius[i]);
      expect(read(i, HEADER.scale)).toBe(set.params.scale[i]);
      expect(read(i, HEADER.cadence)).toBe(set.params.cadence[i]);
      expect(read(i, HEADER.phase0)).toBe(set.params.phase0[i]);
      for (let k = 0; k < dims; k++) {
        expect(read(i, instanceTexels(0) * 4 + k)).toBeCloseTo(ind.scores[(i % 40) * dims + k], 6);
      }
    }
  });
});
