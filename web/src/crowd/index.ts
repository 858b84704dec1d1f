//! The crowd: thousands of skinned mannequins, each playing its own generated gait, in a
//! handful of draw calls. Poses are rebuilt on the GPU from the PCA basis (gpuPose.ts), so a
//! frame costs the CPU two uniforms and three draws whatever the crowd size.
//!
//! API (all units metres, seconds, radians):
//!   const crowd = createCrowd({ renderer, scene, model, seed?, stage? });
//!     model: { skeletonJson(), poseBasis(dims), scalarBasis(dims), framesPerCycle, jointCount,
//!              sampleCount } — a GaitModel (docs/CONTRACTS.md) or a stand-in with the same layouts.
//!     stage (default true): also add a ground plane, lights and shadows sized to the plaza.
//!   crowd.setIndividuals(scores, sample, y, dims)  scores: Float64Array count x dims row-major,
//!     sample: Int32Array (winning sample or -1), y: Float64Array (Y per individual, 0..1).
//!   crowd.setCount(n)             characters (0..MAX_CHARACTERS); they reuse individuals cyclically.
//!   crowd.setColorMode('variety' | 'y')   clothes by random look, or by Y (teal natural -> red broken).
//!   crowd.setColourValues(v | null)  per individual 0..1 (1 natural) to colour by instead of Y.
//!   crowd.setTime(t)              sets the clock (seconds) instead of advancing it.
//!   inPlace (option): every character walks on the spot at the origin facing +X, phase 0 at
//!     t = 0, height scale 1 (the solo and compare views; see inplace.ts).
//!   crowd.update(dt)              advances time by dt seconds and runs the pose passes;
//!                                 call it before renderer.render(scene, camera).
//!   crowd.pick(ndcX, ndcY, camera) -> character index or -1 (CPU, no GPU read-back).
//!   crowd.worldPosition(i, target?) -> THREE.Vector3 of character i's hips now.
//!   crowd.individualOf(i)         individual that character i plays (index into setIndividuals).
//!   crowd.highlight(i)            glow on one character (-1: none).
//!   crowd.extent()                radius of the plaza in metres (for cameras).
//!   crowd.stats() -> { drawCalls, characters, triangles, crowded }: draw calls the crowd adds
//!     per frame (passes + mesh + shadow), characters drawn,
//!     triangles per character, characters that found no free place on the plaza.
//!   crowd.compilePasses()        starts compiling the pose passes' programs (renderer.compile of
//!     the scene does not reach them: they draw their own scene); see shadergate.ts.
//!   crowd.readBones(i) -> Float32Array: character i's bone texels read back from the GPU (for checks
//!     only, it stalls): per joint j, texel 2j = world rotation quaternion (x, y, z, w), texel 2j+1 =
//!     (world position of joint j in metres, height scale).
//!   crowd.dispose()
//! Errors are thrown as Error('crowd: ...') naming the parameter and its allowed range.

import * as THREE from 'three';
import {
  buildCharacters,
  checkIndividuals,
  gaitScalars,
  type CharacterSet,
  type Individuals,
} from './characters';
import { createCrowdMesh, writeColours } from './crowdMesh';
import { floatTexture, PosePasses } from './gpuPose';
import { FRAMES, MAX_DIMS, packBasis, packInstances } from './packing';
import { pickCharacter } from './picking';
import { rootPlace } from './plaza';
import { parseSkeleton, JOINT_COUNT, type Skeleton } from './skeleton';
import { createStage, type Stage } from './stage';
import { holdInPlace } from './inplace';

export const MAX_CHARACTERS = 20000;

export interface CrowdModel {
  skeletonJson(): string;
  poseBasis(dims: number): Float32Array;
  scalarBasis(dims: number): Float32Array;
  readonly framesPerCycle: number;
  readonly jointCount: number;
  readonly sampleCount: number;
}

export type ColorMode = 'variety' | 'y';

export interface CrowdStats {
  drawCalls: number;
  characters: number;
  triangles: number;
  crowded: number;
}

export interface Crowd {
  setIndividuals(scores: Float64Array, sample: Int32Array, y: Float64Array, dims: number): void;
  setCount(n: number): void;
  setColorMode(mode: ColorMode): void;
  setColourValues(values: Float64Array | null): void;
  update(dtSeconds: number): void;
  setTime(t: number): void;
  pick(ndcX: number, ndcY: number, camera: THREE.Camera): number;
  worldPosition(i: number, target?: THREE.Vector3): THREE.Vector3;
  individualOf(i: number): number;
  highlight(i: number): void;
  readBones(i: number): Float32Array;
  /** Starts compiling the pose passes' programs, which a scene's compile does not reach. */
  compilePasses(): void;
  extent(): number;
  stats(): CrowdStats;
  readonly mesh: THREE.Mesh;
  readonly time: number;
  dispose(): void;
}

