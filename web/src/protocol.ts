//! Messages between the page and the generation worker (web/src/worker.ts). Typed arrays travel
//! as transferables; scores are row-major, `dims` values per individual, in model units.

export interface RunRequest {
  type: 'run';
  id: number;
  /** The Generator's params (docs/CONTRACTS.md), as an object. */
  params: Record<string, unknown>;
  /** How many individuals get quality figures (metricsJson) once the run is done. */
  qualitySample: number;
}

export type ToWorker =
  | { type: 'init'; model: ArrayBuffer }
  | RunRequest
  | { type: 'cancel'; id: number };

export interface Progress {
  type: 'progress';
  id: number;
  accepted: number;
  target: number;
  generations: number;
  evaluations: number;
  /** PC1 and PC2 of the individuals accepted since the previous message, interleaved [x0, y0, x1, ...]. */
  newPoints: Float64Array;
  /** How many individuals the GA's generation 0 accepted (those come first; the rest were
   *  bred); null for samplers without generations. */
  firstGeneration: number | null;
}

export interface Result {
  type: 'done';
  id: number;
  dims: number;
  scores: Float64Array;
  y: Float64Array;
  sample: Int32Array;
  report: Record<string, unknown>;
  /** Mean of each numeric quality figure over `qualityCount` individuals spread through the set. */
  quality: Record<string, number>;
  qualityCount: number;
  /** The indices (into the result) whose quality figures were computed, and their figures. */
  qualityPer: Array<{ index: number; figures: Record<string, unknown> }>;
  /** Why the quality figures are missing, when measuring them failed. */
  qualityError?: string;
}

export type FromWorker =
  /** The worker's script has run (sent from the task after it): a message posted to it now is
   *  delivered at once, where one posted earlier waits for the page's thread to be free. */
  | { type: 'started' }
  | { type: 'ready'; componentCount: number; sampleCount: number }
  | Progress
  | Result
  | { type: 'cancelled'; id: number }
  | { type: 'error'; id: number | null; message: string };
