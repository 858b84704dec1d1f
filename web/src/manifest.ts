//! What a downloaded set holds: one BVH file name per member and the manifest.json that records,
//! for each motion, the parameters, seed, scores, Y, winning sample, source trial and quality.

import type { CuratedSet, Member } from './sets';
import { toQuery } from './params';

/** A file name safe on every desktop system, from any text. */
export function safeName(text: string, fallback = 'set'): string {
  const s = text
    .normalize('NFKD')
    .replace(/[^A-Za-z0-9._-]+/g, '-')
    .replace(/^-+|-+$/g, '')
    .slice(0, 60);
  return s === '' ? fallback : s;
}

/** The BVH file name of the i-th member (0-based) of a set. */
export function motionFileName(m: Member, i: number): string {
  return `${String(i + 1).padStart(3, '0')}-${safeName(m.gait, 'gait')}-y${m.y.toFixed(3)}.bvh`;
}

export interface Manifest {
  format: 'eigengait-set';
  version: 1;
  name: string;
  /** How the BVH files were written: units, axes and timing, for importers. */
  bvh: { units: string; up: string; forward: string; cycles: number; loop: string };
  credit: string;
  motions: Array<{
    file: string;
    params: Member['params'];
    query: string;
    seed: number;
    dims: number;
    scores: number[];
    y: number;
    sample: number;
    source: Member['source'];
    speed_m_per_s: number;
    gait: string;
    quality: Member['quality'];
  }>;
}

export const CMU_CREDIT =
  'The data used in this project was obtained from mocap.cs.cmu.edu. The database was created with funding from NSF EIA-0196217.';

export function buildManifest(set: CuratedSet, cycles: number): Manifest {
  return {
    format: 'eigengait-set',
    version: 1,
    name: set.name,
    bvh: {
      units: 'metres',
      up: '+Y',
      forward: '+Z',
      cycles,
      loop: 'the last frame leads into the first; root motion is kept (the character travels)',
    },
    credit: CMU_CREDIT,
    motions: set.members.map((m, i) => ({
      file: motionFileName(m, i),
      params: m.params,
      query: toQuery(m.params),
      seed: m.params.seed,
      dims: m.scores.length,
      scores: m.scores,
      y: m.y,
      sample: m.sample,
      source: m.source,
      speed_m_per_s: m.speed,
      gait: m.gait,
      quality: m.quality,
    })),
  };
}
