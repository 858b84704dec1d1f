//! The benchmark's baseline: the usual three.js way, one SkinnedMesh per character with its
//! bones posed on the CPU every frame from the same PCA basis, the same characters and the same
//! plaza. Only for measuring what the GPU path saves; the app does not use it.

import * as THREE from 'three';
import {
  buildCharacters,
  checkIndividuals,
  gaitScalars,
  type CharacterSet,
} from '../../web/src/crowd/characters';
import type { CrowdModel } from '../../web/src/crowd/index';
import { buildMannequin } from '../../web/src/crowd/mannequin';
import { FLOATS_PER_FRAME, FRAMES, MAX_DIMS } from '../../web/src/crowd/packing';
import { phaseAt, rootPlace } from '../../web/src/crowd/plaza';
import { parseSkeleton, JOINT_COUNT } from '../../web/src/crowd/skeleton';

export interface BaselineCrowd {
  setIndividuals(scores: Float64Array, sample: Int32Array, y: Float64Array, dims: number): void;
  setCount(n: number): void;
  update(dt: number): void;
  /** Character c's bones (for comparing with the GPU poses). */
  bones(c: number): THREE.Bone[];
  dispose(): void;
}

export function createBaselineCrowd(
  scene: THREE.Scene,
  model: CrowdModel,
  seed = 1,
): BaselineCrowd {
  const skeleton = parseSkeleton(model.skeletonJson());
  const body = buildMannequin(skeleton);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(body.positions, 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(body.normals, 3));
  geometry.setAttribute('skinIndex', new THREE.BufferAttribute(body.skinIndex, 4));
  geometry.setAttribute('skinWeight', new THREE.BufferAttribute(body.skinWeight, 4));
  geometry.setIndex(new THREE.BufferAttribute(body.index, 1));
  const materials = Array.from(
    { length: 8 },
    (_, k) => new THREE.MeshStandardMaterial({ color: new THREE.Color().setHSL(k / 8, 0.5, 0.5) }),
  );
  const group = new THREE.Group();
  scene.add(group);
  let basis: Float32Array | null = null;
  let dims = 0;
  let individuals: {
    scores: Float64Array;
    sample: Int32Array;
    y: Float64Array;
    dims: number;
  } | null = null;
  let set: CharacterSet | null = null;
  let meshes: { mesh: THREE.SkinnedMesh; bones: THREE.Bone[] }[] = [];
  let wanted = 500;
  let time = 0;
  const rowLen = FRAMES * FLOATS_PER_FRAME;
  const v = new THREE.Vector3();
  const q = new THREE.Quaternion();
  const place = { x: 0, z: 0, yaw: 0 };

  function makeMesh(c: number): { mesh: THREE.SkinnedMesh; bones: THREE.Bone[] } {
    const bones = Array.from({ length: JOINT_COUNT }, (_, j) => {
      const b = new THREE.Bone();
      if (j > 0) b.position.fromArray(skeleton.offsets, j * 3);
      return b;
    });
    for (let j = 1; j < JOINT_COUNT; j++) bones[skeleton.parents[j]].add(bones[j]);
    const mesh = new THREE.SkinnedMesh(geometry, materials[c % materials.length]);
    mesh.add(bones[0]);
    mesh.bind(new THREE.Skeleton(bones));
    mesh.castShadow = true;
    mesh.frustumCulled = false;
    return { mesh, bones };
  }

  function rebuild(): void {
    if (!individuals) return;
    const gait = gaitScalars(model.scalarBasis(dims), model.sampleCount, individuals);
    set = buildCharacters(wanted, individuals, gait, model.sampleCount, seed);
    for (const m of meshes) group.remove(m.mesh);
    meshes = Array.from({ length: set.count }, (_, c) => makeMesh(c));
    for (const m of meshes) group.add(m.mesh);
  }

  return {
    setIndividuals(scores, sample, y, d) {
      individuals = { scores, sample, y, dims: d };
      checkIndividuals(individuals, model.sampleCount, MAX_DIMS);
      dims = d;
      basis = model.poseBasis(d);
      rebuild();
    },
    setCount(n) {
      wanted = n;
      rebuild();
    },
    update(dt) {
      if (!set || !basis) return;
      time += dt;
      const p = set.params;
      const meanRow = model.sampleCount;
      for (let c = 0; c < set.count; c++) {
        const u = phaseAt(p.phase0[c], p.cadence[c], time) * FRAMES;
        const f0 = Math.floor(u) % FRAMES,
          f1 = (f0 + 1) % FRAMES,
          a = u - Math.floor(u);
        const { mesh, bones } = meshes[c];
        for (let slot = 0; slot <= JOINT_COUNT; slot++) {
          let x = 0,
            y = 0,
            z = 0;
          for (let k = -1; k < dims; k++) {
            const row = k < 0 ? p.baseRow[c] : meanRow + 1 + k;
            const w = k < 0 ? 1 : p.scores[c * dims + k];
            const o0 = row * rowLen + f0 * FLOATS_PER_FRAME + slot * 3,
              o1 = row * rowLen + f1 * FLOATS_PER_FRAME + slot * 3;
            x += w * (basis[o0] + a * (basis[o1] - basis[o0]));
            y += w * (basis[o0 + 1] + a * (basis[o1 + 1] - basis[o0 + 1]));
            z += w * (basis[o0 + 2] + a * (basis[o1 + 2] - basis[o0 + 2]));
          }
          if (slot === 0) {
            bones[0].position.set(x, y, z);
            continue;
          }
          v.set(x, y, z);
          const angle = v.length();
          bones[slot - 1].quaternion.copy(
            angle < 1e-9 ? q.identity() : q.setFromAxisAngle(v.divideScalar(angle), angle),
          );
        }
        rootPlace(p.theta0[c], p.radius[c], set.layout.omega, time, place);
        mesh.position.set(place.x, 0, place.z);
        mesh.rotation.set(0, place.yaw, 0);
        mesh.scale.setScalar(p.scale[c]);
      }
    },
    bones(c) {
      return meshes[c]?.bones ?? [];
    },
    dispose() {
      scene.remove(group);
      geometry.dispose();
      for (const m of materials) m.dispose();
      for (const m of meshes) m.mesh.skeleton.dispose();
    },
  };
}