export interface CrowdOptions {
  renderer: THREE.WebGLRenderer;
  scene: THREE.Scene;
  model: CrowdModel;
  seed?: number;
  stage?: boolean;
  inPlace?: boolean;
}

export function createCrowd(opts: CrowdOptions): Crowd {
  const { renderer, scene, model } = opts;
  if (model.framesPerCycle !== FRAMES || model.jointCount !== JOINT_COUNT) {
    throw new Error(
      `crowd: the model has ${model.framesPerCycle} frames and ${model.jointCount} joints; the crowd needs ${FRAMES} and ${JOINT_COUNT}`,
    );
  }
  const seed = opts.seed ?? 1;
  const skeleton = parseSkeleton(model.skeletonJson());
  const sampleCount = model.sampleCount;
  const passes = new PosePasses(skeleton);
  const stage: Stage | null = opts.stage === false ? null : createStage(scene, renderer);
  let wanted = 500;
  // Room for the crowd's first size: the first result then writes into the attributes the
  // stand-in's frames uploaded instead of growing them.
  const { body, uniforms, material, depth, geometry, mesh } = createCrowdMesh(skeleton, wanted);
  scene.add(mesh);

  let individuals: Individuals | null = null;
  let gait: { forward: Float64Array; duration: Float64Array } | null = null;
  let basisTexture: THREE.DataTexture | null = null;
  let instanceTexture: THREE.DataTexture | null = null;
  let characters: CharacterSet | null = null;
  let basisDims = -1;
  let colorMode: ColorMode = 'variety';
  let colourValues: Float64Array | null = null;
  let time = 0;

  /** Puts a character set on the GPU: instances, pose targets, colours (by `y`). */
  function upload(set: CharacterSet, y: Float64Array): void {
    const n = set.count;
    const packed = packInstances(set.params, n);
    instanceTexture?.dispose();
    instanceTexture = floatTexture(packed.data, packed.grid.width, packed.grid.height);
    uniforms.uBones.value = passes.resize(n);
    uniforms.uBonePerRow.value = passes.boneGrid.perRow;
    passes.setInstances(instanceTexture, packed.grid);
    passes.omega = set.layout.omega;
    writeColours(geometry, set, y, colorMode);
    geometry.instanceCount = n;
  }

  function rebuild(): void {
    if (!individuals || !gait) return;
    const n = individuals.y.length === 0 ? 0 : wanted;
    characters = buildCharacters(n, individuals, gait, sampleCount, seed);
    if (opts.inPlace) holdInPlace(characters);
    upload(characters, colourValues ?? individuals.y);
    // Only real characters size the ground and the shadow: the stand-in's plaza is a few metres
    // wide, and fitting to it shrank the ground under the default camera until the first result.
    stage?.fit(characters.layout.extent);
  }

  // Until the first individuals are set, the crowd draws one stand-in of size zero (every vertex
  // at the origin, so nothing shows) through the same passes and materials: the frames before
  // a result compile and link every program the crowd draws with (its pose passes and shadow
  // too) and set up their targets, which the first frame that shows the crowd would otherwise
  // do (time to first crowd, docs/figures-ga.md). It is no character: stats, picking and
  // positions know only `characters`.
  upload(standIn(sampleCount, seed), Float64Array.of(1));

  const ray = new THREE.Raycaster();
  const pointer = new THREE.Vector2();
  // Scratch for worldPosition, which the follow camera calls every frame.
  const place = { x: 0, z: 0, yaw: 0 };
  const hips = hipsHeight(skeleton);
  return {
    mesh,
    get time() {
      return time;
    },
    setIndividuals(scores, sample, y, dims) {
      // Values measured for the previous individuals do not describe these.
      colourValues = null;
      const ind = { scores, sample, y, dims };
      checkIndividuals(ind, sampleCount, MAX_DIMS);
      const scalar = model.scalarBasis(dims);
      const g = gaitScalars(scalar, sampleCount, ind);
      if (dims !== basisDims) {
        basisTexture?.dispose();
        basisTexture = uploadBasis(passes, model, dims);
        basisDims = dims;
      }
      individuals = ind;
      gait = g;
      rebuild();
    },
    setCount(n) {
      if (!Number.isInteger(n) || n < 0 || n > MAX_CHARACTERS) {
        throw new Error(`crowd: count must be an integer in 0..${MAX_CHARACTERS}, got ${n}`);
      }
      // The page calls this on every parameter change; only a new size needs new characters.
      if (n === wanted) return;
      wanted = n;
      rebuild();
    },
    setColorMode(mode) {
      if (mode !== 'variety' && mode !== 'y')
        throw new Error(`crowd: colour mode must be 'variety' or 'y', got ${String(mode)}`);
      if (mode === colorMode) return;
      colorMode = mode;
      if (characters && individuals)
        writeColours(geometry, characters, colourValues ?? individuals.y, colorMode);
    },
    setColourValues(values) {
      colourValues = values;
      if (characters && individuals)
        writeColours(geometry, characters, colourValues ?? individuals.y, colorMode);
    },
    setTime(t) {
      if (Number.isFinite(t)) time = t;
      passes.run(renderer, time);
    },
    update(dt) {
      if (Number.isFinite(dt) && dt > 0) time += Math.min(dt, 0.25); // a long stall does not jump the crowd
      passes.run(renderer, time);
    },
    pick(ndcX, ndcY, camera) {
      if (!characters) return -1;
      ray.setFromCamera(pointer.set(ndcX, ndcY), camera);
      return pickOnPlaza(characters, ray.ray, time);
    },
    worldPosition(i, target = new THREE.Vector3()) {
      if (!characters || i < 0 || i >= characters.count) return target.set(0, 0, 0);
      const p = characters.params;
      rootPlace(p.theta0[i], p.radius[i], characters.layout.omega, time, place);
      return target.set(place.x, hips * p.scale[i], place.z);
    },
    individualOf(i) {
      return characters && i >= 0 && i < characters.count ? characters.individual[i] : -1;
    },
    readBones(i) {
      return passes.readBones(renderer, i);
    },
    compilePasses() {
      passes.compile(renderer);
    },
    highlight(i) {
      uniforms.uHighlight.value = Number.isInteger(i) ? i : -1;
    },
    extent() {
      return characters?.layout.extent ?? 0;
    },
    stats() {
      const n = characters?.count ?? 0;
      const meshCalls = n > 0 ? (mesh.castShadow && renderer.shadowMap.enabled ? 2 : 1) : 0;
      const triangles = body.index.length / 3;
      const crowded = characters?.layout.crowded ?? 0;
      return { drawCalls: (n > 0 ? 2 : 0) + meshCalls, characters: n, triangles, crowded };
    },
    dispose() {
      scene.remove(mesh);
      geometry.dispose();
      material.dispose();
      depth.dispose();
      basisTexture?.dispose();
      instanceTexture?.dispose();
      passes.dispose();
      stage?.dispose();
    },
  };
}

