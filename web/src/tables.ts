//! The model's tables for the teaching views, from GaitModel.summaryJson() (the object of
//! `eigengait model info --json`): eigenvalues, explained variance, sigma, the samples' scores
//! and which real trial each sample came from. Checked, so a bad summary gets a clear message.

import type { SampleSource } from './sets';

export interface ModelTables {
  sampleCount: number;
  componentCount: number;
  /** Share of the total variance per component, 0..1, largest first. */
  explained: number[];
  /** k standard deviations of the samples' scores (paper eq. 4), score units. */
  sigma: Float64Array;
  /** m x k samples' scores, row-major (sample j's score on component i at j * k + i). */
  scores: Float64Array;
  samples: SampleSource[];
}

export class SummaryError extends Error {}

function numbers(v: unknown, n: number, what: string): number[] {
  if (
    !Array.isArray(v) ||
    v.length !== n ||
    v.some((x) => typeof x !== 'number' || !Number.isFinite(x))
  ) {
    throw new SummaryError(`model summary: ${what} should be ${n} finite numbers`);
  }
  return v as number[];
}

export function tablesFromSummary(json: string): ModelTables {
  let s: Record<string, unknown>;
  try {
    s = JSON.parse(json) as Record<string, unknown>;
  } catch (e) {
    throw new SummaryError(`model summary is not JSON: ${(e as Error).message}`);
  }
  const m = Number(s.sample_count),
    k = Number(s.component_count);
  if (!Number.isInteger(m) || m < 1 || !Number.isInteger(k) || k < 1) {
    throw new SummaryError(
      `model summary: sample_count ${String(s.sample_count)} and component_count ${String(s.component_count)} should be whole numbers >= 1`,
    );
  }
  if (!Array.isArray(s.scores) || s.scores.length !== m)
    throw new SummaryError(`model summary: scores should have ${m} rows`);
  const scores = new Float64Array(m * k);
  (s.scores as unknown[]).forEach((row, j) => {
    scores.set(numbers(row, k, `scores[${j}]`), j * k);
  });
  const list = Array.isArray(s.samples) ? (s.samples as Array<Record<string, unknown>>) : [];
  if (list.length !== m) throw new SummaryError(`model summary: samples should list ${m} trials`);
  return {
    sampleCount: m,
    componentCount: k,
    explained: numbers(s.explained_variance_ratio, k, 'explained_variance_ratio'),
    sigma: Float64Array.from(numbers(s.sigma, k, 'sigma')),
    scores,
    samples: list.map((o) => ({
      file: String(o.source ?? '?'),
      subject: String(o.subject ?? '?'),
      gait: String(o.label ?? '?'),
    })),
  };
}
