//! Curated sets of picked characters: the data, filters, and the JSON form kept in local storage
//! and exported or imported (imports are validated field by field and never replace what exists).

import { PARAM_NAMES, checkParam, DEFAULTS, type Params } from './params';

/** Where a winning sample came from: one real CMU trial. */
export interface SampleSource {
  file: string;
  subject: string;
  gait: string;
}

/** One picked character: enough to rebuild its motion exactly from the model. */
export interface Member {
  id: string;
  /** The individual's first `dims` PCA scores (model units). */
  scores: number[];
  /** Winning sample (its higher components complete the motion), or -1 for none. */
  sample: number;
  /** Inference result Y in 0..1 (paper eq. 9). */
  y: number;
  /** Forward speed, metres per second (displacement over the cycle / cycle duration). */
  speed: number;
  /** 'walk' or 'run' of the winning sample; 'none' without one. */
  gait: string;
  source: SampleSource | null;
  /** The parameters of the generation run it came from (seed included). */
  params: Params;
  /** Quality figures from the core's metricsJson, when computed. */
  quality: Record<string, unknown> | null;
}

export interface CuratedSet {
  name: string;
  members: Member[];
}
export interface SetStore {
  version: 1;
  sets: CuratedSet[];
  current: number;
}

export const STORAGE_KEY = 'eigengait.sets.v1';

export function emptyStore(): SetStore {
  return { version: 1, sets: [{ name: 'Set 1', members: [] }], current: 0 };
}

export interface MemberFilter {
  yMin: number;
  yMax: number;
  speedMin: number;
  speedMax: number;
  gait: 'all' | 'walk' | 'run';
}
export const NO_FILTER: Readonly<MemberFilter> = {
  yMin: 0,
  yMax: 1,
  speedMin: 0,
  speedMax: 100,
  gait: 'all',
};

export function filterMembers(set: CuratedSet, f: MemberFilter): Member[] {
  return set.members.filter(
    (m) =>
      m.y >= f.yMin &&
      m.y <= f.yMax &&
      m.speed >= f.speedMin &&
      m.speed <= f.speedMax &&
      (f.gait === 'all' || m.gait === f.gait),
  );
}

/** Adds a member unless the same individual (same scores and sample) is already there. */
export function addMember(set: CuratedSet, m: Member): boolean {
  const same = set.members.some(
    (o) =>
      o.sample === m.sample &&
      o.scores.length === m.scores.length &&
      o.scores.every((s, i) => s === m.scores[i]),
  );
  if (!same) set.members.push(m);
  return !same;
}

export function removeMember(set: CuratedSet, id: string): void {
  set.members = set.members.filter((m) => m.id !== id);
}

/** A set name not already taken in the store ("Walkers", "Walkers (2)", ...). */
export function freeName(store: SetStore, wanted: string): string {
  const taken = new Set(store.sets.map((s) => s.name));
  if (!taken.has(wanted)) return wanted;
  for (let i = 2; ; i++) if (!taken.has(`${wanted} (${i})`)) return `${wanted} (${i})`;
}

/** Appends the imported sets (renamed on a clash); the current sets are kept as they are. */
export function mergeSets(store: SetStore, imported: CuratedSet[]): SetStore {
  const out: SetStore = { ...store, sets: [...store.sets] };
  for (const s of imported) out.sets.push({ ...s, name: freeName(out, s.name) });
  return out;
}

export function serialize(store: SetStore): string {
  return JSON.stringify(store, null, 1);
}

/** Thrown for an import that does not match the format; the message names the field. */
export class SetFormatError extends Error {}

function fail(path: string, what: string, got: unknown): never {
  const shown =
    typeof got === 'string' ? `"${got.slice(0, 40)}"` : JSON.stringify(got)?.slice(0, 40);
  throw new SetFormatError(`${path}: expected ${what}, got ${shown}`);
}

function obj(v: unknown, path: string): Record<string, unknown> {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) fail(path, 'an object', v);
  return v as Record<string, unknown>;
}

function num(v: unknown, path: string, min: number, max: number): number {
  if (typeof v !== 'number' || !Number.isFinite(v) || v < min || v > max)
    fail(path, `a number ${min}..${max}`, v);
  return v;
}

