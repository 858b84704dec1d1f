//! What a downloaded set holds: one file name per member (BVH or GLB) and the manifest.json that
//! records the export options and, for each motion, its fps, frame count, speed, parameters,
//! seed, scores, Y, winning sample, source trial and quality.

import type { ExportFile } from './export';
import type { ExportOptions } from './exportoptions';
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

function fileStem(m: Member): string {
  return `${safeName(m.gait, 'gait')}-y${m.y.toFixed(3)}`;
}

/** File name of the i-th member (0-based) of a set: numbered from 001 in set order. */
export function memberFileName(m: Member, i: number, extension: string): string {
  return `${String(i + 1).padStart(3, '0')}-${fileStem(m)}.${extension}`;
}

/** File name of a picked character: its index in the crowd, as the app shows it. */
export function characterFileName(m: Member, character: number, extension: string): string {
  return `character-${character}-${fileStem(m)}.${extension}`;
}

export interface Manifest {
  format: 'eigengait-set';
  version: 2;
  name: string;
  /** The export options every file was written with (the core's, defaults filled in). */
  export: ExportOptions;
  /** How the files are laid out, for importers. */
  files: {
    format: string;
    units: string;
    up: string;
    forward: string;
    cycles: number;
    loop: string;
    root: string;
  };
  credit: string;
  motions: Array<{
    file: string;
    fps: number;
    frames: number;
    frames_per_cycle: number;
    cycle_duration_s: number;
    /** Along the path; with in-place, the speed the root travel had before it was removed. */
    speed_m_per_s: number;
    warnings: string[];
    params: Member['params'];
    query: string;
    seed: number;
    dims: number;
    scores: number[];
    y: number;
    sample: number;
    source: Member['source'];
    gait: string;
    quality: Member['quality'];
  }>;
}

export const CMU_CREDIT =
  'The data used in this project was obtained from mocap.cs.cmu.edu. The database was created with funding from NSF EIA-0196217.';

const FORMAT_NOTE: Record<string, string> = {
  bvh: 'BVH: Hips with 6 channels (position, then Z Y X rotation in degrees), every other joint Z Y X rotation',
  glb: 'binary glTF 2.0: the mannequin skinned to the 23 joints, one animation (rotations as quaternions, Hips translation)',
};

/** `written[i]` is member i's file, all written with `options`. */
export function buildManifest(
  set: CuratedSet,
  options: ExportOptions,
  written: ExportFile[],
): Manifest {
  const o = written[0]?.options ?? options;
  return {
    format: 'eigengait-set',
    version: 2,
    name: set.name,
    export: o,
    files: {
      format: FORMAT_NOTE[o.format] ?? o.format,
      units: o.units === 'cm' ? 'centimetres' : 'metres',
      up: '+Y',
      forward: '+Z',
      cycles: o.cycles,
      loop:
        o.format === 'glb'
          ? "the animation ends on the next cycle's first frame (duration = frames / fps): it loops without a seam"
          : 'the last frame leads into the first (no seam)',
      root: o.inPlace
        ? 'in place: the horizontal root travel is removed; speed_m_per_s is the speed to move the character at'
        : 'root motion kept: the character travels at speed_m_per_s',
    },
    credit: CMU_CREDIT,
    motions: set.members.map((m, i) => ({
      file: memberFileName(m, i, written[i].extension),
      fps: written[i].fps,
      frames: written[i].frames,
      frames_per_cycle: written[i].framesPerCycle,
      cycle_duration_s: written[i].cycleDuration,
      speed_m_per_s: written[i].speed,
      warnings: written[i].warnings,
      params: m.params,
      query: toQuery(m.params),
      seed: m.params.seed,
      dims: m.scores.length,
      scores: m.scores,
      y: m.y,
      sample: m.sample,
      source: m.source,
      gait: m.gait,
      quality: m.quality,
    })),
  };
}
