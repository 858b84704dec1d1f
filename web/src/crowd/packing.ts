//! Texture layouts shared by the CPU packing code and the GPU passes, and the packing itself.
//!
//! Basis texture (RGBA float, one texel per 3-vector, w unused): texel (x, y) with
//!   y = basis row r (docs/CONTRACTS.md `poseBasis`: m sample bases, the mean, then dims components),
//!   x = f * SLOTS + slot, f = frame 0..F-1, slot 0 = root position (metres),
//!   slot 1 = root rotation vector, slot 1 + j = joint j's local rotation vector (radians), j = 1..22.
//! So float index r * F * P + f * P + 3 * slot + c lands in texel (f * SLOTS + slot, r), channel c.
//!
//! Instance texture (RGBA float): instance i owns INSTANCE_HEADER_TEXELS + ceil(dims / 4) texels,
//! laid out by `instanceTexel`. Header texel 0 = (base row, phase at t = 0 in cycles, height scale,
//! cadence in cycles per second); texel 1 = (cos, sin of half the angle on the plaza at t = 0, plaza
//! radius in metres, build (girth factor)); then the scores, 4 per texel. Half angles, so the GPU
//! turns the plaza by angle addition instead of float32 sin/cos (SwiftShader's were 2e-4 rad off).

export const FRAMES = 64;
export const SLOTS = 24; // root position + 23 rotations
export const FLOATS_PER_FRAME = 72; // P = 6 + 3 (J - 1)
export const INSTANCE_HEADER_TEXELS = 2;
/** Largest texture width used; WebGL2 guarantees at least 2048. */
export const MAX_WIDTH = 2048;
/** Upper bound on dims that the pose shader's loop is compiled for. */
export const MAX_DIMS = 64;

export const HEADER = {
  baseRow: 0,
  phase0: 1,
  scale: 2,
  cadence: 3,
  halfCos: 4,
  halfSin: 5,
  radius: 6,
  build: 7,
} as const;

export interface TexelGrid {
  /** Texels one instance owns, consecutive in a row. */
  perInstance: number;
  /** Instances per texture row. */
  perRow: number;
  width: number;
  height: number;
}

/** How `count` instances of `perInstance` texels each are wrapped into rows of at most MAX_WIDTH. */
export function texelGrid(count: number, perInstance: number): TexelGrid {
  const perRow = Math.max(1, Math.floor(MAX_WIDTH / perInstance));
  return {
    perInstance,
    perRow,
    width: perRow * perInstance,
    height: Math.max(1, Math.ceil(count / perRow)),
  };
}

/** Texel coordinates of instance i's t-th texel. */
export function instanceTexel(g: TexelGrid, i: number, t: number): [number, number] {
  return [(i % g.perRow) * g.perInstance + t, Math.floor(i / g.perRow)];
}

export function instanceTexels(dims: number): number {
  return INSTANCE_HEADER_TEXELS + Math.ceil(dims / 4);
}

/** Repacks `poseBasis(dims)` (rows x F * P floats) into the basis texture's RGBA floats. */
export function packBasis(
  basis: Float32Array,
  rows: number,
): { data: Float32Array; width: number; height: number } {
  const rowLen = FRAMES * FLOATS_PER_FRAME;
  if (basis.length !== rows * rowLen) {
    throw new Error(
      `crowd: poseBasis has ${basis.length} floats, expected ${rows} rows x ${rowLen}`,
    );
  }
  const width = FRAMES * SLOTS;
  const data = new Float32Array(width * rows * 4);
  for (let r = 0; r < rows; r++) {
    for (let f = 0; f < FRAMES; f++) {
      for (let slot = 0; slot < SLOTS; slot++) {
        const src = r * rowLen + f * FLOATS_PER_FRAME + slot * 3;
        const dst = (r * width + f * SLOTS + slot) * 4;
        data[dst] = basis[src];
        data[dst + 1] = basis[src + 1];
        data[dst + 2] = basis[src + 2];
      }
    }
  }
  return { data, width, height: rows };
}

/** What each character plays and where it walks; all arrays have one entry per character. */
export interface InstanceParams {
  baseRow: Int32Array;
  phase0: Float32Array;
  scale: Float32Array;
  cadence: Float32Array;
  theta0: Float32Array;
  radius: Float32Array;
  build: Float32Array;
  /** count x dims scores, row-major. */
  scores: Float64Array;
  dims: number;
}

/** Packs instance parameters into the instance texture's RGBA floats (layout above). */
export function packInstances(
  p: InstanceParams,
  count: number,
): { data: Float32Array; grid: TexelGrid } {
  const grid = texelGrid(count, instanceTexels(p.dims));
  const data = new Float32Array(grid.width * grid.height * 4);
  for (let i = 0; i < count; i++) {
    const [x, y] = instanceTexel(grid, i, 0);
    const at = (y * grid.width + x) * 4;
    const header = [
      p.baseRow[i],
      p.phase0[i],
      p.scale[i],
      p.cadence[i],
      Math.cos(p.theta0[i] / 2),
      Math.sin(p.theta0[i] / 2),
      p.radius[i],
      p.build[i],
    ];
    for (let h = 0; h < header.length; h++) data[at + h] = header[h];
    for (let k = 0; k < p.dims; k++)
      data[at + INSTANCE_HEADER_TEXELS * 4 + k] = p.scores[i * p.dims + k];
  }
  return { data, grid };
}
