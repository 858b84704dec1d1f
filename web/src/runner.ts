//! The page's side of the generation worker: starts a run per parameter change (cancelling the
//! one before), restarts a worker that crashed (but not for ever), tells its RunStatus (the
//! progress bar, progressbar.ts) how the run goes, and hands back only complete results, so a
//! failed or cancelled run leaves the last good crowd in place.

import type { RunStatus } from './progressbar';
import type { FromWorker, Progress, Result } from './protocol';

export interface RunnerHooks {
  onProgress(p: Progress): void;
  onResult(r: Result): void;
  /** A run (id) or the worker itself (id null) failed. */
  onError(message: string, id: number | null): void;
  onCancelled(id: number): void;
}

/** Crashes in a row, with no 'ready' between them, after which the worker is not started again. */
export const MAX_RESTARTS = 2;

export class Runner {
  private nextId = 1;
  private crashes = 0;
  private stopped = false;
  private active = 0;
  private readonly ready: Promise<{ componentCount: number; sampleCount: number }>;
  private readonly status: RunStatus;

  private worker!: Worker;

  constructor(
    private readonly makeWorker: () => Worker,
    private readonly modelBytes: Uint8Array,
    private readonly hooks: RunnerHooks,
    /** Builds what shows the run, given the cancel action (the page: createProgressBar). */
    makeStatus: (cancel: () => void) => RunStatus,
  ) {
    this.status = makeStatus(() => this.cancel());
    let resolveReady: (v: { componentCount: number; sampleCount: number }) => void = () => {};
    let rejectReady: (e: Error) => void = () => {};
    this.ready = new Promise((res, rej) => {
      resolveReady = res;
      rejectReady = rej;
    });
    this.start(resolveReady, rejectReady);
  }

  /** A fresh worker with its own copy of the model; messages sent meanwhile wait in its queue. */
  private start(
    onReady: (v: { componentCount: number; sampleCount: number }) => void,
    onFail: (e: Error) => void,
  ) {
    const worker = this.makeWorker();
    this.worker = worker;
    worker.onmessage = (ev: MessageEvent<FromWorker>) => {
      const m = ev.data;
      if (m.type === 'ready') {
        this.crashes = 0;
        onReady(m);
      } else if (m.type === 'error' && m.id === null) {
        onFail(new Error(m.message));
        this.fail(m.message, null);
      } else this.handle(m);
    };
    worker.onerror = (ev) => {
      ev.preventDefault();
      const msg = `the generation worker crashed: ${ev.message || 'unknown error'}`;
      onFail(new Error(msg));
      this.fail(msg, this.active || null);
      this.restart();
    };
    const copy = this.modelBytes.slice().buffer;
    worker.postMessage({ type: 'init', model: copy }, [copy]);
  }

  /**
   * After a crash or a WebAssembly trap the module may be in a bad state: start over, but not
   * for ever: a worker that dies before it is ready (a script that cannot load) would otherwise
   * be respawned in a tight loop.
   */
  private restart() {
    this.worker.terminate();
    if (++this.crashes > MAX_RESTARTS) {
      this.stopped = true;
      this.hooks.onError(
        `the generation worker failed ${this.crashes} times in a row; generation is off until the page is reloaded`,
        null,
      );
      return;
    }
    this.start(
      () => {},
      () => {},
    );
  }

  /** Resolves once the worker has its model; rejects when it could not load it. */
  whenReady() {
    return this.ready;
  }

  get running(): boolean {
    return this.active !== 0;
  }

  run(params: Record<string, unknown>, qualitySample: number): number {
    this.cancel();
    const id = this.nextId++;
    if (this.stopped) {
      this.hooks.onError('the generation worker is not running (reload the page)', id);
      return id;
    }
    this.active = id;
    this.status.started();
    this.worker.postMessage({ type: 'run', id, params, qualitySample });
    return id;
  }

  cancel(): void {
    if (this.active === 0) return;
    this.worker.postMessage({ type: 'cancel', id: this.active });
    this.hooks.onCancelled(this.active);
    this.active = 0;
    this.status.ended();
  }

  private handle(m: FromWorker) {
    if (!('id' in m) || m.id !== this.active) return; // a run that was replaced or cancelled
    if (m.type === 'progress') {
      this.status.progress(m);
      this.hooks.onProgress(m);
    } else if (m.type === 'done') {
      this.active = 0;
      this.status.ended();
      this.hooks.onResult(m);
    } else if (m.type === 'error') {
      this.fail(m.message, m.id);
      // The core's own refusals start with "eigengait: "; anything else (a trap) poisons the module.
      if (!m.message.startsWith('eigengait: ')) this.restart();
    }
  }

  private fail(message: string, id: number | null) {
    this.active = 0;
    this.status.ended();
    this.hooks.onError(message, id);
  }
}
