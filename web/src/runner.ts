//! The page's side of the generation worker: starts a run per parameter change (cancelling the
//! one before), restarts a worker that crashed (but not for ever), tells its RunStatus (the
//! progress bar, progressbar.ts) how the run goes, and hands back only complete results, so a
//! failed or cancelled run leaves the last good crowd in place.

import type { RunStatus } from './progressbar';
import type { FromWorker, Progress, Result, ToWorker } from './protocol';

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
  /** The model file once it is in; until then messages wait in `held`. */
  private modelBytes: Uint8Array | null = null;
  private held: ToWorker[] = [];
  private readonly started: Promise<void>;
  private onStarted: () => void = () => {};
  // Settled by whichever worker gets there first: a restarted worker that loads still makes the
  // page ready, so one crash before 'ready' is not fatal; giving up on restarts is.
  private resolveReady: (v: { componentCount: number; sampleCount: number }) => void = () => {};
  private rejectReady: (e: Error) => void = () => {};

  constructor(
    private readonly makeWorker: () => Worker,
    /** The model file, or its promise: the worker is started at once either way (it compiles
     *  its WebAssembly meanwhile), and gets the model and any run asked for once it is in. */
    modelBytes: Uint8Array | Promise<Uint8Array>,
    private readonly hooks: RunnerHooks,
    /** Builds what shows the run, given the cancel action (the page: createProgressBar). */
    makeStatus: (cancel: () => void) => RunStatus,
  ) {
    this.status = makeStatus(() => this.cancel());
    this.started = new Promise((resolve) => {
      this.onStarted = resolve;
    });
    this.ready = new Promise((res, rej) => {
      this.resolveReady = res;
      this.rejectReady = rej;
    });
    this.start();
    // A model that never comes (the page failed to load it) leaves the worker idle: the page
    // reports that failure itself.
    void Promise.resolve(modelBytes).then(
      (bytes) => {
        this.modelBytes = bytes;
        this.sendInit();
        for (const m of this.held.splice(0)) this.worker.postMessage(m);
      },
      () => {},
    );
  }

  /** A fresh worker with its own copy of the model; messages sent meanwhile wait in its queue. */
  private start() {
    const worker = this.makeWorker();
    this.worker = worker;
    worker.onmessage = (ev: MessageEvent<FromWorker>) => {
      const m = ev.data;
      if (m.type === 'started') this.onStarted();
      else if (m.type === 'ready') {
        this.crashes = 0;
        this.resolveReady(m);
      } else if (m.type === 'error' && m.id === null) {
        this.rejectReady(new Error(m.message));
        this.fail(m.message, null);
      } else this.handle(m);
    };
    worker.onerror = (ev) => {
      ev.preventDefault();
      const msg = `the generation worker crashed: ${ev.message || 'unknown error'}`;
      this.onStarted(); // nobody waits for a worker that crashed
      this.fail(msg, this.active || null);
      this.restart();
    };
    if (this.modelBytes) this.sendInit();
  }

  private sendInit() {
    const copy = (this.modelBytes as Uint8Array).slice().buffer;
    this.worker.postMessage({ type: 'init', model: copy }, [copy]);
  }

  /** Posts to the worker, or holds the message until the model is in (and init sent first). */
  private post(msg: ToWorker) {
    if (this.modelBytes) this.worker.postMessage(msg);
    else this.held.push(msg);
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
      const msg = `the generation worker failed ${this.crashes} times in a row; generation is off until the page is reloaded`;
      this.rejectReady(new Error(msg));
      this.hooks.onError(msg, null);
      return;
    }
    this.start();
  }

  /**
   * Resolves once the worker's script has run (or it crashed), or after `waitMs`. Messages
   * posted to a worker before then are held in the page's thread and delivered only when that
   * thread is next free: a page that is about to be busy for a while waits for this first.
   */
  whenStarted(waitMs: number): Promise<void> {
    return Promise.race([this.started, new Promise<void>((r) => setTimeout(r, waitMs))]);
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
    this.post({ type: 'run', id, params, qualitySample });
    return id;
  }

  cancel(): void {
    if (this.active === 0) return;
    this.post({ type: 'cancel', id: this.active });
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
