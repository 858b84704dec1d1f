// The GLB export, from the real WebAssembly module under Node, read by three.js's GLTFLoader:
// a skinned mannequin on the 23 joints (the same body as the app's TypeScript mannequin, vertex
// by vertex), one animation lasting frames / fps, bone rotations equal to the BVH export's, and
// no error or warning from Khronos's glTF validator.
import { describe, expect, it } from 'vitest';
import {
  type AnimationClip,
  type BufferAttribute,
  Matrix4,
  Quaternion,
  type SkinnedMesh,
  Vector3,
} from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { buildMannequin, INFLUENCES } from '../../web/src/crowd/mannequin';
import { parseSkeleton } from '../../web/src/crowd/skeleton';
import validator from 'gltf-validator';
import { tablesFromSummary } from '../../web/src/tables';
import { defined } from './helpers/defined';
import { load, ready, skipNote } from './wasm-native';

skipNote('glb-export');

function parseGlb(bytes: Uint8Array): Promise<GLTF> {
  const data = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  return new Promise((resolve, reject) =>
    new GLTFLoader().parse(data as ArrayBuffer, '', resolve, reject),
  );
}

function skinnedMeshes(gltf: GLTF): SkinnedMesh[] {
  const out: SkinnedMesh[] = [];
  gltf.scene.traverse((o) => {
    if ((o as SkinnedMesh).isSkinnedMesh) out.push(o as SkinnedMesh);
  });
  return out;
}

function quaternionAt(clip: AnimationClip, bone: string, key: number): Quaternion {
  const track = clip.tracks.find((t) => t.name === `${bone}.quaternion`);
  if (!track) throw new Error(`no quaternion track for ${bone}`);
  return new Quaternion().fromArray(track.values as unknown as number[], key * 4);
}

