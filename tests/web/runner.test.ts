// The page's worker runner: a worker that keeps crashing is not respawned for ever.
import { describe, expect, it } from 'vitest';
import type { RunStatus } from '../../web/src/progressbar';
import { MAX_RESTARTS, Runner } from '../../web/src/runner';

/** A stand-in Worker that fails like a worker script that cannot load: onerror after init. */
class CrashingWorker {
  onmessage: ((ev: MessageEvent) => void) | null = null;
  onerror: ((ev: { message: string; preventDefault(): void }) => void) | null = null;
  terminated = false;
  postMessage(msg: { type: string }) {
    if (msg.type === 'init')
      setTimeout(() => {
        if (!this.terminated) this.onerror?.({ message: 'boom', preventDefault() {} });
      }, 0);
  }
  terminate() {
    this.terminated = true;
  }
}

/** A stand-in Worker that loads, then crashes on every run. */
class ReadyThenCrashWorker extends CrashingWorker {
  postMessage(msg: { type: string }) {
    if (msg.type === 'init')
      setTimeout(
        () =>
          this.onmessage?.({
            data: { type: 'ready', componentCount: 4, sampleCount: 3 },
          } as MessageEvent),
        0,
      );
    if (msg.type === 'run')
      setTimeout(() => {
        if (!this.terminated) this.onerror?.({ message: 'trap', preventDefault() {} });
      }, 0);
  }
}

/** A RunStatus that records what it was told, in order. */
function recorder(): { seen: string[]; make: () => RunStatus } {
  const seen: string[] = [];
  return {
    seen,
    make: () => ({
      started: () => seen.push('started'),
      progress: () => seen.push('progress'),
      ended: () => seen.push('ended'),
    }),
  };
}
const settle = () => new Promise((r) => setTimeout(r, 20));

describe('Runner', () => {
  it('stops restarting a worker that crashes before it is ready, and says so', async () => {
    let made = 0;
    const errors: string[] = [];
    const runner = new Runner(
      () => {
        made++;
        return new CrashingWorker() as unknown as Worker;
      },
      new Uint8Array(4),
      {
        onProgress() {},
        onResult() {},
        onCancelled() {},
        onError: (m) => {
          errors.push(m);
        },
      },
      recorder().make,
    );
    runner.whenReady().catch(() => {});
    await settle();
    await settle();
    expect(made).toBe(MAX_RESTARTS + 1);
    expect(errors.at(-1)).toMatch(/generation is off until the page is reloaded/);
    const before = errors.length;
    runner.run({}, 1);
    expect(errors.length).toBe(before + 1);
    expect(runner.running).toBe(false);
  });

  it('is ready when a worker restarted after a crash before its ready loads, and rejects only on giving up', async () => {
    let made = 0;
    const runner = new Runner(
      () => {
        made++;
        return (made === 1
          ? new CrashingWorker()
          : new ReadyThenCrashWorker()) as unknown as Worker;
      },
      new Uint8Array(4),
      { onProgress() {}, onResult() {}, onCancelled() {}, onError() {} },
      recorder().make,
    );
    await expect(runner.whenReady()).resolves.toEqual({
      type: 'ready',
      componentCount: 4,
      sampleCount: 3,
    });
    expect(made).toBe(2);
    const giving = new Runner(
      () => new CrashingWorker() as unknown as Worker,
      new Uint8Array(4),
      { onProgress() {}, onResult() {}, onCancelled() {}, onError() {} },
      recorder().make,
    );
    await expect(giving.whenReady()).rejects.toThrow(
      /generation is off until the page is reloaded/,
    );
  });

  it('keeps restarting a worker that was ready between crashes, ending each run it showed', async () => {
    let made = 0;
    const status = recorder();
    const runner = new Runner(
      () => {
        made++;
        return new ReadyThenCrashWorker() as unknown as Worker;
      },
      new Uint8Array(4),
      {
        onProgress() {},
        onResult() {},
        onCancelled() {},
        onError() {},
      },
      status.make,
    );
    await runner.whenReady();
    for (let i = 0; i < MAX_RESTARTS + 2; i++) {
      runner.run({}, 1);
      await settle();
    }
    expect(made).toBe(MAX_RESTARTS + 3);
    expect(status.seen).toEqual(
      Array(MAX_RESTARTS + 2)
        .fill(['started', 'ended'])
        .flat(),
    );
  });

  it('starts the worker before the model is in, then sends it the model and the runs asked for meanwhile, in order', async () => {
    const sent: string[] = [];
    let made = 0;
    let giveModel: (b: Uint8Array) => void = () => {};
    const runner = new Runner(
      () => {
        made++;
        return {
          onmessage: null,
          onerror: null,
          postMessage: (m: { type: string }) => sent.push(m.type),
          terminate() {},
        } as unknown as Worker;
      },
      new Promise<Uint8Array>((resolve) => {
        giveModel = resolve;
      }),
      { onProgress() {}, onResult() {}, onCancelled() {}, onError() {} },
      recorder().make,
    );
    runner.run({}, 1);
    runner.run({}, 1);
    await settle();
    expect(made).toBe(1);
    expect(sent).toEqual([]);
    giveModel(new Uint8Array(4));
    await settle();
    expect(sent).toEqual(['init', 'run', 'cancel', 'run']);
    runner.run({}, 1);
    expect(sent.slice(4)).toEqual(['cancel', 'run']);
  });
});
