//! Downloads: one motion as BVH or GLB, a curated set as a .zip (fflate) of those files and
//! manifest.json, and the sets as JSON. The files themselves come from the core
//! (GaitModel.export), with the options of the export dialog.

import { strToU8, zipSync } from 'fflate';
import type { GaitModel } from '../pkg/eigengait_wasm.js';
import type { ExportOptions } from './exportoptions';
import { buildManifest, memberFileName, safeName } from './manifest';
import type { CuratedSet, Member } from './sets';

/** One written file and what the manifest records about it. */
export interface ExportFile {
  bytes: Uint8Array;
  /** "bvh" or "glb" (no dot). */
  extension: string;
  fps: number;
  /** Frames in the file (with the rest-pose frame when asked for). */
  frames: number;
  framesPerCycle: number;
  /** Seconds per cycle after resampling to a whole number of frames. */
  cycleDuration: number;
  /** Metres per second along the path (with in-place: the speed that was removed). */
  speed: number;
  warnings: string[];
  /** The options as the core validated them, defaults filled in. */
  options: ExportOptions;
}

/** Writes one member; `name` names it in the file and in warnings ("character 480"). */
export type ExportOf = (m: Member, name: string, options: ExportOptions) => ExportFile;

/** The core's export of a member (throws the core's `eigengait: ...` error on bad options). */
export function exportMember(
  model: GaitModel,
  m: Member,
  name: string,
  options: ExportOptions,
): ExportFile {
  const out = model.export(
    Float64Array.from(m.scores),
    m.sample,
    'winner',
    name,
    JSON.stringify(options),
  );
  try {
    return {
      bytes: out.bytes(),
      extension: out.extension,
      fps: out.fps,
      frames: out.frames,
      framesPerCycle: out.framesPerCycle,
      cycleDuration: out.cycleDuration,
      speed: out.speed,
      warnings: out.warnings(),
      options: JSON.parse(out.optionsJson()) as ExportOptions,
    };
  } finally {
    out.free();
  }
}

/** MIME type of an export file. */
export function mimeOf(extension: string): string {
  return extension === 'glb' ? 'model/gltf-binary' : 'text/plain';
}

/** The zip archive of a set: `<name>/<nnn>-<gait>-y<Y>.<ext>` per member and `<name>/manifest.json`. */
export function zipSet(
  set: CuratedSet,
  exportOf: ExportOf,
  options: ExportOptions,
): { zip: Uint8Array; warnings: string[] } {
  const dir = safeName(set.name);
  const files: Record<string, Uint8Array> = {};
  const written = set.members.map((m, i) => {
    const file = exportOf(m, `set member ${i + 1} (${m.gait}, seed ${m.params.seed})`, options);
    files[`${dir}/${memberFileName(m, i, file.extension)}`] = file.bytes;
    return file;
  });
  const manifest = buildManifest(set, options, written);
  files[`${dir}/manifest.json`] = strToU8(JSON.stringify(manifest, null, 1));
  // Fixed timestamps make the same set give the same bytes.
  const zip = zipSync(files, { level: 6, mtime: new Date(2000, 0, 1) });
  return { zip, warnings: written.flatMap((f) => f.warnings) };
}

/** Offers bytes or text to the user as a file download. */
export function download(data: Uint8Array | string, fileName: string, type: string): void {
  const part: BlobPart = typeof data === 'string' ? data : new Uint8Array(data);
  const url = URL.createObjectURL(new Blob([part], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = fileName;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}