describe.skipIf(!ready)('GLB export read by three.js GLTFLoader', async () => {
  const { model } = await load();
  const k = model?.componentCount ?? 0;
  const tables = model ? tablesFromSummary(model.summaryJson()) : null;
  const dims = Math.min(20, k);
  const scores = Float64Array.from(tables ? tables.scores.subarray(5 * k, 5 * k + dims) : []);
  const skeletonJson: string = model ? model.skeletonJson() : '{}';
  const names: string[] = model
    ? JSON.parse(skeletonJson).joints.map((j: { name: string }) => j.name)
    : [];
  const exportAs = (options: object) =>
    model.export(scores, 5, 'sample', 'sample 5', JSON.stringify(options));

  for (const [fps, cycles] of [
    [30, 1],
    [24, 3],
    [60, 2],
  ]) {
    it(`holds a skinned mannequin and one ${fps} fps animation of ${cycles} cycle(s)`, async () => {
      const glb = exportAs({ format: 'glb', fps, cycles });
      expect(glb.format).toBe('glb');
      expect(glb.fps).toBe(fps);
      expect(glb.frames).toBe(cycles * glb.framesPerCycle);
      const gltf = await parseGlb(glb.bytes());
      const meshes = skinnedMeshes(gltf);
      expect(meshes.length).toBeGreaterThan(0);
      const bones = meshes[0].skeleton.bones;
      expect(bones.map((b) => b.name)).toEqual(names);
      expect(gltf.animations).toHaveLength(1);
      const clip = gltf.animations[0];
      expect(clip.duration).toBeCloseTo(glb.frames / fps, 5);
      const hips = defined(
        clip.tracks.find((t) => t.name === 'Hips.position'),
        'the Hips.position track',
      );
      expect(hips.times[1] - hips.times[0]).toBeCloseTo(1 / fps, 6);

      // The same options as BVH: every bone's rotation at every 7th key agrees. Compared by
      // component (both are float32 quaternions; acos of their dot would amplify float32
      // rounding to ~1e-3 rad).
      const bvh = exportAs({ format: 'bvh', fps, cycles });
      expect(bvh.frames).toBe(glb.frames);
      const { clip: bvhClip } = new BVHLoader().parse(bvh.text());
      let worst = 0;
      for (const name of names) {
        for (let key = 0; key < glb.frames; key += 7) {
          const a = quaternionAt(clip, name, key);
          const b = quaternionAt(bvhClip, name, key);
          const sign = a.dot(b) < 0 ? -1 : 1;
          worst = Math.max(
            worst,
            Math.abs(a.x - sign * b.x),
            Math.abs(a.y - sign * b.y),
            Math.abs(a.z - sign * b.z),
            Math.abs(a.w - sign * b.w),
          );
        }
      }
      expect(worst).toBeLessThan(1e-5);
      // The closing key is the next cycle's frame 0: same joint angles as key 0.
      const last = quaternionAt(clip, 'LeftLeg', glb.frames);
      expect(Math.abs(last.dot(quaternionAt(clip, 'LeftLeg', 0)))).toBeGreaterThan(1 - 1e-6);
    });
  }

  it("passes Khronos's glTF validator without errors or warnings", async () => {
    for (const options of [{ format: 'glb' }, { format: 'glb', fps: 120, cycles: 4 }]) {
      const report = await validator.validateBytes(exportAs(options).bytes());
      expect(report.issues.messages, JSON.stringify(options)).toEqual([]);
      expect(report.issues.numErrors + report.issues.numWarnings).toBe(0);
    }
  });

  it("carries the app's mannequin: the same vertices and skin weights as the TypeScript one", async () => {
    const gltf = await parseGlb(exportAs({ format: 'glb' }).bytes());
    const mesh = skinnedMeshes(gltf)[0];
    const body = buildMannequin(parseSkeleton(skeletonJson));
    const g = mesh.geometry;
    const n = body.positions.length / 3;
    expect(g.attributes.position.count).toBe(n);
    // The GLB stands the bind pose on the floor; the Hips inverse bind matrix takes it back to
    // the TypeScript mesh's frame (Hips at the origin).
    const toHips = new Matrix4().copy(mesh.skeleton.boneInverses[0]);
    let worstPosition = 0,
      worstWeight = 0;
    const v = new Vector3();
    for (let i = 0; i < n; i++) {
      v.fromBufferAttribute(g.attributes.position as BufferAttribute, i).applyMatrix4(toHips);
      worstPosition = Math.max(
        worstPosition,
        v.distanceTo(new Vector3().fromArray(body.positions, i * 3)),
      );
      const weightOf = (joints: ArrayLike<number>, weights: ArrayLike<number>, at: number) => {
        const m = new Map<number, number>();
        for (let c = 0; c < INFLUENCES; c++)
          if (weights[at + c] > 0) m.set(joints[at + c], weights[at + c]);
        return m;
      };
      const ours = weightOf(body.skinIndex, body.skinWeight, i * INFLUENCES);
      const theirs = weightOf(
        g.attributes.skinIndex.array as ArrayLike<number>,
        g.attributes.skinWeight.array as ArrayLike<number>,
        i * 4,
      );
      expect([...theirs.keys()].sort()).toEqual([...ours.keys()].sort());
      for (const [j, w] of ours)
        worstWeight = Math.max(worstWeight, Math.abs(w - (theirs.get(j) ?? Number.NaN)));
    }
    expect(worstPosition).toBeLessThan(1e-5); // metres
    expect(worstWeight).toBeLessThan(1e-6);
    // Same triangles, in the same order, split by material zone.
    const triangles = skinnedMeshes(gltf).reduce(
      (t, m) => t + defined(m.geometry.index, 'an index').count / 3,
      0,
    );
    expect(triangles).toBe(body.index.length / 3);
  });

  it('keeps the root travel, or removes it in place, with the speed reported either way', async () => {
    const travel = async (options: object) => {
      const out = exportAs({ format: 'glb', cycles: 2, ...options });
      const clip = (await parseGlb(out.bytes())).animations[0];
      const hips = defined(
        clip.tracks.find((t) => t.name === 'Hips.position'),
        'the Hips.position track',
      ).values;
      const last = hips.length - 3;
      return { metres: Math.hypot(hips[last] - hips[0], hips[last + 2] - hips[2]), out };
    };
    const moving = await travel({});
    const still = await travel({ inPlace: true });
    const seconds = moving.out.frames / moving.out.fps;
    expect(moving.metres).toBeGreaterThan(0.8 * moving.out.speed * seconds);
    expect(still.metres).toBeLessThan(0.01);
    expect(still.out.speed).toBeCloseTo(moving.out.speed, 9);
  });

  it('refuses bad options with an eigengait error naming the option', () => {
    expect(() => exportAs({ fps: 241 })).toThrow(/^eigengait: .*fps/);
    expect(() => exportAs({ cycles: 0 })).toThrow(/^eigengait: .*cycles/);
    expect(() => exportAs({ format: 'fbx' })).toThrow(/^eigengait: .*format/);
    expect(() => exportAs({ format: 'glb' }).text()).toThrow(/^eigengait: .*binary/);
  });
});
