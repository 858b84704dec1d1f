//! The two render-to-texture passes (pose from the PCA basis, then forward kinematics) and the
//! float textures they read and write. Per frame the CPU sets two uniforms and draws two quads.

import * as THREE from 'three';
import { MAX_WIDTH, SLOTS, texelGrid, type TexelGrid } from './packing';
import { BONE_TEXELS, bonesFragment, passVertex, poseFragment } from './shaders';
import type { Skeleton } from './skeleton';

export function floatTexture(data: Float32Array, width: number, height: number): THREE.DataTexture {
  const t = new THREE.DataTexture(data, width, height, THREE.RGBAFormat, THREE.FloatType);
  t.minFilter = THREE.NearestFilter;
  t.magFilter = THREE.NearestFilter;
  t.generateMipmaps = false;
  t.needsUpdate = true;
  return t;
}

function floatTarget(g: TexelGrid): THREE.WebGLRenderTarget {
  return new THREE.WebGLRenderTarget(g.width, g.height, {
    type: THREE.FloatType,
    format: THREE.RGBAFormat,
    depthBuffer: false,
    stencilBuffer: false,
    minFilter: THREE.NearestFilter,
    magFilter: THREE.NearestFilter,
    generateMipmaps: false,
  });
}

function passMaterial(
  fragmentShader: string,
  uniforms: Record<string, THREE.IUniform>,
): THREE.ShaderMaterial {
  return new THREE.ShaderMaterial({
    vertexShader: passVertex,
    fragmentShader,
    uniforms,
    depthTest: false,
    depthWrite: false,
    blending: THREE.NoBlending,
  });
}

