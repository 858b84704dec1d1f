//! The app's parameters and their URL form: defaults, allowed ranges, parsing with clamping or
//! refusal (each with a message naming the parameter and its range), and the query string back.

export type Method = 'ga' | 'direct' | 'sigma';
export type Gait = 'any' | 'walk' | 'run' | 'blend';
/** Clothes by random look, by Y, or by a measured naturalness figure (views/naturalness.ts). */
export type ColorMode = 'variety' | 'y' | 'range' | 'penetration' | 'sliding';
/** The crowd, one picked character alone, or the picked character beside its real sample. */
export type ViewName = 'crowd' | 'solo' | 'compare';
export type SigmaFrom = 'mean' | 'samples';
export type Init = 'grouped' | 'samples';
export type Mutation = 'local' | 'uniform';
/** Which model file: PCA of the time-domain frames, of Fourier or of wavelet coefficients. */
export type ModelKind = 'time' | 'fourier' | 'wavelet';

export interface Params {
  /** Width of the membership triangles, in multiples of each component's sigma. */
  alpha: number;
  /** Selection threshold on Y (paper eq. 13). */
  threshold: number;
  /** Number of principal components the generator varies (paper's n). */
  dims: number;
  /** How many individuals the generator accepts. */
  target: number;
  seed: number;
  /** How many characters walk in the scene (individuals repeat when fewer were generated). */
  crowd: number;
  gait: Gait;
  /** Walk (0) to run (1) when gait is 'blend'. */
  mix: number;
  method: Method;
  /** Sigma multiplier k of the raw sampler. */
  k: number;
  /** Component indices (0-based) the sigma sampler moves. */
  comps: number[];
  from: SigmaFrom;
  /** GA population size N: generation 0 is N draws, and each later generation N children. */
  population: number;
  /** GA generation 0: grouped by rule (each draw near one sample), or the paper's literal eq. 12 draws plus the samples. */
  init: Init;
  /** GA mutation: a local step from the gene's value, or the paper's uniform redraw in eq. 12's range. */
  mutation: Mutation;
  /** GA reach: how far inside a rule's support grouped draws and local steps go, as a share of alpha * sigma_i. */
  reach: number;
  color: ColorMode;
  view: ViewName;
  /** Picked individual (index into the generated set), -1 for none. */
  pick: number;
  /** Playback speed, 0 = paused, else 0.1..2 times real time. */
  speed: number;
  /** Presentation mode (1): full-screen scene, panels folded away, larger text. */
  present: number;
  /** The model the page loads (`MODEL_FILES` in boot.ts); changing it reloads the page. */
  model: ModelKind;
}

export const DEFAULTS: Readonly<Params> = Object.freeze({
  alpha: 2,
  threshold: 0.01,
  dims: 20,
  target: 500,
  seed: 1,
  crowd: 500,
  gait: 'any',
  mix: 0.5,
  method: 'ga',
  k: 3,
  comps: [0, 1, 2],
  from: 'samples',
  // Below the target, so the GA visibly breeds and alpha visibly matters (docs/figures-ga.md).
  population: 128,
  init: 'grouped',
  mutation: 'local',
  reach: 0.2,
  color: 'variety',
  view: 'crowd',
  pick: -1,
  speed: 1,
  present: 0,
  model: 'time',
} as Params);

interface NumberSpec {
  kind: 'number';
  min: number;
  max: number;
  integer: boolean;
}
interface ChoiceSpec {
  kind: 'choice';
  values: readonly string[];
}
interface ListSpec {
  kind: 'list';
  min: number;
  max: number;
  maxLength: number;
}
type Spec = NumberSpec | ChoiceSpec | ListSpec;

