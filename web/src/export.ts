//! Downloads: one motion as BVH, a curated set as a .zip (fflate) of BVH files and manifest.json,
//! and the sets as JSON. The BVH text itself comes from the core (GaitModel.bvh).

import { strToU8, zipSync } from 'fflate';
import { buildManifest, motionFileName, safeName } from './manifest';
import type { CuratedSet, Member } from './sets';

/** Cycles written per BVH: enough to see the loop and the root motion in an importer. */
export const EXPORT_CYCLES = 4;

export type BvhOf = (m: Member) => string;

/** The zip archive of a set: `<name>/<nnn>-<gait>-y<Y>.bvh` per member and `<name>/manifest.json`. */
export function zipSet(set: CuratedSet, bvhOf: BvhOf): Uint8Array {
  const dir = safeName(set.name);
  const files: Record<string, Uint8Array> = {};
  set.members.forEach((m, i) => {
    files[`${dir}/${motionFileName(m, i)}`] = strToU8(bvhOf(m));
  });
  files[`${dir}/manifest.json`] = strToU8(
    JSON.stringify(buildManifest(set, EXPORT_CYCLES), null, 1),
  );
  // Fixed timestamps make the same set give the same bytes.
  return zipSync(files, { level: 6, mtime: new Date(2000, 0, 1) });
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
