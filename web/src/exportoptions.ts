//! What the export dialog asks for (the core's `ExportOptions`, camelCase JSON) and how it is
//! remembered between uses. The core validates the values (ranges, whole numbers); this module
//! only keeps the last choice and refuses to remember anything malformed.

export type Units = 'm' | 'cm';
export type Format = 'bvh' | 'glb';
/** What resampling to whole frames keeps exactly: the stride (feet land where they landed) or
 * the gait's speed (the stride moves by the duration's change, at most half a frame). */
export type Keep = 'stride' | 'speed';

export interface ExportOptions {
  /** Frames per second, whole, 1-240. */
  fps: number;
  keep: Keep;
  /** Gait cycles in the file, 1-100. */
  cycles: number;
  units: Units;
  /** Horizontal root travel removed (the speed goes into the manifest). */
  inPlace: boolean;
  /** Heading change per cycle removed. */
  straight: boolean;
  /** Planted feet pinned by IK at the detected contacts. */
  footLock: boolean;
  /** A rest-pose first frame (MotionBuilder-style characterisation). */
  tpose: boolean;
  format: Format;
}

/** The core's defaults (`ExportOptions::default()`). */
export const DEFAULT_EXPORT: Readonly<ExportOptions> = {
  fps: 30,
  keep: 'stride',
  cycles: 1,
  units: 'm',
  inPlace: false,
  straight: false,
  footLock: false,
  tpose: false,
  format: 'bvh',
};

/** Frame rates offered as one click; any whole number in 1-240 may be typed instead. */
export const FPS_PRESETS = [24, 30, 60, 120] as const;

export const EXPORT_STORAGE_KEY = 'eigengait.export.v1';

/** The last options used, field by field (a missing or malformed field gets its default). */
export function loadExportOptions(storage: Pick<Storage, 'getItem'>): ExportOptions {
  const out: ExportOptions = { ...DEFAULT_EXPORT };
  let saved: Record<string, unknown> = {};
  try {
    const parsed = JSON.parse(storage.getItem(EXPORT_STORAGE_KEY) ?? '{}');
    if (typeof parsed === 'object' && parsed !== null) saved = parsed;
  } catch {
    return out;
  }
  const whole = (v: unknown, lo: number, hi: number) =>
    typeof v === 'number' && Number.isInteger(v) && v >= lo && v <= hi;
  if (whole(saved.fps, 1, 240)) out.fps = saved.fps as number;
  if (whole(saved.cycles, 1, 100)) out.cycles = saved.cycles as number;
  if (saved.keep === 'stride' || saved.keep === 'speed') out.keep = saved.keep;
  if (saved.units === 'm' || saved.units === 'cm') out.units = saved.units;
  if (saved.format === 'bvh' || saved.format === 'glb') out.format = saved.format;
  for (const flag of ['inPlace', 'straight', 'footLock', 'tpose'] as const)
    if (typeof saved[flag] === 'boolean') out[flag] = saved[flag] as boolean;
  return out;
}

export function saveExportOptions(storage: Pick<Storage, 'setItem'>, o: ExportOptions): void {
  storage.setItem(EXPORT_STORAGE_KEY, JSON.stringify(o));
}

/** One line for a title or a manifest reader: "GLB, 30 fps, 2 cycles, m, in place" (the
 * default, the stride kept, goes unsaid). */
export function describeOptions(o: ExportOptions): string {
  const extras = [
    o.keep === 'speed' && 'speed kept',
    o.inPlace && 'in place',
    o.straight && 'straight',
    o.footLock && 'foot lock',
    o.tpose && 'T-pose frame',
  ].filter(Boolean);
  const cycles = `${o.cycles} cycle${o.cycles === 1 ? '' : 's'}`;
  return [o.format.toUpperCase(), `${o.fps} fps`, cycles, o.units, ...extras].join(', ');
}
