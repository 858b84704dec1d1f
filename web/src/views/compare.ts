//! What the solo and compare views show for a picked individual: its gait, and beside it the
//! real gait it comes from (its winning sample; in sigma mode the same sample at k = 0, or the
//! mean gait when pushing from the mean), each with a title a class can read from the back.

import type { Params } from '../params';
import type { Result } from '../protocol';
import type { ModelTables } from '../tables';
import type { Shown } from './screen';
import { measureOne, type MetricsModel } from './naturalness';

/** Component and sign of sigma-sampler individual i (listed origin by origin, component by component, + first). */
export function sigmaMove(
  i: number,
  p: Params,
): { origin: number; component: number; sign: number } {
  const n = p.comps.length;
  return {
    origin: Math.floor(i / (2 * n)),
    component: p.comps[Math.floor(i / 2) % n],
    sign: i % 2 === 0 ? 1 : -1,
  };
}

function sampleName(t: ModelTables, j: number): string {
  const s = t.samples[j];
  return s ? `CMU ${s.file.replace(/\.(bvh|amc)$/i, '')} (${s.gait})` : `sample ${j}`;
}

/** The measured figures in one line, for a lane's title. */
function figuresLine(model: MetricsModel, scores: Float64Array, sample: number): string {
  try {
    const f = measureOne(model, scores, sample);
    return `range excess ${f.range_excess_deg.toFixed(1)}° · penetration ${f.penetration_cm.toFixed(1)} cm · sliding ${f.sliding_cm.toFixed(0)} cm`;
  } catch {
    return '';
  }
}

/** Individual i of a run's rows (scores are `dims` values a row). */
export function individualOf(r: Pick<Result, 'scores' | 'sample' | 'y' | 'dims'>, i: number) {
  return {
    scores: r.scores.slice(i * r.dims, (i + 1) * r.dims),
    sample: r.sample[i],
    y: r.y[i],
    dims: r.dims,
  };
}

export function describeIndividual(r: Result, p: Params, t: ModelTables, i: number): string {
  const s = r.sample[i];
  if (p.method === 'sigma') {
    const m = sigmaMove(i, p);
    const from = p.from === 'mean' ? 'the mean gait' : sampleName(t, s);
    return `#${i}: ${from} ${m.sign > 0 ? '+' : '−'}${p.k}σ on PC${m.component + 1} · Y = ${r.y[i].toFixed(2)}`;
  }
  return `Generated #${i} · Y = ${r.y[i].toFixed(2)}${s >= 0 ? ` · from ${sampleName(t, s)}` : ''}`;
}

/** One lane (solo) or two (compare: the real gait on the left). */
export function shownFor(
  view: 'solo' | 'compare',
  r: Result,
  p: Params,
  t: ModelTables,
  model: MetricsModel,
  i: number,
): Shown[] {
  const g = individualOf(r, i);
  const me: Shown = {
    gait: g,
    title: `${describeIndividual(r, p, t, i)}\n${figuresLine(model, g.scores, g.sample)}`,
  };
  if (view === 'solo') return [me];
  const s = g.sample;
  const base =
    s >= 0
      ? t.scores.slice(s * t.componentCount, s * t.componentCount + r.dims)
      : new Float64Array(r.dims);
  const ref = { scores: base, sample: s, y: 1, dims: r.dims };
  const what =
    p.method === 'sigma'
      ? s >= 0
        ? `${sampleName(t, s)} at k = 0 (real)`
        : 'the mean gait (k = 0)'
      : s >= 0
        ? `Real sample ${sampleName(t, s)}`
        : 'the mean gait';
  return [{ gait: ref, title: `${what}\n${figuresLine(model, base, s)}` }, me];
}
