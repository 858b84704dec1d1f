//! The procedural mannequin: a low-poly body of tapered six-sided tubes, one chain of rings per
//! body part, skinned to the canonical skeleton. Pure data (typed arrays), no three.js, so it can
//! be checked under Node. Positions in metres in the rest pose (Hips at the origin, Y up, facing +Z).

import { JOINT as J, type Skeleton } from './skeleton';

/** Colour zones: the material colours each with a per-character colour. */
export const ZONE = { skin: 0, shirt: 1, trousers: 2, shoes: 3 } as const;

export const INFLUENCES = 4;
const SIDES = 6;

export interface MannequinMesh {
  /** xyz per vertex, metres, rest pose. */
  positions: Float32Array;
  normals: Float32Array;
  /** Vertex minus the centre of its ring (metres): scaling it changes the build, not the bones. */
  radial: Float32Array;
  /** INFLUENCES joint indices and weights per vertex; weights sum to 1. */
  skinIndex: Uint16Array;
  skinWeight: Float32Array;
  zone: Float32Array;
  index: Uint16Array;
}

type Vec3 = [number, number, number];
type Weights = [joint: number, weight: number][];
interface Ring {
  at: Vec3;
  radius: number;
  weights: Weights;
  /** The plane the ring lies in, by its normal, where two tubes meet at an angle (a mitre);
   *  otherwise the ring is square to its tube. */
  mitre?: Vec3;
}
interface Part {
  rings: Ring[];
  zone: number;
  /** The rings' first axis (square to the tube), where a joint's two tubes must share it. */
  side?: Vec3;
}

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
const lerp = (a: Vec3, b: Vec3, t: number): Vec3 => add(a, scale(sub(b, a), t));
const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const norm = (a: Vec3): Vec3 => scale(a, 1 / (Math.hypot(a[0], a[1], a[2]) || 1));
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const axisOf = (part: Part): Vec3 =>
  norm(sub(part.rings[part.rings.length - 1].at, part.rings[0].at));

/**
 * Closes the joint between tube `a`'s last ring and tube `b`'s first (the toe: the foot meets
 * the toes at an angle, and two rings square to their own tubes left a wedge open on top).
 * Both rings lie in the plane halfway between the tubes and share their first axis, the
 * tubes' common perpendicular; each ring is its circle slid along its own tube onto that
 * plane, so the two rings are one ellipse, vertex for vertex.
 */
function mitre(a: Part, b: Part): void {
  const da = axisOf(a),
    db = axisOf(b);
  const side = cross(da, db);
  if (Math.hypot(...side) < 1e-6) return; // in line: square rings already meet
  a.side = b.side = norm(side);
  a.rings[a.rings.length - 1].mitre = b.rings[0].mitre = norm(add(da, db));
}

