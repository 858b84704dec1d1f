//! Reads the parts of the model file (public/models/gait.egm, layout in docs/CONTRACTS.md) that the
//! teaching views need and the wasm API does not hand out: eigenvalues, sigma, the samples' scores
//! and which real trial each sample came from.

import type { SampleSource } from './sets';

export interface ModelTables {
  header: Record<string, unknown>;
  /** k eigenvalues of the (weighted) covariance, largest first. */
  eigenvalues: Float32Array;
  /** k standard deviations of the samples' scores (paper eq. 4). */
  sigma: Float32Array;
  /** m x k samples' scores, row-major (sample j's score on component i at j * k + i). */
  scores: Float32Array;
  sampleCount: number;
  componentCount: number;
  samples: SampleSource[];
}

/** Thrown when the bytes are not a model file of the expected size; the message says what is off. */
export class ModelFileError extends Error {}

function pick(o: Record<string, unknown>, keys: string[]): string | undefined {
  for (const k of keys) if (typeof o[k] === 'string' || typeof o[k] === 'number') return String(o[k]);
  return undefined;
}

/** Which trial each sample is, from the header's sample list (tolerating a few field spellings). */
function sampleSources(header: Record<string, unknown>, m: number): SampleSource[] {
  const list = Array.isArray(header.samples) ? (header.samples as unknown[]) : [];
  return Array.from({ length: m }, (_, j) => {
    const o = (typeof list[j] === 'object' && list[j] !== null ? list[j] : {}) as Record<string, unknown>;
    const file = pick(o, ['file', 'source', 'trial', 'name']) ?? `sample ${j}`;
    const subject = pick(o, ['subject']) ?? (/^(\d+)_/.exec(file.split('/').pop() ?? '')?.[1] ?? '?');
    const gait = pick(o, ['label', 'gait', 'kind', 'class']) ?? '?';
    return { file, subject, gait };
  });
}

/**
 * `m`, `k` and `d` come from the loaded GaitModel (sampleCount, componentCount, d = F * P + 3); the
 * f32 arrays follow the header in the contract's order: mean, components, eigenvalues, sigma, scores.
 */
export function readModelTables(bytes: Uint8Array, m: number, k: number, d: number): ModelTables {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.byteLength < 8 || String.fromCharCode(...bytes.subarray(0, 4)) !== 'EGM1') {
    throw new ModelFileError('the model file does not start with "EGM1"');
  }
  const h = view.getUint32(4, true);
  if (8 + h > bytes.byteLength) throw new ModelFileError(`the model header claims ${h} bytes but the file has ${bytes.byteLength}`);
  let header: Record<string, unknown>;
  try {
    header = JSON.parse(new TextDecoder().decode(bytes.subarray(8, 8 + h))) as Record<string, unknown>;
  } catch (e) {
    throw new ModelFileError(`the model header is not JSON: ${(e as Error).message}`);
  }
  const start = Math.ceil((8 + h) / 4) * 4;
  const floats = d + k * d + k + k + m * k;
  if (start + floats * 4 > bytes.byteLength) {
    throw new ModelFileError(`the model file is ${bytes.byteLength} bytes, too short for ${m} samples x ${k} components of ${d} values`);
  }
  // Copied out so that the (large) file buffer can be dropped, and to avoid alignment constraints.
  const at = (offsetFloats: number, n: number) => {
    const out = new Float32Array(n);
    for (let i = 0; i < n; i++) out[i] = view.getFloat32(start + (offsetFloats + i) * 4, true);
    return out;
  };
  const base = d + k * d;
  return {
    header, eigenvalues: at(base, k), sigma: at(base + k, k), scores: at(base + 2 * k, m * k),
    sampleCount: m, componentCount: k, samples: sampleSources(header, m),
  };
}

/** Share of the total variance per component (eigenvalue / sum of eigenvalues), 0..1. */
export function explainedVariance(eigenvalues: Float32Array): number[] {
  const total = eigenvalues.reduce((s, v) => s + Math.max(0, v), 0);
  return [...eigenvalues].map((v) => (total > 0 ? Math.max(0, v) / total : 0));
}
