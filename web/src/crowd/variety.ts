//! Per-character variety (clothes and skin colours, height, build) and the colour-by-Y scale.
//! Colours are linear RGB in 0..1. Everything is drawn from a seeded generator, so a crowd
//! rebuilt with the same seed looks the same.

/** mulberry32: a small seeded generator, [0, 1). Seeds are taken as 32-bit integers. */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Height scale range (the skeleton and the stride scale together) and girth range. */
export const HEIGHT_SCALE: [number, number] = [0.9, 1.1];
export const BUILD: [number, number] = [0.85, 1.25];

type Rgb = [number, number, number];
const SKIN: Rgb[] = [
  [0.93, 0.72, 0.58],
  [0.8, 0.56, 0.4],
  [0.6, 0.4, 0.26],
  [0.4, 0.25, 0.15],
  [0.25, 0.15, 0.1],
];
const TROUSERS: Rgb[] = [
  [0.12, 0.18, 0.35],
  [0.08, 0.08, 0.09],
  [0.45, 0.4, 0.3],
  [0.3, 0.3, 0.32],
  [0.2, 0.25, 0.15],
];

function hsl(h: number, s: number, l: number): Rgb {
  const f = (n: number) => {
    const k = (n + h * 12) % 12;
    return l - s * Math.min(l, 1 - l) * Math.max(-1, Math.min(k - 3, 9 - k, 1));
  };
  return [f(0), f(8), f(4)];
}

export interface Look {
  skin: Rgb;
  shirt: Rgb;
  trousers: Rgb;
}

export function randomLook(random: () => number): Look {
  const pick = <T>(list: T[]) => list[Math.floor(random() * list.length) % list.length];
  return {
    skin: pick(SKIN),
    shirt: hsl(random(), 0.35 + 0.45 * random(), 0.3 + 0.35 * random()),
    trousers: pick(TROUSERS),
  };
}

/** Y = 1 (natural) is teal, 0.5 amber, 0 (broken: no rule fires) red. */
export function colourOfY(y: number): Rgb {
  const t = Math.min(1, Math.max(0, Number.isFinite(y) ? y : 0));
  const natural: Rgb = [0.1, 0.6, 0.55],
    middle: Rgb = [0.95, 0.65, 0.1],
    broken: Rgb = [0.85, 0.08, 0.06];
  const [a, b, u] = t >= 0.5 ? [middle, natural, (t - 0.5) * 2] : [broken, middle, t * 2];
  return [a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u];
}

export function between([lo, hi]: [number, number], random: () => number): number {
  return lo + (hi - lo) * random();
}
