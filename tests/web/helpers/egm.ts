// Writes a small model file in the contract's layout (docs/CONTRACTS.md) from given arrays, for
// testing the reader without the real model.

export function writeEgm(header: object, arrays: Float32Array[]): Uint8Array {
  const json = new TextEncoder().encode(JSON.stringify(header));
  const start = Math.ceil((8 + json.length) / 4) * 4;
  const floats = arrays.reduce((s, a) => s + a.length, 0);
  const out = new Uint8Array(start + floats * 4);
  out.set(new TextEncoder().encode('EGM1'), 0);
  const view = new DataView(out.buffer);
  view.setUint32(4, json.length, true);
  out.set(json, 8);
  let at = start;
  for (const a of arrays) for (const v of a) { view.setFloat32(at, v, true); at += 4; }
  return out;
}