/** One character of height scale 0 standing at the plaza's centre, on the mean gait. */
function standIn(sampleCount: number, seed: number): CharacterSet {
  const one = {
    scores: new Float64Array(1),
    sample: Int32Array.of(-1),
    y: Float64Array.of(1),
    dims: 1,
  };
  const set = buildCharacters(
    1,
    one,
    { forward: Float64Array.of(0), duration: Float64Array.of(1) },
    sampleCount,
    seed,
  );
  set.params.scale[0] = 0;
  set.params.radius[0] = 0;
  return set;
}

/** The character a ray hits at `time` (the plaza's circles, on the CPU), or -1. */
function pickOnPlaza(characters: CharacterSet, ray: THREE.Ray, time: number): number {
  const { origin: o, direction: d } = ray;
  const p = characters.params;
  return pickCharacter(
    { origin: [o.x, o.y, o.z], direction: [d.x, d.y, d.z] },
    characters.count,
    p.theta0,
    p.radius,
    p.scale,
    characters.layout.omega,
    time,
  );
}

/** The PCA pose basis for `dims` components as the pose pass's texture (rows: the per-sample
 *  bases, the mean, the components). */
function uploadBasis(passes: PosePasses, model: CrowdModel, dims: number): THREE.DataTexture {
  const packed = packBasis(model.poseBasis(dims), model.sampleCount + 1 + dims);
  const texture = floatTexture(packed.data, packed.width, packed.height);
  passes.poseUniforms.uBasis.value = texture;
  passes.poseUniforms.uDims.value = dims;
  passes.poseUniforms.uMeanRow.value = model.sampleCount;
  return texture;
}

/** Hips height of the rest skeleton above the feet's lowest end, metres. */
function hipsHeight(s: Skeleton): number {
  let low = 0;
  for (let j = 0; j < s.parents.length; j++) low = Math.min(low, s.rest[j * 3 + 1]);
  return -low;
}