/** The body plan: which joints drive which tube, with radii in metres. */
function bodyPlan(s: Skeleton): Part[] {
  const p = (j: number): Vec3 => [s.rest[j * 3], s.rest[j * 3 + 1], s.rest[j * 3 + 2]];
  // End sites can be zero length (LeftHand's sits on LeftFingerBase): then continue the bone.
  const end = (j: number): Vec3 => {
    const e = s.endSites[j] ?? [0, 0, 0];
    if (Math.hypot(...e) > 0.03) return add(p(j), e);
    return add(p(j), scale(norm(sub(p(j), p(s.parents[j]))), 0.08));
  };
  // A limb bone from joint j to its child c: half-and-half weights at both ends close the elbow.
  const bone = (
    j: number,
    to: Vec3,
    r0: number,
    r1: number,
    zone: number,
    child: number | null,
  ): Part => ({
    zone,
    rings: [
      {
        at: p(j),
        radius: r0,
        weights: [
          [j, 0.5],
          [s.parents[j], 0.5],
        ],
      },
      { at: lerp(p(j), to, 0.5), radius: (r0 + r1) / 2, weights: [[j, 1]] },
      {
        at: to,
        radius: r1,
        weights:
          child === null
            ? [[j, 1]]
            : [
                [j, 0.5],
                [child, 0.5],
              ],
      },
    ],
  });
  const parts: Part[] = [];
  for (const [up, knee, ankle, toe] of [
    [J.LeftUpLeg, J.LeftLeg, J.LeftFoot, J.LeftToeBase],
    [J.RightUpLeg, J.RightLeg, J.RightFoot, J.RightToeBase],
  ]) {
    parts.push(bone(up, p(knee), 0.085, 0.06, ZONE.trousers, knee));
    parts.push(bone(knee, p(ankle), 0.058, 0.045, ZONE.trousers, ankle));
    const foot = bone(ankle, p(toe), 0.05, 0.045, ZONE.shoes, toe);
    const toes = bone(toe, end(toe), 0.045, 0.035, ZONE.shoes, null);
    mitre(foot, toes);
    parts.push(foot, toes);
  }
  for (const [arm, fore, hand] of [
    [J.LeftArm, J.LeftForeArm, J.LeftHand],
    [J.RightArm, J.RightForeArm, J.RightHand],
  ]) {
    parts.push(bone(arm, p(fore), 0.055, 0.045, ZONE.shirt, fore));
    parts.push(bone(fore, p(hand), 0.042, 0.032, ZONE.skin, hand));
    parts.push(bone(hand, end(hand), 0.035, 0.025, ZONE.skin, null));
  }
  // Pelvis across the hip joints, then belly, chest and shoulders up the spine.
  parts.push({
    zone: ZONE.trousers,
    rings: [
      { at: p(J.LeftUpLeg), radius: 0.1, weights: [[J.Hips, 1]] },
      { at: lerp(p(J.LeftUpLeg), p(J.RightUpLeg), 0.5), radius: 0.13, weights: [[J.Hips, 1]] },
      { at: p(J.RightUpLeg), radius: 0.1, weights: [[J.Hips, 1]] },
    ],
  });
  const neckBase = p(J.Neck1);
  parts.push({
    zone: ZONE.shirt,
    rings: [
      {
        at: p(J.LowerBack),
        radius: 0.125,
        weights: [
          [J.Hips, 0.5],
          [J.LowerBack, 0.5],
        ],
      },
      {
        at: p(J.Spine),
        radius: 0.13,
        weights: [
          [J.LowerBack, 0.5],
          [J.Spine, 0.5],
        ],
      },
      {
        at: p(J.Spine1),
        radius: 0.14,
        weights: [
          [J.Spine, 0.5],
          [J.Spine1, 0.5],
        ],
      },
      { at: lerp(p(J.Spine1), neckBase, 0.6), radius: 0.155, weights: [[J.Spine1, 1]] },
      {
        at: neckBase,
        radius: 0.08,
        weights: [
          [J.Spine1, 0.5],
          [J.Neck, 0.5],
        ],
      },
    ],
  });
  parts.push({
    zone: ZONE.shirt,
    rings: [
      {
        at: p(J.LeftArm),
        radius: 0.06,
        weights: [
          [J.LeftShoulder, 0.5],
          [J.LeftArm, 0.5],
        ],
      },
      { at: lerp(p(J.LeftArm), p(J.RightArm), 0.5), radius: 0.08, weights: [[J.Spine1, 1]] },
      {
        at: p(J.RightArm),
        radius: 0.06,
        weights: [
          [J.RightShoulder, 0.5],
          [J.RightArm, 0.5],
        ],
      },
    ],
  });
  parts.push(bone(J.Neck1, p(J.Head), 0.05, 0.05, ZONE.skin, J.Head));
  const top = end(J.Head);
  const headLen = Math.max(0.18, top[1] - p(J.Head)[1]);
  const h = (t: number): Vec3 => add(p(J.Head), [0, headLen * t, 0.02]);
  parts.push({
    zone: ZONE.skin,
    rings: [
      { at: h(0), radius: 0.06, weights: [[J.Head, 1]] },
      { at: h(0.35), radius: 0.1, weights: [[J.Head, 1]] },
      { at: h(0.8), radius: 0.095, weights: [[J.Head, 1]] },
      { at: h(1), radius: 0.05, weights: [[J.Head, 1]] },
    ],
  });
  return parts;
}

