//! Which WebAssembly module this browser gets: the SIMD128 build where the browser validates a
//! SIMD instruction, else the scalar build (same exports and results, slower; see
//! scripts/build-wasm.sh). Used by the page and by the worker.

import simdUrl from '../pkg/eigengait_wasm_bg.wasm?url';
import scalarUrl from '../pkg/eigengait_wasm_scalar_bg.wasm?url';

/** A module of one function: i32.const 0, i8x16.splat, i8x16.popcnt (valid only with SIMD). */
export const SIMD_PROBE = new Uint8Array([
  0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15,
  253, 98, 11,
]);

export function hasSimd(): boolean {
  try {
    return WebAssembly.validate(SIMD_PROBE);
  } catch {
    return false;
  }
}

export const wasmUrl: string = hasSimd() ? simdUrl : scalarUrl;