/** Allowed values of each parameter; the panel uses the same ranges. */
export const SPECS: Readonly<Record<keyof Params, Spec>> = {
  alpha: { kind: 'number', min: 0.1, max: 6, integer: false },
  // The core takes 0 < threshold < 1 (Y >= 1 would leave no region); one panel step inside it.
  threshold: { kind: 'number', min: 0.001, max: 0.999, integer: false },
  dims: { kind: 'number', min: 1, max: 64, integer: true },
  target: { kind: 'number', min: 1, max: 20000, integer: true },
  seed: { kind: 'number', min: 0, max: 4294967295, integer: true },
  crowd: { kind: 'number', min: 1, max: 10000, integer: true },
  gait: { kind: 'choice', values: ['any', 'walk', 'run', 'blend'] },
  mix: { kind: 'number', min: 0, max: 1, integer: false },
  method: { kind: 'choice', values: ['ga', 'direct', 'sigma'] },
  k: { kind: 'number', min: 0, max: 5, integer: false },
  comps: { kind: 'list', min: 0, max: 63, maxLength: 64 },
  from: { kind: 'choice', values: ['mean', 'samples'] },
  // The core takes 2..1e6; this range is enough to watch many generations breed (N = 8 reaches
  // the default target in about 76) or to fill any crowd in generation 0.
  population: { kind: 'number', min: 8, max: 16384, integer: true },
  init: { kind: 'choice', values: ['grouped', 'samples'] },
  mutation: { kind: 'choice', values: ['local', 'uniform'] },
  // The core takes any reach in (0, 1]; the app's floor is one slider step, so clamping has a closed range.
  reach: { kind: 'number', min: 0.01, max: 1, integer: false },
  color: { kind: 'choice', values: ['variety', 'y', 'range', 'penetration', 'sliding'] },
  model: { kind: 'choice', values: ['time', 'fourier', 'wavelet'] },
  view: { kind: 'choice', values: ['crowd', 'solo', 'compare'] },
  pick: { kind: 'number', min: -1, max: 1000000, integer: true },
  // 0 is paused; between 0 and 0.1 crossCheck rounds up to the slowest speed.
  speed: { kind: 'number', min: 0, max: 2, integer: false },
  present: { kind: 'number', min: 0, max: 1, integer: true },
};

export const PARAM_NAMES = Object.keys(SPECS) as (keyof Params)[];

export function rangeText(name: keyof Params): string {
  const s = SPECS[name];
  if (s.kind === 'number') return `${s.integer ? 'a whole number ' : ''}${s.min}..${s.max}`;
  if (s.kind === 'choice') return `one of ${s.values.join(', ')}`;
  return `a comma-separated list of whole numbers ${s.min}..${s.max}`;
}

/** One parameter's outcome: the value to use, and a message when the input was changed or refused. */
export interface Checked<T> {
  value: T;
  message?: string;
}

/** Clamps a finite number into the parameter's range (rounding integers); refuses anything else. */
export function checkNumber(name: keyof Params, raw: unknown, fallback: number): Checked<number> {
  const s = SPECS[name] as NumberSpec;
  const text = String(raw).trim();
  const x = typeof raw === 'number' ? raw : text === '' ? NaN : Number(text);
  if (!Number.isFinite(x)) {
    return {
      value: fallback,
      message: `${name}="${text}" is not a number (allowed ${rangeText(name)}); kept ${fallback}`,
    };
  }
  let v = s.integer ? Math.round(x) : x;
  v = Math.min(s.max, Math.max(s.min, v));
  if (v === x) return { value: v };
  const inside = x >= s.min && x <= s.max;
  const why = inside ? 'is not a whole number' : 'is outside';
  return {
    value: v,
    message: `${name}=${text} ${why} ${inside ? `(allowed ${rangeText(name)})` : rangeText(name)}; using ${v}`,
  };
}

function checkChoice(name: keyof Params, raw: string, fallback: string): Checked<string> {
  const s = SPECS[name] as ChoiceSpec;
  if (s.values.includes(raw)) return { value: raw };
  return {
    value: fallback,
    message: `${name}="${raw}" is not allowed (${rangeText(name)}); kept ${fallback}`,
  };
}

/** Parses "0,1,4" or "0-3,7"; refuses the whole list when any part is malformed or out of range. */
export function checkList(name: keyof Params, raw: string, fallback: number[]): Checked<number[]> {
  const s = SPECS[name] as ListSpec;
  const refuse = (why: string): Checked<number[]> => ({
    value: fallback,
    message: `${name}="${raw}" ${why} (allowed ${rangeText(name)}); kept ${fallback.join(',')}`,
  });
  const out = new Set<number>();
  for (const part of raw
    .split(',')
    .map((p) => p.trim())
    .filter((p) => p !== '')) {
    const m = /^(\d+)(?:-(\d+))?$/.exec(part);
    if (!m) return refuse(`has "${part}", which is not a whole number or a range a-b`);
    const a = Number(m[1]);
    const b = m[2] === undefined ? a : Number(m[2]);
    if (a > b) return refuse(`has "${part}", a range written backwards (write ${b}-${a})`);
    if (a < s.min || b > s.max) return refuse(`has "${part}" outside ${s.min}..${s.max}`);
    for (let i = a; i <= b; i++) out.add(i);
  }
  if (out.size === 0) return refuse('is empty');
  if (out.size > s.maxLength) return refuse(`has more than ${s.maxLength} components`);
  return { value: [...out].sort((x, y) => x - y) };
}

