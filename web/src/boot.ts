//! Loading what the app needs, each failure named for the page: the model file (fetched by a
//! relative URL, so the app works under any base path) and the WebAssembly module.

import init, { GaitModel } from '../pkg/eigengait_wasm.js';
import wasmUrl from '../pkg/eigengait_wasm_bg.wasm?url';
import { errorText } from './errors';
import type { ModelKind } from './params';

export const MODEL_URL = 'models/gait.egm';
/** The model file of each kind (built by `eigengait model build --features ...`; README). */
export const MODEL_FILES: Readonly<Record<ModelKind, string>> = {
  time: MODEL_URL,
  fourier: 'models/gait-fourier.egm',
  wavelet: 'models/gait-wavelet.egm',
};

/** An error with a short headline for the page and the detail underneath. */
export class BootError extends Error {
  constructor(
    readonly headline: string,
    detail: string,
  ) {
    super(detail);
  }
}

export async function fetchModel(url = MODEL_URL): Promise<Uint8Array> {
  let res: Response;
  try {
    res = await fetch(new URL(url, document.baseURI));
  } catch (e) {
    throw new BootError('The gait model could not be loaded', `${url}: ${errorText(e)}`);
  }
  if (!res.ok)
    throw new BootError(
      'The gait model could not be loaded',
      `${url}: the server answered ${res.status} ${res.statusText}`,
    );
  const bytes = new Uint8Array(await res.arrayBuffer());
  if (bytes.length < 8)
    throw new BootError(
      'The gait model could not be loaded',
      `${url}: the file is only ${bytes.length} bytes`,
    );
  return bytes;
}

export async function loadModel(bytes: Uint8Array, url = MODEL_URL): Promise<GaitModel> {
  try {
    await init({ module_or_path: wasmUrl });
  } catch (e) {
    throw new BootError(
      'The WebAssembly module could not be started',
      `${errorText(e)} (this page needs a browser with WebAssembly)`,
    );
  }
  try {
    return new GaitModel(bytes);
  } catch (e) {
    throw new BootError('The gait model file is not valid', `${url}: ${errorText(e)}`);
  }
}