/** Builds the mannequin for a skeleton. */
export function buildMannequin(s: Skeleton): MannequinMesh {
  const pos: number[] = [],
    nrm: number[] = [],
    rad: number[] = [],
    si: number[] = [],
    sw: number[] = [],
    zone: number[] = [];
  const idx: number[] = [];
  const vertex = (at: Vec3, n: Vec3, centre: Vec3, w: Weights, z: number): number => {
    pos.push(...at);
    nrm.push(...n);
    rad.push(...sub(at, centre));
    zone.push(z);
    const merged = mergeWeights(w);
    for (let k = 0; k < INFLUENCES; k++) {
      si.push(merged[k]?.[0] ?? 0);
      sw.push(merged[k]?.[1] ?? 0);
    }
    return pos.length / 3 - 1;
  };
  for (const part of bodyPlan(s)) {
    const axis = axisOf(part);
    const ref: Vec3 = Math.abs(axis[1]) > 0.9 ? [1, 0, 0] : [0, 1, 0];
    const e1 = part.side ?? norm(cross(axis, ref)),
      e2 = cross(axis, e1);
    // Vertex k of a ring: on its circle, or slid along the tube onto the ring's mitre plane.
    const onRing = (ring: Ring, dir: Vec3): Vec3 => {
      const at = add(ring.at, scale(dir, ring.radius));
      if (!ring.mitre) return at;
      return add(at, scale(axis, (-ring.radius * dot(dir, ring.mitre)) / dot(axis, ring.mitre)));
    };
    const ringStart: number[] = [];
    for (const ring of part.rings) {
      ringStart.push(pos.length / 3);
      for (let k = 0; k < SIDES; k++) {
        const a = (2 * Math.PI * k) / SIDES;
        const dir = add(scale(e1, Math.cos(a)), scale(e2, Math.sin(a)));
        vertex(onRing(ring, dir), dir, ring.at, ring.weights, part.zone);
      }
    }
    for (let r = 0; r + 1 < ringStart.length; r++) {
      for (let k = 0; k < SIDES; k++) {
        const a = ringStart[r] + k,
          b = ringStart[r] + ((k + 1) % SIDES);
        const c = ringStart[r + 1] + k,
          d = ringStart[r + 1] + ((k + 1) % SIDES);
        idx.push(a, b, d, a, d, c);
      }
    }
    // Flat caps close the tube ends (fans; their own vertices so the normals are flat).
    for (const [ring, n, flip] of [
      [part.rings[0], scale(part.rings[0].mitre ?? axis, -1), true],
      [part.rings[part.rings.length - 1], part.rings[part.rings.length - 1].mitre ?? axis, false],
    ] as const) {
      const base = pos.length / 3;
      for (let k = 0; k < SIDES; k++) {
        const a = (2 * Math.PI * k) / SIDES;
        const dir = add(scale(e1, Math.cos(a)), scale(e2, Math.sin(a)));
        vertex(onRing(ring, dir), n, ring.at, ring.weights, part.zone);
      }
      for (let k = 1; k + 1 < SIDES; k++)
        idx.push(...(flip ? [base, base + k + 1, base + k] : [base, base + k, base + k + 1]));
    }
  }
  return {
    positions: new Float32Array(pos),
    normals: new Float32Array(nrm),
    radial: new Float32Array(rad),
    skinIndex: new Uint16Array(si),
    skinWeight: new Float32Array(sw),
    zone: new Float32Array(zone),
    index: new Uint16Array(idx),
  };
}

/** Sums weights of the same joint, keeps the INFLUENCES largest and renormalises to 1. */
function mergeWeights(w: Weights): Weights {
  const sum = new Map<number, number>();
  for (const [j, x] of w) if (j >= 0) sum.set(j, (sum.get(j) ?? 0) + x);
  const list = [...sum.entries()].sort((a, b) => b[1] - a[1]).slice(0, INFLUENCES);
  const total = list.reduce((t, [, x]) => t + x, 0);
  return list.map(([j, x]) => [j, x / total]);
}
