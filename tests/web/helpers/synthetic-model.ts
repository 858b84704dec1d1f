//! A stand-in for GaitModel with the exact layouts of docs/CONTRACTS.md: a sine-wave walk on a
//! CMU-sized skeleton, linear in a few parameters (stride, knee lift, arm swing, stride length,
//! cycle duration, bounce) that play the part of principal components. For the tests and
//! for the crowd benchmark's demo page (bench/crowd-demo) when the real model is not wanted; it is
//! not data.

import type { CrowdModel } from '../../../web/src/crowd/index';
import { FLOATS_PER_FRAME, FRAMES } from '../../../web/src/crowd/packing';
import { JOINT as J } from '../../../web/src/crowd/skeleton';
import { seededRandom } from '../../../web/src/crowd/variety';

// Offsets of CMU subject 07's skeleton in ASF units, converted to metres below (the CMU FAQ factor).
const UNIT = ((1 / 0.45) * 2.54) / 100;
const RAW: [string, number, [number, number, number], [number, number, number] | null][] = [
  ['Hips', -1, [0, 0, 0], null],
  ['LeftUpLeg', 0, [1.856, -1.739, 0.85], null],
  ['LeftLeg', 1, [2.368, -6.507, 0], null],
  ['LeftFoot', 2, [2.533, -6.958, 0], null],
  ['LeftToeBase', 3, [0.159, -0.438, 1.945], [0, 0, 1.007]],
  ['RightUpLeg', 0, [-1.683, -1.739, 0.85], null],
  ['RightLeg', 5, [-2.447, -6.723, 0], null],
  ['RightFoot', 6, [-2.438, -6.7, 0], null],
  ['RightToeBase', 7, [-0.209, -0.573, 2.022], [0, 0, 1.056]],
  ['LowerBack', 0, [0, 0, 0], null],
  ['Spine', 9, [-0.016, 2.24, -0.037], null],
  ['Spine1', 10, [0.055, 2.192, -0.191], null],
  ['Neck', 11, [0, 0, 0], null],
  ['Neck1', 12, [-0.124, 1.432, 0.276], null],
  ['Head', 13, [0.179, 1.462, -0.326], [0.072, 1.516, -0.145]],
  ['LeftShoulder', 11, [0, 0, 0], null],
  ['LeftArm', 15, [3.277, 0.856, 0.054], null],
  ['LeftForeArm', 16, [4.968, 0, 0], null],
  ['LeftHand', 17, [3.358, 0, 0], [0.797, 0, 0]],
  ['RightShoulder', 11, [0, 0, 0], null],
  ['RightArm', 19, [-3.277, 0.856, 0.054], null],
  ['RightForeArm', 20, [-4.968, 0, 0], null],
  ['RightHand', 21, [-3.358, 0, 0], [-0.797, 0, 0]],
];

/** Parameters (the stand-in's "components"): their mean and their spread across the samples. */
const MEAN = [0.42, 0.9, 0.35, 1.35, 1.1, 0.025];
const SPREAD = [0.12, 0.3, 0.2, 0.15, 0.12, 0.012];
const K = MEAN.length;

type Pattern = (frame: Float32Array, phase: number, amount: number) => void;
const TAU = 2 * Math.PI;
const rot = (frame: Float32Array, joint: number, axis: number, v: number) => {
  frame[6 + 3 * (joint - 1) + axis] += v;
};
const swingShape = (phase: number) => Math.max(0, Math.cos(TAU * (phase - 0.72))) ** 2;
/** Per-frame feature pattern of each parameter, linear in `amount`. */
const PATTERNS: Pattern[] = [
  (f, p, a) => {
    rot(f, J.LeftUpLeg, 0, -a * Math.cos(TAU * p));
    rot(f, J.RightUpLeg, 0, a * Math.cos(TAU * p));
  },
  (f, p, a) => {
    rot(f, J.LeftLeg, 0, a * (swingShape(p) + 0.1));
    rot(f, J.RightLeg, 0, a * (swingShape(p + 0.5) + 0.1));
  },
  (f, p, a) => {
    rot(f, J.LeftArm, 0, a * Math.cos(TAU * p));
    rot(f, J.RightArm, 0, -a * Math.cos(TAU * p));
  },
  () => {},
  () => {},
  (f, p, a) => {
    f[1] += a * Math.cos(2 * TAU * p);
  },
];