export class PosePasses {
  readonly poseUniforms: Record<string, THREE.IUniform>;
  readonly boneUniforms: Record<string, THREE.IUniform>;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);
  private readonly quad: THREE.Mesh;
  private readonly poseMaterial: THREE.ShaderMaterial;
  private readonly bonesMaterial: THREE.ShaderMaterial;
  private poseTarget: THREE.WebGLRenderTarget | null = null;
  private boneTarget: THREE.WebGLRenderTarget | null = null;
  boneGrid: TexelGrid = texelGrid(1, BONE_TEXELS);

  constructor(skeleton: Skeleton) {
    const common = {
      uInstances: { value: null },
      uInstPerRow: { value: 1 },
      uInstTexels: { value: 1 },
      uCount: { value: 0 },
      uTime: { value: 0 },
    };
    this.poseUniforms = {
      ...structuredCloneUniforms(common),
      uBasis: { value: null },
      uOutPerRow: { value: 1 },
      uDims: { value: 0 },
      uMeanRow: { value: 0 },
    };
    this.boneUniforms = {
      ...structuredCloneUniforms(common),
      uPose: { value: null },
      uPosePerRow: { value: 1 },
      uOutPerRow: { value: 1 },
      uHalfTurn: { value: new THREE.Vector2(1, 0) },
      uParent: { value: Array.from(skeleton.parents) },
      uOffset: {
        value: Array.from({ length: skeleton.parents.length }, (_, j) =>
          new THREE.Vector3().fromArray(skeleton.offsets, j * 3),
        ),
      },
    };
    this.poseMaterial = passMaterial(poseFragment, this.poseUniforms);
    this.bonesMaterial = passMaterial(bonesFragment, this.boneUniforms);
    this.quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), this.poseMaterial);
    this.quad.frustumCulled = false;
    this.scene.add(this.quad);
  }

  /** Sizes the targets for `count` characters; returns the bone texture (stable until the next resize). */
  resize(count: number): THREE.Texture {
    const poseGrid = texelGrid(count, SLOTS);
    this.boneGrid = texelGrid(count, BONE_TEXELS);
    if (poseGrid.height > MAX_WIDTH * 4)
      throw new Error(`crowd: ${count} characters do not fit the pose texture`);
    let pose = this.poseTarget;
    let bone = this.boneTarget;
    if (!pose || !bone || pose.height < poseGrid.height) {
      pose?.dispose();
      bone?.dispose();
      // Rounded up so that small changes of the crowd size reuse the targets.
      const rows = Math.ceil(poseGrid.height / 16) * 16;
      pose = floatTarget({ ...poseGrid, height: rows });
      bone = floatTarget({
        ...this.boneGrid,
        height: Math.ceil(this.boneGrid.height / 16) * 16,
      });
      this.poseTarget = pose;
      this.boneTarget = bone;
    }
    this.poseUniforms.uOutPerRow.value = poseGrid.perRow;
    this.boneUniforms.uPosePerRow.value = poseGrid.perRow;
    this.boneUniforms.uOutPerRow.value = this.boneGrid.perRow;
    this.boneUniforms.uPose.value = pose.texture;
    for (const u of [this.poseUniforms, this.boneUniforms]) u.uCount.value = count;
    return bone.texture;
  }

  setInstances(texture: THREE.Texture, grid: TexelGrid): void {
    for (const u of [this.poseUniforms, this.boneUniforms]) {
      u.uInstances.value = texture;
      u.uInstPerRow.value = grid.perRow;
      u.uInstTexels.value = grid.perInstance;
    }
  }

  /** Angular speed of the plaza, rad/s (plaza.ts). */
  omega = 0;

  /** Runs both passes for time t (seconds). */
  run(renderer: THREE.WebGLRenderer, t: number): void {
    if (!this.poseTarget || !this.boneTarget || this.poseUniforms.uCount.value === 0) return;
    this.poseUniforms.uTime.value = t;
    this.boneUniforms.uTime.value = t;
    const half = ((this.omega * t) % (4 * Math.PI)) / 2;
    (this.boneUniforms.uHalfTurn.value as THREE.Vector2).set(Math.cos(half), Math.sin(half));
    const previous = renderer.getRenderTarget();
    const shadowAuto = renderer.shadowMap.autoUpdate;
    renderer.shadowMap.autoUpdate = false;
    this.draw(renderer, this.poseMaterial, this.poseTarget);
    this.draw(renderer, this.bonesMaterial, this.boneTarget);
    renderer.setRenderTarget(previous);
    renderer.shadowMap.autoUpdate = shadowAuto;
  }

  /** Starts compiling both passes' programs (renderer.compile: no draw, no wait for the link).
   *  Each is compiled with its own target bound, as it is drawn, so that the program is the one
   *  its draw looks up (a target changes the output colour space in three's program key). */
  compile(renderer: THREE.WebGLRenderer): void {
    if (!this.poseTarget || !this.boneTarget) return;
    const previous = renderer.getRenderTarget();
    for (const [material, target] of [
      [this.poseMaterial, this.poseTarget],
      [this.bonesMaterial, this.boneTarget],
    ] as const) {
      this.quad.material = material;
      renderer.setRenderTarget(target);
      renderer.compile(this.scene, this.camera);
    }
    renderer.setRenderTarget(previous);
  }

  private draw(
    renderer: THREE.WebGLRenderer,
    material: THREE.ShaderMaterial,
    target: THREE.WebGLRenderTarget,
  ): void {
    this.quad.material = material;
    renderer.setRenderTarget(target);
    renderer.render(this.scene, this.camera);
  }

  /** Reads character i's bone texels back (2 x 23 RGBA floats). Slow: for checks, never per frame. */
  readBones(renderer: THREE.WebGLRenderer, i: number): Float32Array {
    const out = new Float32Array(BONE_TEXELS * 4);
    if (!this.boneTarget) return out;
    const g = this.boneGrid;
    renderer.readRenderTargetPixels(
      this.boneTarget,
      (i % g.perRow) * BONE_TEXELS,
      Math.floor(i / g.perRow),
      BONE_TEXELS,
      1,
      out,
    );
    return out;
  }

  dispose(): void {
    this.poseTarget?.dispose();
    this.boneTarget?.dispose();
    this.poseMaterial.dispose();
    this.bonesMaterial.dispose();
    this.quad.geometry.dispose();
  }
}

function structuredCloneUniforms(
  u: Record<string, THREE.IUniform>,
): Record<string, THREE.IUniform> {
  return Object.fromEntries(Object.entries(u).map(([k, v]) => [k, { value: v.value }]));
}
