//! GLSL of the two render-to-texture passes that rebuild every character's pose on the GPU
//! from the PCA basis, and of the skinning chunk of the character material. Layouts and the
//! root-motion formula come from packing.ts and plaza.ts; constants are spliced in from there.

import { FRAMES, SLOTS, INSTANCE_HEADER_TEXELS, MAX_DIMS, HEADER } from './packing';
import { JOINT_COUNT } from './skeleton';
import { YAW_OFFSET } from './plaza';

/** Texels per instance in the bone texture: world rotation quaternion, then translation + scale. */
export const BONE_TEXELS = 2 * JOINT_COUNT;
/** Deepest joint chain of the canonical skeleton is 8; a little headroom. */
const MAX_DEPTH = 12;

const quatMath = /* glsl */ `
vec4 crowdQuatMul(vec4 a, vec4 b) {
  return vec4(a.w * b.xyz + b.w * a.xyz + cross(a.xyz, b.xyz), a.w * b.w - dot(a.xyz, b.xyz));
}
vec3 crowdQuatRotate(vec4 q, vec3 v) {
  vec3 t = 2.0 * cross(q.xyz, v);
  return v + q.w * t + cross(q.xyz, t);
}
`;

const header = (name: keyof typeof HEADER) => {
  const k = HEADER[name];
  return `texelFetch(uInstances, ib + ivec2(${Math.floor(k / 4)}, 0), 0)[${k % 4}]`;
};

const instanceBase = /* glsl */ `
uniform sampler2D uInstances;
uniform int uInstPerRow;
uniform int uInstTexels;
ivec2 crowdInstanceBase(int i) { return ivec2((i % uInstPerRow) * uInstTexels, i / uInstPerRow); }
`;

export const passVertex = /* glsl */ `
void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }
`;

/** Pass 1: texel (instance, slot) = root position (slot 0) or joint slot-1's local quaternion. */
export const poseFragment = /* glsl */ `
precision highp float;
precision highp int;
precision highp sampler2D;
uniform sampler2D uBasis;
uniform int uOutPerRow;
uniform int uCount;
uniform int uDims;
uniform int uMeanRow;
uniform float uTime;
${instanceBase}
vec4 crowdQuatFromRotvec(vec3 v) {
  float angle = length(v);
  // Small angles: sin(a/2)/a -> 1/2; avoids dividing by zero at the rest pose.
  float k = angle < 1e-6 ? 0.5 : sin(0.5 * angle) / angle;
  return vec4(v * k, cos(0.5 * angle));
}
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int local = p.x / ${SLOTS};
  int slot = p.x - local * ${SLOTS};
  int i = p.y * uOutPerRow + local;
  if (i >= uCount) { gl_FragColor = vec4(0.0, 0.0, 0.0, 1.0); return; }
  ivec2 ib = crowdInstanceBase(i);
  float u = fract(${header('phase0')} + ${header('cadence')} * uTime) * ${FRAMES}.0;
  float f = floor(u);
  int f0 = int(f) % ${FRAMES};
  int f1 = (f0 + 1) % ${FRAMES};
  int x0 = f0 * ${SLOTS} + slot;
  int x1 = f1 * ${SLOTS} + slot;
  int baseRow = int(${header('baseRow')} + 0.5);
  vec3 v0 = texelFetch(uBasis, ivec2(x0, baseRow), 0).xyz;
  vec3 v1 = texelFetch(uBasis, ivec2(x1, baseRow), 0).xyz;
  vec4 scores = vec4(0.0);
  for (int k = 0; k < ${MAX_DIMS}; k++) {
    if (k >= uDims) break;
    if (k % 4 == 0) scores = texelFetch(uInstances, ib + ivec2(${INSTANCE_HEADER_TEXELS} + k / 4, 0), 0);
    float s = scores[k % 4];
    int row = uMeanRow + 1 + k;
    v0 += s * texelFetch(uBasis, ivec2(x0, row), 0).xyz;
    v1 += s * texelFetch(uBasis, ivec2(x1, row), 0).xyz;
  }
  vec3 v = mix(v0, v1, u - f);
  gl_FragColor = slot == 0 ? vec4(v, 1.0) : crowdQuatFromRotvec(v);
}
`;

/**
 * Pass 2: forward kinematics down each joint's chain. Texel 2j = world rotation of joint j
 * (plaza yaw included), texel 2j+1 = (T, scale) with world vertex = rotate(q, scale * (v - rest_j)) + T.
 */
