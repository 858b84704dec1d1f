//! The character material: three.js's MeshStandardMaterial with its vertex stage replaced by
//! skinning from the bone texture (one instance = one character), and the matching depth
//! material so the crowd casts shadows with the same poses.

import * as THREE from 'three';
import { skinCommon } from './shaders';
import { ZONE } from './mannequin';

export interface SkinUniforms {
  uBones: THREE.IUniform<THREE.Texture | null>;
  uBonePerRow: THREE.IUniform<number>;
  uHighlight: THREE.IUniform<number>;
  uRest: THREE.IUniform<THREE.Vector3[]>;
}

const zoneColour = /* glsl */ `
  vCrowdColour = aZone < ${ZONE.skin}.5 ? aSkin : aZone < ${ZONE.shirt}.5 ? aShirt
    : aZone < ${ZONE.trousers}.5 ? aTrousers : vec3(0.06, 0.05, 0.05);
  vCrowdHighlight = gl_InstanceID == uHighlight ? 1.0 : 0.0;
`;

function patch(
  shader: THREE.WebGLProgramParametersWithUniforms,
  uniforms: SkinUniforms,
  colour: boolean,
): void {
  Object.assign(shader.uniforms, uniforms);
  const varyings = colour ? 'varying vec3 vCrowdColour;\nvarying float vCrowdHighlight;\n' : '';
  shader.vertexShader = shader.vertexShader
    .replace('#include <common>', `#include <common>\n${skinCommon}\n${varyings}`)
    .replace(
      '#include <begin_vertex>',
      colour
        ? `vec3 transformed = crowdPosition;\n${zoneColour}`
        : 'vec3 crowdNormal;\nvec3 transformed = crowdSkin(crowdNormal);',
    );
  if (colour) {
    shader.vertexShader = shader.vertexShader.replace(
      '#include <beginnormal_vertex>',
      'vec3 crowdNormal;\nvec3 crowdPosition = crowdSkin(crowdNormal);\nvec3 objectNormal = crowdNormal;',
    );
    shader.fragmentShader = shader.fragmentShader
      .replace('#include <common>', `#include <common>\n${varyings}`)
      .replace('#include <color_fragment>', 'diffuseColor.rgb *= vCrowdColour;')
      .replace(
        '#include <emissivemap_fragment>',
        // A warm tint, not a flood: the picked body keeps its shading, so its gait stays readable.
        'totalEmissiveRadiance += vCrowdHighlight * vec3(0.32, 0.26, 0.05);',
      );
  }
}

export function crowdMaterials(uniforms: SkinUniforms): {
  material: THREE.MeshStandardMaterial;
  depth: THREE.MeshDepthMaterial;
} {
  const material = new THREE.MeshStandardMaterial({
    roughness: 0.75,
    metalness: 0.0,
    flatShading: false,
  });
  material.onBeforeCompile = (shader) => patch(shader, uniforms, true);
  material.customProgramCacheKey = () => 'eigengait-crowd';
  const depth = new THREE.MeshDepthMaterial({ depthPacking: THREE.RGBADepthPacking });
  depth.onBeforeCompile = (shader) => patch(shader, uniforms, false);
  depth.customProgramCacheKey = () => 'eigengait-crowd-depth';
  return { material, depth };
}