/** Checks one raw value (from the URL or the panel) of one parameter. */
export function checkParam<K extends keyof Params>(
  name: K,
  raw: unknown,
  fallback: Params[K],
): Checked<Params[K]> {
  const s = SPECS[name];
  if (s.kind === 'number') return checkNumber(name, raw, fallback as number) as Checked<Params[K]>;
  if (s.kind === 'choice')
    return checkChoice(name, String(raw), fallback as string) as Checked<Params[K]>;
  const text = Array.isArray(raw) ? raw.join(',') : String(raw);
  return checkList(name, text, fallback as number[]) as Checked<Params[K]>;
}

export interface Parsed {
  params: Params;
  messages: string[];
}

/** Reads every parameter from a query string ("?alpha=2&seed=7"); absent ones take defaults. */
export function parseQuery(query: string, base: Params = DEFAULTS): Parsed {
  const q = new URLSearchParams(query);
  const params: Params = { ...base, comps: [...base.comps] };
  const messages: string[] = [];
  for (const key of new Set(q.keys())) {
    if (!(key in SPECS)) {
      messages.push(`unknown parameter "${key}" ignored (known: ${PARAM_NAMES.join(', ')})`);
      continue;
    }
    const name = key as keyof Params;
    const given = q.getAll(key);
    // Two values in one link is a mistake whichever is meant; refuse both, keep the default.
    if (given.length > 1) {
      messages.push(
        `${key} is given ${given.length} times (${given.map((v) => `${key}=${v}`).join(', ')}); give it once. Kept ${String(params[name])}`,
      );
      continue;
    }
    const r = checkParam(name, q.get(key) ?? '', params[name]);
    (params as unknown as Record<string, unknown>)[name] = r.value;
    if (r.message) messages.push(r.message);
  }
  messages.push(...crossCheck(params));
  return { params, messages };
}

/** Constraints between parameters; fixes them in place and says what it changed. */
export function crossCheck(p: Params, componentCount?: number): string[] {
  const out: string[] = [];
  if (componentCount !== undefined && p.dims > componentCount) {
    out.push(
      `dims=${p.dims} is more than the model's ${componentCount} components; using ${componentCount}`,
    );
    p.dims = componentCount;
  }
  const kept = p.comps.filter((c) => c < p.dims);
  if (kept.length < p.comps.length) {
    out.push(
      `comps ${p.comps.filter((c) => c >= p.dims).join(',')} are not below dims=${p.dims}; dropped`,
    );
    p.comps = kept.length > 0 ? kept : [0];
  }
  if (p.speed > 0 && p.speed < 0.1) {
    out.push(`speed=${p.speed} is below the slowest 0.1 (0 pauses); using 0.1`);
    p.speed = 0.1;
  }
  return out;
}

/** `p` with `change` applied (a teaching view's button), checked against the model like a
 *  shared link: the messages say what had to be dropped or clamped. */
export function withChange(
  p: Params,
  change: Partial<Params>,
  componentCount: number,
): { params: Params; messages: string[] } {
  const next = { ...p, comps: [...p.comps], ...change };
  return { params: next, messages: crossCheck(next, componentCount) };
}

/** The query string of a parameter set, parameters in a fixed order, defaults left out. */
export function toQuery(p: Params): string {
  const q = new URLSearchParams();
  for (const name of PARAM_NAMES) {
    const v = p[name];
    const d = DEFAULTS[name];
    const text = Array.isArray(v) ? v.join(',') : String(v);
    if (text !== (Array.isArray(d) ? d.join(',') : String(d))) q.set(name, text);
  }
  const s = q.toString();
  return s === '' ? '' : `?${s}`;
}

/** The Generator's params JSON (docs/CONTRACTS.md) for a parameter set. */
export function generatorParams(p: Params): Record<string, unknown> {
  const blend = p.gait === 'walk' ? 0 : p.gait === 'run' ? 1 : p.gait === 'blend' ? p.mix : null;
  return {
    method: p.method,
    target: p.target,
    seed: p.seed,
    alpha: p.alpha,
    threshold: p.threshold,
    dims: p.dims,
    blend,
    sigma_k: p.k,
    sigma_components: p.comps,
    sigma_from: p.from,
    population: p.population,
    init: p.init,
    mutation: p.mutation,
    reach: p.reach,
  };
}
