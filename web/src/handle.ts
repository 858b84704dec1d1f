//! The page's handle on `window.eigengait`: what the browser tests (and people poking at the page
//! from the console) reach into. main.ts fills it once the app has started.

import type { GaitModel } from '../pkg/eigengait_wasm.js';
import type { Params } from './params';
import type { createPicking } from './pickui';
import type { Result } from './protocol';
import type { Runner } from './runner';
import type { createView } from './view3d';
import type { createViews } from './views/index';

export interface AppHandle {
  /** The loaded model (the export tests call its `features` and `export`). */
  model: GaitModel;
  view: ReturnType<typeof createView>;
  /** Runs started and results shown so far. */
  generation: { started: number; done: number };
  params(): Params;
  /** The result the crowd shows, null before the first. */
  result(): Result | null;
  picking: ReturnType<typeof createPicking>;
  runner: Runner;
  regenerate(): void;
  /** The teacher's views: solo, compare, playback, presentation (views/index.ts). */
  views: ReturnType<typeof createViews>;
  /** The loaded model's features as its file states them (`features` of summaryJson). */
  features(): ModelFeatures;
}

/** What the PCA of the loaded model ran on: `kind` time, fourier or wavelet, and its parameters. */
export interface ModelFeatures {
  kind: 'time' | 'fourier' | 'wavelet';
  harmonics?: number;
  wavelet?: 'haar' | 'db2';
  levels?: number;
}

declare global {
  interface Window {
    /** Set once the app has started (main.ts); absent before. */
    eigengait?: AppHandle;
  }
}
