//! One generation run inside the worker: steps the core's Generator in batches, reports progress
//! with the newly accepted PC1-PC2 points, stops on cancel, then measures quality on a sample.

import type { FromWorker, Result, RunRequest } from './protocol';
import { meanFigures, spreadIndices } from './quality';

/** Where an individual's higher components come from (the core's reconstruct::Base): 'winner'
 *  is its winning sample's, or the mean's when it has none (sample -1). */
export type Base = 'sample' | 'mean' | 'winner';

/** The parts of the wasm GaitModel and Generator that a run uses (docs/CONTRACTS.md). */
export interface ModelLike {
  metricsJson(scores: Float64Array, sample: number, mode: Base): string;
}
export interface GeneratorLike {
  step(maxEvaluations: number): boolean;
  readonly accepted: number;
  readonly generations: number;
  readonly evaluations: number;
  scores(): Float64Array;
  y(): Float64Array;
  sample(): Int32Array;
  reportJson(): string;
  free?(): void;
}

export interface RunHooks {
  post(msg: FromWorker, transfer?: Transferable[]): void;
  /** True once the page asked to cancel this run. */
  cancelled(): boolean;
  /** Lets the worker read incoming messages (a cancel) between batches. */
  pause(): Promise<void>;
}

/** Fitness evaluations per step: small enough to answer a cancel within a fraction of a second. */
export const EVALUATIONS_PER_STEP = 4000;
/** Progress messages are sent at most this often, milliseconds. */
const PROGRESS_EVERY_MS = 100;

export async function runGeneration(
  model: ModelLike,
  gen: GeneratorLike,
  req: RunRequest,
  hooks: RunHooks,
): Promise<void> {
  const dims = Number(req.params.dims);
  const target = Number(req.params.target);
  let sent = 0;
  let last = -Infinity;
  let firstGeneration: number | null = null;
  const report = (force: boolean) => {
    const now = Date.now();
    if (!force && now - last < PROGRESS_EVERY_MS) return;
    last = now;
    const accepted = gen.accepted;
    let newPoints = new Float64Array(0);
    if (accepted > sent && dims >= 2) {
      const all = gen.scores();
      newPoints = new Float64Array((accepted - sent) * 2);
      for (let i = sent; i < accepted; i++) {
        newPoints[(i - sent) * 2] = all[i * dims];
        newPoints[(i - sent) * 2 + 1] = all[i * dims + 1];
      }
      sent = accepted;
    }
    hooks.post(
      {
        type: 'progress',
        id: req.id,
        accepted,
        target,
        generations: gen.generations,
        evaluations: gen.evaluations,
        newPoints,
        firstGeneration,
      },
      [newPoints.buffer],
    );
  };
  for (let batch = 0; ; batch++) {
    if (hooks.cancelled()) {
      hooks.post({ type: 'cancelled', id: req.id });
      return;
    }
    // The first step is one evaluation, which the GA rounds up to exactly generation 0 (the core
    // steps whole generations): so the page can tell generation 0's individuals from bred ones.
    const finished = gen.step(batch === 0 ? 1 : EVALUATIONS_PER_STEP);
    if (batch === 0 && gen.generations > 0) firstGeneration = gen.accepted;
    report(finished);
    if (finished) break;
    await hooks.pause();
  }
  const scores = gen.scores();
  const y = gen.y();
  const sample = gen.sample();
  const count = y.length;
  // A failure here loses only the figures, never the generated crowd.
  let qualityPer: Result['qualityPer'] = [];
  let qualityError: string | undefined;
  try {
    qualityPer = spreadIndices(count, req.qualitySample).map((index) => {
      const row = scores.slice(index * dims, (index + 1) * dims);
      return {
        index,
        figures: JSON.parse(model.metricsJson(row, sample[index], 'winner')) as Record<
          string,
          unknown
        >,
      };
    });
  } catch (e) {
    qualityPer = [];
    qualityError = e instanceof Error ? e.message : String(e);
  }
  hooks.post(
    {
      type: 'done',
      id: req.id,
      dims,
      scores,
      y,
      sample,
      report: JSON.parse(gen.reportJson()) as Record<string, unknown>,
      quality: meanFigures(qualityPer.map((q) => q.figures)),
      qualityCount: qualityPer.length,
      qualityPer,
      qualityError,
    },
    [scores.buffer, y.buffer, sample.buffer],
  );
}
