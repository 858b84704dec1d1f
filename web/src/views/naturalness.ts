//! Naturalness measured, for colouring and for the breakdown plot: the core's figures
//! (metricsJson) of each individual, against the band the real samples themselves span.
//! Measuring takes a few milliseconds a gait, so it runs in small slices between frames.

import type { ModelLike } from '../generation';
import type { ModelTables } from '../tables';

/** The measured figures the crowd can be coloured by, with the unit and how far past the data's band is "red". */
export const FIGURES = {
  range: {
    key: 'range_excess_deg',
    label: 'joint-range excess',
    short: 'range excess',
    unit: '°',
    about: 'how far a joint turns beyond anything in the real data',
    redBeyond: 15,
  },
  penetration: {
    key: 'penetration_cm',
    label: 'ground penetration',
    short: 'penetration',
    unit: 'cm',
    about: 'how deep a foot sinks below where real feet plant',
    redBeyond: 3,
  },
  sliding: {
    key: 'sliding_cm',
    label: 'foot sliding',
    short: 'sliding',
    unit: 'cm',
    about: 'how far planted feet slide over one cycle',
    redBeyond: 40,
  },
} as const;
export type FigureName = keyof typeof FIGURES;

export type MetricsModel = ModelLike;

/** The middle 90% of the real samples' values of one figure, [5th, 95th percentile]. */
export type Band = [number, number];

/** Milliseconds of measuring (about 4 ms a gait) before the page gets a turn to draw. */
const SLICE_MS = 40;
const nextSlice = () => new Promise<void>((r) => setTimeout(r, 0));

export function measureOne(
  model: MetricsModel,
  scores: Float64Array,
  sample: number,
): Record<string, number> {
  return JSON.parse(model.metricsJson(scores, sample, 'winner')) as Record<string, number>;
}

/** Figures of `count` gaits, row(i) giving each one's scores and base sample; stops early when `stale()`. */
export async function measureMany(
  model: MetricsModel,
  count: number,
  row: (i: number) => { scores: Float64Array; sample: number },
  stale: () => boolean = () => false,
  progress: (done: number) => void = () => {},
): Promise<Array<Record<string, number>> | null> {
  const out: Array<Record<string, number>> = [];
  let slice = performance.now();
  for (let i = 0; i < count; i++) {
    if (performance.now() - slice > SLICE_MS) {
      progress(i);
      await nextSlice();
      if (stale()) return null;
      slice = performance.now();
    }
    const r = row(i);
    out.push(measureOne(model, r.scores, r.sample));
  }
  progress(count);
  return out;
}

export function percentile(values: number[], q: number): number {
  const s = [...values].sort((a, b) => a - b);
  if (s.length === 0) return 0;
  const at = (s.length - 1) * q;
  const lo = Math.floor(at);
  return s[lo] + (s[Math.min(s.length - 1, lo + 1)] - s[lo]) * (at - lo);
}

/** The real samples' own figures (each sample rebuilt from all its scores), computed once. */
export function createDataBands(model: MetricsModel, tables: ModelTables) {
  let bands: Promise<Record<FigureName, Band>> | null = null;
  return (): Promise<Record<FigureName, Band>> => {
    bands ??= measureMany(model, tables.sampleCount, (j) => ({
      scores: tables.scores.slice(j * tables.componentCount, (j + 1) * tables.componentCount),
      sample: j,
    })).then((figs) => {
      const out = {} as Record<FigureName, Band>;
      for (const name of Object.keys(FIGURES) as FigureName[]) {
        const v = (figs ?? []).map((f) => f[FIGURES[name].key]);
        out[name] = [percentile(v, 0.05), percentile(v, 0.95)];
      }
      return out;
    });
    return bands;
  };
}

/** 1 inside the data's band, falling to 0 at `redBeyond` past its top: the crowd's colour value. */
export function naturalness(name: FigureName, value: number, band: Band): number {
  const past = value - band[1];
  return past <= 0 ? 1 : Math.max(0, 1 - past / FIGURES[name].redBeyond);
}

/** The colour key's words: what the colour shows and where its ends are. */
export function colourKey(name: FigureName, band: Band): string {
  const f = FIGURES[name];
  const hi = band[1].toFixed(1);
  return `colour: ${f.label}, measured (${f.about}). Teal: inside the real samples' band (up to ${hi} ${f.unit}); red: ${f.redBeyond} ${f.unit} or more beyond it.`;
}
