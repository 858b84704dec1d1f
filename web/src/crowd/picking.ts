//! Picking on the CPU: a ray against an upright capsule around each character, placed by the
//! same root-motion formula the GPU uses (plaza.ts), so nothing is read back from the GPU.

import { rootPlace } from './plaza';

/** Capsule of a character of height scale 1, metres: from the ankles to the top of the head. */
export const CAPSULE = { bottom: 0.25, top: 1.5, radius: 0.3 } as const;

export interface Ray {
  origin: [number, number, number];
  /** Unit direction. */
  direction: [number, number, number];
}

/**
 * Distance along the ray to a vertical capsule (axis x, z; from y0 to y1; radius r), or Infinity.
 * Closest approach of the ray to the axis segment, checked against r, then back to the entry point.
 */
export function rayCapsule(
  ray: Ray,
  x: number,
  z: number,
  y0: number,
  y1: number,
  r: number,
): number {
  const [ox, oy, oz] = ray.origin;
  const [dx, dy, dz] = ray.direction;
  // Horizontal closest approach decides the ray parameter; the height is then clamped to the axis.
  const px = ox - x,
    pz = oz - z;
  const a = dx * dx + dz * dz;
  let t = a > 1e-12 ? -(px * dx + pz * dz) / a : 0;
  if (t < 0) t = 0;
  for (let pass = 0; pass < 2; pass++) {
    const y = Math.min(y1, Math.max(y0, oy + dy * t));
    // Refine t as the closest point of the ray to (x, y, z).
    const qx = ox - x,
      qy = oy - y,
      qz = oz - z;
    t = Math.max(0, -(qx * dx + qy * dy + qz * dz));
  }
  const y = Math.min(y1, Math.max(y0, oy + dy * t));
  const cx = ox + dx * t - x,
    cy = oy + dy * t - y,
    cz = oz + dz * t - z;
  const miss2 = cx * cx + cy * cy + cz * cz;
  // Step back from the closest approach to where the ray enters (exact for the capsule's sides).
  return miss2 <= r * r ? Math.max(0, t - Math.sqrt(r * r - miss2)) : Infinity;
}

/** Index of the nearest character hit by the ray at time t, or -1. */
export function pickCharacter(
  ray: Ray,
  count: number,
  theta0: Float32Array,
  radius: Float32Array,
  scale: Float32Array,
  omega: number,
  t: number,
): number {
  let best = -1;
  let bestT = Infinity;
  const place = { x: 0, z: 0, yaw: 0 };
  for (let i = 0; i < count; i++) {
    rootPlace(theta0[i], radius[i], omega, t, place);
    const s = scale[i];
    const hit = rayCapsule(
      ray,
      place.x,
      place.z,
      CAPSULE.bottom * s,
      CAPSULE.top * s,
      CAPSULE.radius * s,
    );
    if (hit < bestT) {
      bestT = hit;
      best = i;
    }
  }
  return best;
}
