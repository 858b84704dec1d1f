// The BVH download, from the real WebAssembly module under Node: three.js's BVHLoader reads it
// back with the same joint rotations as the gait's features where a frame falls on a feature
// frame, at 1/fps seconds a frame and a whole number of frames a cycle, looping, in metres (or
// centimetres) with Y up, and with the gait's root motion.
import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { Quaternion, Vector3 } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { tablesFromSummary } from '../../web/src/tables';
import { defined } from './helpers/defined';

const WASM = new URL('../../web/pkg/eigengait_wasm_bg.wasm', import.meta.url);
const JS = new URL('../../web/pkg/eigengait_wasm.js', import.meta.url);
const MODEL = new URL('../../public/models/gait.egm', import.meta.url);
const ready = existsSync(WASM) && existsSync(JS) && existsSync(MODEL);
if (!ready)
  console.log(
    'SKIPPED bvh-export: needs web/pkg (bash scripts/build-wasm.sh) and public/models/gait.egm',
  );

const F = 64;
const CYCLES = 3;
const FPS = 30;

function quatOfRotationVector(v: number[]): Quaternion {
  const angle = Math.hypot(v[0], v[1], v[2]);
  return angle < 1e-12
    ? new Quaternion()
    : new Quaternion().setFromAxisAngle(
        new Vector3(v[0] / angle, v[1] / angle, v[2] / angle),
        angle,
      );
}

describe.skipIf(!ready)('BVH export round-trips through three.js BVHLoader', async () => {
  const wasm = ready ? await import(/* @vite-ignore */ JS.href) : null;
  if (wasm) wasm.initSync({ module: readFileSync(WASM) });
  const bytes = new Uint8Array(readFileSync(MODEL));
  const model = wasm ? new wasm.GaitModel(bytes) : null;
  const k = model?.componentCount ?? 0;
  const J = model?.jointCount ?? 23,
    P = 6 + 3 * (J - 1);
  const tables = model ? tablesFromSummary(model.summaryJson()) : null;
  const dims = Math.min(20, k);
  const names: string[] = model
    ? JSON.parse(model.skeletonJson()).joints.map((j: { name: string }) => j.name)
    : [];

  // A real sample's own scores, and a point between two samples (a new gait).
  const individuals: Array<[string, Float64Array, number]> = [];
  if (tables) {
    const row = (j: number) => Float64Array.from(tables.scores.subarray(j * k, j * k + dims));
    individuals.push(['sample 0', row(0), 0]);
    const a = row(1),
      b = row(2);
    individuals.push(['between samples 1 and 2', a.map((x, i) => 0.6 * x + 0.4 * b[i]), 1]);
  }

  for (const [what, scores, sample] of individuals) {
    it(`keeps the joint angles, timing, units and root motion of ${what}`, () => {
      const features: Float32Array = model.features(scores, sample, 'sample');
      const out = model.export(
        scores,
        sample,
        'sample',
        what,
        JSON.stringify({ fps: FPS, cycles: CYCLES }),
      );
      const text: string = out.text();
      const n: number = out.framesPerCycle;
      out.free();
      const { clip, skeleton } = new BVHLoader().parse(text);
      const forward = features[F * P],
        duration = features[F * P + 1];
      expect(skeleton.bones.map((b) => b.name).slice(0, 1)).toEqual(['Hips']);
      for (const n of names) expect(skeleton.bones.some((b) => b.name === n)).toBe(true);

      const hipsPos = defined(
        clip.tracks.find((t) => t.name === 'Hips.position'),
        'the Hips.position track',
      );
      const times = hipsPos.times;
      // A whole number of frames a cycle, the duration moved by at most half a frame.
      expect(n).toBe(Math.round(duration * FPS));
      expect(times.length).toBe(CYCLES * n);
      expect(text).toContain(`Frames: ${CYCLES * n}\n`);
      expect(times[1] - times[0]).toBeCloseTo(1 / FPS, 6);

      let worst = 0,
        compared = 0;
      for (let j = 1; j < J; j++) {
        const track = defined(
          clip.tracks.find((t) => t.name === `${names[j]}.quaternion`),
          `the ${names[j]}.quaternion track`,
        );
        for (let f = 0; f < times.length; f++) {
          // Frame f of a cycle sits at feature frame (f mod n) F / n: compare where that is whole.
          const at = ((f % n) * F) / n;
          if (Math.abs(at - Math.round(at)) > 1e-9) continue;
          const base = Math.round(at) * P + 6 + 3 * (j - 1);
          const want = quatOfRotationVector([
            features[base],
            features[base + 1],
            features[base + 2],
          ]);
          const got = new Quaternion().fromArray(track.values as unknown as number[], f * 4);
          worst = Math.max(worst, 2 * Math.acos(Math.min(1, Math.abs(want.dot(got)))));
          compared++;
        }
      }
      expect(compared).toBeGreaterThanOrEqual((J - 1) * CYCLES); // frame 0 of every cycle at least
      // Radians; BVH text rounds the Euler angles, and the loop repeats the cycle's frames exactly.
      expect(worst).toBeLessThan(2e-3);

      const pos = hipsPos.values;
      const y0 = pos[1];
      expect(y0).toBeGreaterThan(0.5); // metres: a person's hips, not centimetres or ASF units
      expect(y0).toBeLessThan(1.4);
      // Root motion: over whole cycles the hips travel CYCLES times the cycle's forward displacement.
      const at = (f: number) => new Vector3(pos[3 * f], 0, pos[3 * f + 2]);
      const travelled = at(n * (CYCLES - 1)).distanceTo(at(0));
      // Loose: a gait's heading change over the cycle curves the path a little.
      expect(Math.abs(travelled - forward * (CYCLES - 1))).toBeLessThan(
        0.15 * forward * (CYCLES - 1) + 0.02,
      );
    });
  }

  it('writes centimetres when asked: offsets and root positions 100 times the metres', () => {
    const [, scores, sample] = individuals[0];
    const text = (units: string) => {
      const out = model.export(scores, sample, 'sample', 'x', JSON.stringify({ units }));
      const t: string = out.text();
      out.free();
      return t;
    };
    const m = new BVHLoader().parse(text('m'));
    const cm = new BVHLoader().parse(text('cm'));
    const leg = (r: typeof m) =>
      defined(
        r.skeleton.bones.find((b) => b.name === 'LeftLeg'),
        'LeftLeg',
      ).position;
    expect(leg(cm).y).toBeCloseTo(100 * leg(m).y, 3);
    const y = (r: typeof m) =>
      defined(
        r.clip.tracks.find((t) => t.name === 'Hips.position'),
        'Hips.position',
      ).values[1];
    expect(y(cm)).toBeCloseTo(100 * y(m), 3);
  });

  it('refuses bad arguments with an eigengait error', () => {
    expect(() => model.export(Float64Array.from([1, 2]), 10 ** 6, 'sample', 'x', '{}')).toThrow(
      /^eigengait: /,
    );
    expect(() =>
      model.export(Float64Array.from([1, 2]), 0, 'sample', 'x', '{"fps":29.97}'),
    ).toThrow(/^eigengait: .*fps/);
  });
});