function frameOf(amounts: number[], phase: number, withRest: boolean): Float32Array {
  const f = new Float32Array(FLOATS_PER_FRAME);
  if (withRest) {
    f[0] = 0.03 * Math.sin(TAU * phase);
    f[1] = 0.9;
    f[4] = 0.06 * Math.sin(TAU * phase); // the pelvis turns with the stride
    rot(f, J.LeftUpLeg, 2, -0.33); // CMU's rest legs splay outwards; bring the knees under the hips
    rot(f, J.RightUpLeg, 2, 0.33);
    rot(f, J.LeftLeg, 2, 0.33);
    rot(f, J.RightLeg, 2, -0.33);
    rot(f, J.LeftArm, 2, -1.25);
    rot(f, J.RightArm, 2, 1.25);
    rot(f, J.LeftForeArm, 1, 0.25);
    rot(f, J.RightForeArm, 1, -0.25);
  }
  amounts.forEach((a, i) => {
    PATTERNS[i](f, phase, a);
  });
  return f;
}

function row(amounts: number[], withRest: boolean): Float32Array {
  const out = new Float32Array(FRAMES * FLOATS_PER_FRAME);
  for (let fr = 0; fr < FRAMES; fr++)
    out.set(frameOf(amounts, fr / FRAMES, withRest), fr * FLOATS_PER_FRAME);
  return out;
}

export interface SyntheticModel extends CrowdModel {
  readonly componentCount: number;
  readonly sigma: Float64Array;
  /** Random individuals: scores ~ spread x N(0, 1) (clamped to 2 sigma), winning sample uniform. */
  randomIndividuals(
    count: number,
    dims: number,
    seed: number,
  ): { scores: Float64Array; sample: Int32Array; y: Float64Array };
}

export function syntheticModel(sampleCount = 8, seed = 7): SyntheticModel {
  const random = seededRandom(seed);
  // a[j][i]: sample j's deviation from the mean on parameter i.
  const a = Array.from({ length: sampleCount }, () =>
    SPREAD.map((s) => s * (2 * random() - 1) * 1.5),
  );
  const unit = (i: number) => MEAN.map((_, k) => (k === i ? 1 : 0));
  const checkDims = (dims: number) => {
    if (!Number.isInteger(dims) || dims < 1 || dims > K)
      throw new Error(`synthetic: dims must be in 1..${K}, got ${dims}`);
  };
  return {
    framesPerCycle: FRAMES,
    jointCount: RAW.length,
    sampleCount,
    componentCount: K,
    sigma: Float64Array.from(SPREAD),
    skeletonJson: () =>
      JSON.stringify({
        joints: RAW.map(([name, parent, o, e]) => ({
          name,
          parent,
          offset: o.map((v) => v * UNIT),
          end_site: e ? e.map((v) => v * UNIT) : null,
        })),
      }),
    poseBasis(dims) {
      checkDims(dims);
      const rows: Float32Array[] = [];
      for (let j = 0; j < sampleCount; j++)
        rows.push(
          row(
            MEAN.map((m, i) => m + (i >= dims ? a[j][i] : 0)),
            true,
          ),
        );
      rows.push(row(MEAN, true));
      for (let i = 0; i < dims; i++) rows.push(row(unit(i), false));
      const out = new Float32Array(rows.length * FRAMES * FLOATS_PER_FRAME);
      rows.forEach((r, k) => {
        out.set(r, k * r.length);
      });
      return out;
    },
    scalarBasis(dims) {
      checkDims(dims);
      const scal = (v: number[]) => [v[3], v[4], 0];
      const out: number[] = [];
      for (let j = 0; j < sampleCount; j++)
        out.push(...scal(MEAN.map((m, i) => m + (i >= dims ? a[j][i] : 0))));
      out.push(...scal(MEAN));
      for (let i = 0; i < dims; i++) out.push(...scal(unit(i)));
      return Float32Array.from(out);
    },
    randomIndividuals(count, dims, s) {
      checkDims(dims);
      const r = seededRandom(s);
      const scores = new Float64Array(count * dims);
      const sample = new Int32Array(count);
      for (let c = 0; c < count; c++) {
        sample[c] = Math.floor(r() * sampleCount);
        for (let i = 0; i < dims; i++) {
          const g = Math.sqrt(-2 * Math.log(1 - r())) * Math.cos(TAU * r());
          scores[c * dims + i] = SPREAD[i] * Math.max(-2, Math.min(2, g));
        }
      }
      return { scores, sample, y: new Float64Array(count).fill(1) };
    },
  };
}
