//! From generated individuals to characters: each character plays individual (c mod count),
//! with its own phase, height, build and look, and a place on the plaza that its own gait's
//! speed decides. Pure data, no three.js.

import type { InstanceParams } from './packing';
import { clampSpeed, layoutPlaza, type PlazaLayout } from './plaza';
import { between, BUILD, HEIGHT_SCALE, randomLook, seededRandom, type Look } from './variety';

/** Cycle durations outside this range (seconds) are clamped: only broken gaits get there. */
export const DURATION_RANGE: [number, number] = [0.3, 4];

export interface Individuals {
  /** count x dims scores, row-major. */
  scores: Float64Array;
  /** Winning sample per individual, or -1 (Y = 0): then the mean is the base. */
  sample: Int32Array;
  /** Inference result Y per individual, 0..1. */
  y: Float64Array;
  dims: number;
}

/** Checks the arrays against each other and the model; throws naming the parameter at fault. */
export function checkIndividuals(ind: Individuals, sampleCount: number, maxDims: number): number {
  const { scores, sample, y, dims } = ind;
  if (!Number.isInteger(dims) || dims < 1 || dims > maxDims) {
    throw new Error(`crowd: dims must be an integer in 1..${maxDims}, got ${dims}`);
  }
  const count = y.length;
  if (sample.length !== count)
    throw new Error(`crowd: sample has ${sample.length} entries, y has ${count}`);
  if (scores.length !== count * dims) {
    throw new Error(
      `crowd: scores has ${scores.length} values, expected count ${count} x dims ${dims}`,
    );
  }
  for (let i = 0; i < count; i++) {
    if (sample[i] < -1 || sample[i] >= sampleCount) {
      throw new Error(`crowd: sample[${i}] = ${sample[i]} is outside -1..${sampleCount - 1}`);
    }
  }
  for (let i = 0; i < scores.length; i++) {
    if (!Number.isFinite(scores[i])) throw new Error(`crowd: scores[${i}] is not a finite number`);
  }
  return count;
}

/**
 * Forward displacement (metres) and duration (seconds) of each individual from `scalarBasis(dims)`:
 * base row (its sample, or the mean row m) plus scores times the components' scalars.
 */
export function gaitScalars(
  scalar: Float32Array,
  sampleCount: number,
  ind: Individuals,
): { forward: Float64Array; duration: Float64Array } {
  const { dims, scores, sample } = ind;
  if (scalar.length !== (sampleCount + 1 + dims) * 3) {
    throw new Error(
      `crowd: scalarBasis has ${scalar.length} values, expected (${sampleCount} + 1 + ${dims}) x 3`,
    );
  }
  const count = sample.length;
  const forward = new Float64Array(count);
  const duration = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    const base = baseRow(sample[i], sampleCount);
    let f = scalar[base * 3],
      d = scalar[base * 3 + 1];
    for (let k = 0; k < dims; k++) {
      const row = sampleCount + 1 + k;
      f += scores[i * dims + k] * scalar[row * 3];
      d += scores[i * dims + k] * scalar[row * 3 + 1];
    }
    forward[i] = f;
    duration[i] = d;
  }
  return { forward, duration };
}

export function baseRow(sample: number, sampleCount: number): number {
  return sample >= 0 ? sample : sampleCount;
}

export interface CharacterSet {
  count: number;
  params: InstanceParams;
  layout: PlazaLayout;
  looks: Look[];
  /** Individual each character plays. */
  individual: Int32Array;
  /** Walking speed along the path, m/s (scaled by the character's height). */
  speed: Float32Array;
}

/** Builds `n` characters from the individuals, deterministically from `seed`. */
export function buildCharacters(
  n: number,
  ind: Individuals,
  gait: { forward: Float64Array; duration: Float64Array },
  sampleCount: number,
  seed: number,
): CharacterSet {
  const random = seededRandom(seed);
  const count = ind.y.length;
  const p: InstanceParams = {
    baseRow: new Int32Array(n),
    phase0: new Float32Array(n),
    scale: new Float32Array(n),
    cadence: new Float32Array(n),
    theta0: new Float32Array(n),
    radius: new Float32Array(n),
    build: new Float32Array(n),
    scores: new Float64Array(n * ind.dims),
    dims: ind.dims,
  };
  const individual = new Int32Array(n);
  const speed = new Float32Array(n);
  const looks: Look[] = [];
  for (let c = 0; c < n && count > 0; c++) {
    const i = c % count;
    individual[c] = i;
    p.baseRow[c] = baseRow(ind.sample[i], sampleCount);
    p.phase0[c] = random();
    p.scale[c] = between(HEIGHT_SCALE, random);
    p.build[c] = between(BUILD, random);
    const duration = Math.min(DURATION_RANGE[1], Math.max(DURATION_RANGE[0], gait.duration[i]));
    p.cadence[c] = 1 / duration;
    speed[c] = clampSpeed(p.scale[c] * gait.forward[i] * p.cadence[c]);
    p.scores.set(ind.scores.subarray(i * ind.dims, (i + 1) * ind.dims), c * ind.dims);
    looks.push(randomLook(random));
  }
  const layout = layoutPlaza(speed, p.scale, random);
  p.theta0.set(layout.theta0);
  p.radius.set(layout.radius);
  return { count: n, params: p, layout, looks, individual, speed };
}
