// Our BVH writer's output (the golden fixture made by rust/core/tests/bvh_golden.rs) loads in
// three.js's BVHLoader with the joints, root motion and local rotations the writer meant.
import { readFileSync } from 'node:fs';
import { describe, expect, it, vi } from 'vitest';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { Quaternion, type QuaternionKeyframeTrack, type VectorKeyframeTrack } from 'three';
import { defined } from './helpers/defined';

interface Sidecar {
  frame_time: number;
  joints: string[];
  frames: {
    root_position: [number, number, number];
    quaternions: [number, number, number, number][];
  }[];
}

const fixture = (name: string) =>
  readFileSync(new URL(`../fixtures/bvh/${name}`, import.meta.url), 'utf8');
const expected: Sidecar = JSON.parse(fixture('golden.json'));

function load() {
  // BVHLoader reports format problems through console.error/warn and carries on: any call fails the test.
  const error = vi.spyOn(console, 'error');
  const warn = vi.spyOn(console, 'warn');
  const result = new BVHLoader().parse(fixture('golden.bvh'));
  expect(error).not.toHaveBeenCalled();
  expect(warn).not.toHaveBeenCalled();
  error.mockRestore();
  warn.mockRestore();
  return result;
}

describe('golden BVH in three.js BVHLoader', () => {
  const { skeleton, clip } = load();

  it('has the joints of the sidecar, in order', () => {
    expect(skeleton.bones.map((b) => b.name).filter((n) => n !== 'ENDSITE')).toEqual(
      expected.joints,
    );
  });

  it('keeps the frame count and frame time', () => {
    const track = defined(
      clip.tracks.find((t) => t.name === 'Hips.quaternion'),
      'the Hips.quaternion track',
    );
    expect(track.times.length).toBe(expected.frames.length);
    for (let f = 0; f < expected.frames.length; f++) {
      expect(track.times[f]).toBeCloseTo(f * expected.frame_time, 6); // times are float32
    }
  });

  it('moves the root as the sidecar says', () => {
    const track = clip.tracks.find((t) => t.name === 'Hips.position') as VectorKeyframeTrack;
    expected.frames.forEach((frame, f) => {
      for (let k = 0; k < 3; k++)
        expect(track.values[f * 3 + k]).toBeCloseTo(frame.root_position[k], 5);
    });
  });

  it('gives every joint the local rotation of the sidecar (up to quaternion sign)', () => {
    let worstDeg = 0;
    expected.joints.forEach((name, j) => {
      const track = clip.tracks.find(
        (t) => t.name === `${name}.quaternion`,
      ) as QuaternionKeyframeTrack;
      expect(track, name).toBeDefined();
      expected.frames.forEach((frame, f) => {
        const got = new Quaternion().fromArray(track.values as unknown as number[], f * 4);
        const want = new Quaternion(...frame.quaternions[j]);
        // The angle of got^-1 * want, from its vector part (accurate for tiny angles, unlike
        // acos of the dot product) and |w| (sign-blind: q and -q are the same rotation).
        const d = got.clone().invert().multiply(want);
        const deg = (2 * Math.atan2(Math.hypot(d.x, d.y, d.z), Math.abs(d.w)) * 180) / Math.PI;
        worstDeg = Math.max(worstDeg, deg);
      });
    });
    console.log(`golden BVH: worst rotation difference ${worstDeg.toExponential(2)} deg`);
    expect(worstDeg).toBeLessThan(1e-3);
  });
});