function str(v: unknown, path: string, maxLength = 200): string {
  if (typeof v !== 'string' || v.length > maxLength)
    fail(path, `a string of at most ${maxLength} characters`, v);
  return v;
}

function checkParams(v: unknown, path: string): Params {
  const o = obj(v, path);
  const p: Params = { ...DEFAULTS, comps: [...DEFAULTS.comps] };
  for (const name of PARAM_NAMES) {
    if (!(name in o)) fail(`${path}.${name}`, 'a value', undefined);
    const r = checkParam(name, o[name], DEFAULTS[name]);
    if (r.message) throw new SetFormatError(`${path}.${name}: ${r.message}`);
    (p as unknown as Record<string, unknown>)[name] = r.value;
  }
  return p;
}

function checkMember(v: unknown, path: string): Member {
  const o = obj(v, path);
  if (!Array.isArray(o.scores) || o.scores.length === 0 || o.scores.length > 64)
    fail(`${path}.scores`, 'an array of 1..64 numbers', o.scores);
  const scores = o.scores.map((s, i) => num(s, `${path}.scores[${i}]`, -1e6, 1e6));
  const sample = num(o.sample, `${path}.sample`, -1, 1e6);
  if (!Number.isInteger(sample)) fail(`${path}.sample`, 'a whole number', sample);
  let source: SampleSource | null = null;
  if (o.source !== null) {
    const s = obj(o.source, `${path}.source`);
    source = {
      file: str(s.file, `${path}.source.file`),
      subject: str(s.subject, `${path}.source.subject`),
      gait: str(s.gait, `${path}.source.gait`),
    };
  }
  const quality = o.quality === null ? null : obj(o.quality, `${path}.quality`);
  return {
    id: str(o.id, `${path}.id`),
    scores,
    sample,
    y: num(o.y, `${path}.y`, 0, 1),
    speed: num(o.speed, `${path}.speed`, 0, 100),
    gait: str(o.gait, `${path}.gait`, 20),
    source,
    params: checkParams(o.params, `${path}.params`),
    quality,
  };
}

/** Parses and checks an exported sets file; throws SetFormatError naming the first bad field. */
export function parseSets(text: string): CuratedSet[] {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (e) {
    throw new SetFormatError(`not JSON: ${(e as Error).message}`);
  }
  const o = obj(data, 'file');
  if (o.version !== 1) fail('file.version', '1', o.version);
  if (!Array.isArray(o.sets)) fail('file.sets', 'an array', o.sets);
  return o.sets.map((s, i) => {
    const so = obj(s, `sets[${i}]`);
    if (!Array.isArray(so.members)) fail(`sets[${i}].members`, 'an array', so.members);
    return {
      name: str(so.name, `sets[${i}].name`),
      members: so.members.map((m, j) => checkMember(m, `sets[${i}].members[${j}]`)),
    };
  });
}

/** The store kept in local storage, or a fresh one (with the reason) when it is absent or bad. */
export function loadStore(storage: Pick<Storage, 'getItem' | 'setItem'>): {
  store: SetStore;
  problem?: string;
} {
  const text = storage.getItem(STORAGE_KEY);
  if (text === null) return { store: emptyStore() };
  try {
    const sets = parseSets(text);
    const current = (JSON.parse(text) as { current?: unknown }).current;
    const store: SetStore = {
      version: 1,
      sets: sets.length > 0 ? sets : emptyStore().sets,
      current: 0,
    };
    if (
      typeof current === 'number' &&
      Number.isInteger(current) &&
      current >= 0 &&
      current < store.sets.length
    )
      store.current = current;
    return { store };
  } catch (e) {
    // Kept aside so that the next save does not destroy what a later version might still read.
    storage.setItem(`${STORAGE_KEY}.unreadable`, text);
    return {
      store: emptyStore(),
      problem: `saved sets could not be read (${(e as Error).message}); kept them aside and started an empty set`,
    };
  }
}

export function saveStore(storage: Pick<Storage, 'setItem'>, store: SetStore): void {
  storage.setItem(STORAGE_KEY, serialize(store));
}
