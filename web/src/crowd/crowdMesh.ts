//! The crowd's one instanced mesh: the mannequin geometry, its skinning materials and uniforms,
//! and the per-character colour and build attributes (by random look or by Y).

import * as THREE from 'three';
import type { CharacterSet } from './characters';
import type { ColorMode } from './index';
import { buildMannequin, type MannequinMesh } from './mannequin';
import { crowdMaterials, type SkinUniforms } from './material';
import { JOINT_COUNT, type Skeleton } from './skeleton';
import { colourOfY } from './variety';

/** The per-character attributes and their sizes (floats per character). */
const INSTANCED = [
  ['aSkin', 3],
  ['aShirt', 3],
  ['aTrousers', 3],
  ['aBuild', 1],
] as const;

/** The mesh on `skeleton`'s rest pose, drawing no character until instances are set; its
 *  per-character attributes start with room for `characters`. */
export function createCrowdMesh(skeleton: Skeleton, characters: number) {
  const body = buildMannequin(skeleton);
  const uniforms: SkinUniforms = {
    uBones: { value: null },
    uBonePerRow: { value: 1 },
    uHighlight: { value: -1 },
    uRest: {
      value: Array.from({ length: JOINT_COUNT }, (_, j) =>
        new THREE.Vector3().fromArray(skeleton.rest, j * 3),
      ),
    },
  };
  const { material, depth } = crowdMaterials(uniforms);
  const geometry = mannequinGeometry(body, 0);
  makeRoom(geometry, characters);
  const mesh = new THREE.Mesh(geometry, material);
  mesh.name = 'crowd';
  mesh.customDepthMaterial = depth;
  mesh.castShadow = true;
  mesh.receiveShadow = true;
  mesh.frustumCulled = false; // the poses exist only on the GPU; three cannot bound them
  return { body, uniforms, material, depth, geometry, mesh };
}

/** Writes each character's skin, shirt, trousers and build; `y` is Y per individual. */
export function writeColours(
  geometry: THREE.InstancedBufferGeometry,
  characters: CharacterSet,
  y: Float64Array,
  colorMode: ColorMode,
): void {
  const n = characters.count;
  const attribute = (name: string) => geometry.getAttribute(name) as THREE.InstancedBufferAttribute;
  if (n > attribute('aBuild').count) {
    // three.js caps an instanced draw at the instanced attributes' size as it first drew them;
    // dropping the geometry's GPU side makes it read the new size (else a crowd grown past its
    // first size drew only as many characters as it first had). Dropped before the new
    // attributes go in, so that three frees the old buffers rather than the new ones.
    geometry.dispose();
    makeRoom(geometry, n);
  }
  const skin = attribute('aSkin'),
    shirt = attribute('aShirt'),
    trousers = attribute('aTrousers'),
    build = attribute('aBuild');
  for (let c = 0; c < n; c++) {
    const look = characters.looks[c];
    const yc = colourOfY(y[characters.individual[c]]);
    skin.setXYZ(c, ...look.skin);
    shirt.setXYZ(c, ...(colorMode === 'y' ? yc : look.shirt));
    trousers.setXYZ(
      c,
      ...(colorMode === 'y' ? (yc.map((v) => v * 0.6) as [number, number, number]) : look.trousers),
    );
    build.setX(c, characters.params.build[c]);
  }
  for (const a of [skin, shirt, trousers, build]) a.needsUpdate = true;
}

/** New per-character attributes with room for `n` characters rounded up to a power of two, so
 *  a crowd grown step by step re-creates them (and re-uploads the whole geometry) rarely. */
function makeRoom(geometry: THREE.InstancedBufferGeometry, n: number): void {
  const room = 2 ** Math.ceil(Math.log2(Math.max(1, n)));
  for (const [name, size] of INSTANCED)
    geometry.setAttribute(
      name,
      new THREE.InstancedBufferAttribute(new Float32Array(room * size), size),
    );
}

function mannequinGeometry(body: MannequinMesh, count: number): THREE.InstancedBufferGeometry {
  const g = new THREE.InstancedBufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(body.positions, 3));
  g.setAttribute('normal', new THREE.BufferAttribute(body.normals, 3));
  g.setAttribute('aRadial', new THREE.BufferAttribute(body.radial, 3));
  g.setAttribute('aZone', new THREE.BufferAttribute(body.zone, 1));
  g.setAttribute('skinIndex', new THREE.BufferAttribute(body.skinIndex, 4));
  g.setAttribute('skinWeight', new THREE.BufferAttribute(body.skinWeight, 4));
  g.setIndex(new THREE.BufferAttribute(body.index, 1));
  g.instanceCount = count;
  return g;
}
