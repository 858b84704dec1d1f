//! The generation worker: owns its own GaitModel and runs one Generator at a time, so the page
//! keeps animating while the GA works. Protocol in web/src/protocol.ts.

import init, { GaitModel, Generator } from '../pkg/eigengait_wasm.js';
import { wasmUrl } from './wasmurl';
import { runGeneration } from './generation';
import type { FromWorker, RunRequest, ToWorker } from './protocol';

let model: GaitModel | null = null;
// The module is fetched and compiled as soon as the worker starts, while the page is still
// fetching the model file (time to first crowd, docs/figures-ga.md); `load` waits for it.
const wasm = init({ module_or_path: wasmUrl });
// Its failure is reported by `load`, when the model comes; not as an unhandled rejection before.
wasm.catch(() => {});
setTimeout(() => post({ type: 'started' }), 0);
let cancelledId = -1;
let running: Promise<void> = Promise.resolve();

const post = (msg: FromWorker, transfer: Transferable[] = []) =>
  (self as unknown as Worker).postMessage(msg, transfer);
const message = (e: unknown) => (e instanceof Error ? e.message : String(e));
// A macrotask, so that a queued 'cancel' message is handled between two batches.
const pause = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

self.onmessage = (ev: MessageEvent<ToWorker>) => {
  const msg = ev.data;
  if (msg.type === 'cancel') {
    cancelledId = msg.id;
    return;
  }
  // Init and runs are serialised: a run waits for the model and for the run before it.
  running = running.then(() => (msg.type === 'init' ? load(msg.model) : generate(msg)));
};

async function load(bytes: ArrayBuffer) {
  try {
    await wasm;
    model = new GaitModel(new Uint8Array(bytes));
    post({ type: 'ready', componentCount: model.componentCount, sampleCount: model.sampleCount });
  } catch (e) {
    post({
      type: 'error',
      id: null,
      message: `the worker could not load the model: ${message(e)}`,
    });
  }
}

async function generate(req: RunRequest) {
  if (!model) {
    post({ type: 'error', id: req.id, message: 'the worker has no model loaded' });
    return;
  }
  let gen: Generator | null = null;
  try {
    gen = new Generator(model, JSON.stringify(req.params));
    await runGeneration(model, gen, req, { post, cancelled: () => cancelledId >= req.id, pause });
  } catch (e) {
    post({ type: 'error', id: req.id, message: message(e) });
  } finally {
    // After a trap even freeing may throw; the page restarts this worker then.
    try {
      gen?.free();
    } catch {
      /* nothing more to release */
    }
  }
}
