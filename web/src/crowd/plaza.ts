//! The plaza: everyone circles the centre with one shared angular speed omega (rad/s), so a
//! character's radius is fixed by its own walking speed (R = v / omega, feet do not slide) and
//! nobody ever overtakes anybody: relative positions never change, so spacing them once keeps
//! them apart for good. This file holds that root-motion formula, used by the CPU (picking,
//! follow camera) and mirrored by the GPU pose pass, and the one-off spacing of the crowd.

/** Walking speeds outside this range (m/s) are clamped: only broken gaits get there. */
export const MIN_SPEED = 0.3;
export const MAX_SPEED = 8;
/** Centre distance kept between two characters of height scale 1, metres. */
export const SPACING = 0.85;
/** Radius of the slowest ring on the first try, metres (keeps a free space in the middle). */
export const INNER_RADIUS = 5;

/** Added to the plaza angle to face along the path (the gait travels along +Z; theta grows with time). */
export const YAW_OFFSET = Math.PI / 2;

/** Where a character is and which way it faces at time t (seconds). */
export interface RootPlace {
  x: number;
  z: number;
  /** Rotation about +Y (radians) that takes the gait's +Z travel onto the path. */
  yaw: number;
}

/**
 * The formula the pose shader uses too (see shaders.ts): angle, then a point on the circle.
 * Writes into `out` when given, so per-frame callers (follow camera, picking, the baseline) allocate nothing.
 */
export function rootPlace(
  theta0: number,
  radius: number,
  omega: number,
  t: number,
  out: RootPlace = { x: 0, z: 0, yaw: 0 },
): RootPlace {
  const theta = theta0 + omega * t;
  out.x = radius * Math.sin(theta);
  out.z = radius * Math.cos(theta);
  out.yaw = theta + YAW_OFFSET;
  return out;
}

/** Gait phase in cycles, 0..1. */
export function phaseAt(phase0: number, cadence: number, t: number): number {
  const u = phase0 + cadence * t;
  return u - Math.floor(u);
}

export function clampSpeed(v: number): number {
  return Number.isFinite(v) ? Math.min(MAX_SPEED, Math.max(MIN_SPEED, v)) : MIN_SPEED;
}

export interface PlazaLayout {
  omega: number;
  radius: Float32Array;
  theta0: Float32Array;
  /** Radius of the outermost character, metres (for cameras and the shadow). */
  extent: number;
  /** Characters that found no free place and stand closer than SPACING to someone (0 normally). */
  crowded: number;
}

/**
 * Gives each character (speed in m/s, height scale) a start angle so that no two stand closer
 * than SPACING times their larger scale. `random` returns numbers in [0, 1).
 */
export function layoutPlaza(
  speed: Float32Array,
  scale: Float32Array,
  random: () => number,
): PlazaLayout {
  const n = speed.length;
  let vMin = Infinity;
  for (let i = 0; i < n; i++) vMin = Math.min(vMin, clampSpeed(speed[i]));
  if (n === 0) vMin = 1;
  let omega = vMin / INNER_RADIUS;
  // Fewer free places than characters: widen the whole plaza (smaller omega) and try again.
  for (let attempt = 0; ; attempt++) {
    const result = tryPlace(speed, scale, omega, random, attempt < 12);
    if (result) return result;
    omega *= 0.8;
  }
}

function tryPlace(
  speed: Float32Array,
  scale: Float32Array,
  omega: number,
  random: () => number,
  mayFail: boolean,
): PlazaLayout | null {
  const n = speed.length;
  const radius = new Float32Array(n);
  const theta0 = new Float32Array(n);
  let maxScale = 1;
  for (let i = 0; i < n; i++) maxScale = Math.max(maxScale, scale[i]);
  const cell = SPACING * maxScale;
  const grid = new Map<number, number[]>();
  const key = (cx: number, cz: number) => (cx + 32768) * 65536 + (cz + 32768);
  let extent = 0;
  let crowded = 0;
  for (let i = 0; i < n; i++) {
    const r = clampSpeed(speed[i]) / omega;
    radius[i] = r;
    extent = Math.max(extent, r);
    const tries = Math.max(1, Math.ceil((2 * Math.PI * r) / (cell * 0.5)));
    const start = random() * 2 * Math.PI;
    let placed = false;
    for (let k = 0; k < tries && !placed; k++) {
      const th = start + (k * 2 * Math.PI) / tries;
      const x = r * Math.sin(th);
      const z = r * Math.cos(th);
      const cx = Math.floor(x / cell);
      const cz = Math.floor(z / cell);
      let free = true;
      for (let dx = -1; dx <= 1 && free; dx++) {
        for (let dz = -1; dz <= 1 && free; dz++) {
          for (const j of grid.get(key(cx + dx, cz + dz)) ?? []) {
            const need = SPACING * Math.max(scale[i], scale[j]);
            const ox = radius[j] * Math.sin(theta0[j]) - x;
            const oz = radius[j] * Math.cos(theta0[j]) - z;
            if (ox * ox + oz * oz < need * need) {
              free = false;
              break;
            }
          }
        }
      }
      if (free) {
        theta0[i] = th % (2 * Math.PI);
        placed = true;
        const k2 = key(cx, cz);
        const list = grid.get(k2);
        if (list) list.push(i);
        else grid.set(k2, [i]);
      }
    }
    if (!placed) {
      if (mayFail) return null;
      theta0[i] = start % (2 * Math.PI);
      crowded++;
    }
  }
  return { omega, radius, theta0, extent, crowded };
}