export const bonesFragment = /* glsl */ `
precision highp float;
precision highp int;
precision highp sampler2D;
uniform sampler2D uPose;
uniform int uPosePerRow;
uniform int uOutPerRow;
uniform int uCount;
uniform float uTime;
uniform vec2 uHalfTurn; // cos, sin of omega * t / 2, from the CPU in double precision
uniform int uParent[${JOINT_COUNT}];
uniform vec3 uOffset[${JOINT_COUNT}];
${instanceBase}
${quatMath}
vec4 crowdPose(int i, int slot) {
  return texelFetch(uPose, ivec2((i % uPosePerRow) * ${SLOTS} + slot, i / uPosePerRow), 0);
}
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int local = p.x / ${BONE_TEXELS};
  int r = p.x - local * ${BONE_TEXELS};
  int j = r / 2;
  int i = p.y * uOutPerRow + local;
  if (i >= uCount) { gl_FragColor = vec4(0.0, 0.0, 0.0, 1.0); return; }
  int chain[${MAX_DEPTH}];
  int n = 0;
  for (int c = j; c >= 0 && n < ${MAX_DEPTH}; c = uParent[c]) { chain[n] = c; n++; }
  vec3 pos = crowdPose(i, 0).xyz;
  vec4 q = crowdPose(i, 1);
  for (int k = n - 2; k >= 0; k--) {
    int jj = chain[k];
    pos += crowdQuatRotate(q, uOffset[jj]);
    q = crowdQuatMul(q, crowdPose(i, jj + 1));
  }
  ivec2 ib = crowdInstanceBase(i);
  float scale = ${header('scale')};
  // plaza.ts rootPlace: theta = theta0 + omega t, yaw = theta + YAW_OFFSET; here by angle addition.
  vec2 h0 = vec2(${header('halfCos')}, ${header('halfSin')});
  vec2 h = vec2(h0.x * uHalfTurn.x - h0.y * uHalfTurn.y, h0.y * uHalfTurn.x + h0.x * uHalfTurn.y);
  float sinTheta = 2.0 * h.y * h.x;
  float cosTheta = h.x * h.x - h.y * h.y;
  float radius = ${header('radius')};
  vec2 hy = vec2(cos(${(YAW_OFFSET / 2).toFixed(16)}), sin(${(YAW_OFFSET / 2).toFixed(16)}));
  vec4 qy = vec4(0.0, h.y * hy.x + h.x * hy.y, 0.0, h.x * hy.x - h.y * hy.y);
  if (r - 2 * j == 0) {
    gl_FragColor = normalize(crowdQuatMul(qy, q));
  } else {
    vec3 root = vec3(radius * sinTheta, 0.0, radius * cosTheta);
    gl_FragColor = vec4(root + crowdQuatRotate(qy, scale * pos), scale);
  }
}
`;

/** Declarations for the character material's vertex shader (after `#include <common>`). */
export const skinCommon = /* glsl */ `
uniform highp sampler2D uBones;
uniform int uBonePerRow;
uniform int uHighlight;
uniform vec3 uRest[${JOINT_COUNT}];
attribute vec4 skinIndex;
attribute vec4 skinWeight;
attribute vec3 aRadial;
attribute float aZone;
attribute float aBuild;
attribute vec3 aSkin;
attribute vec3 aShirt;
attribute vec3 aTrousers;
${quatMath}
vec3 crowdSkin(out vec3 skinnedNormal) {
  vec3 rest = position + (aBuild - 1.0) * aRadial;
  ivec2 base = ivec2((gl_InstanceID % uBonePerRow) * ${BONE_TEXELS}, gl_InstanceID / uBonePerRow);
  vec3 pos = vec3(0.0);
  skinnedNormal = vec3(0.0);
  for (int k = 0; k < 4; k++) {
    float w = skinWeight[k];
    if (w <= 0.0) continue;
    int j = int(skinIndex[k] + 0.5);
    vec4 q = texelFetch(uBones, base + ivec2(2 * j, 0), 0);
    vec4 t = texelFetch(uBones, base + ivec2(2 * j + 1, 0), 0);
    pos += w * (crowdQuatRotate(q, t.w * (rest - uRest[j])) + t.xyz);
    skinnedNormal += w * crowdQuatRotate(q, normal);
  }
  skinnedNormal = normalize(skinnedNormal);
  return pos;
}
`;
