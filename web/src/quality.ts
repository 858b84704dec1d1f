//! The crowd's quality figures: which individuals to measure, and the mean of each numeric figure
//! of the core's metricsJson (nested objects flattened to "a.b" names; units as the core gives them).

/** `n` indices spread evenly through `count` individuals (all of them when count <= n). */
export function spreadIndices(count: number, n: number): number[] {
  if (count <= n) return Array.from({ length: count }, (_, i) => i);
  return Array.from({ length: n }, (_, i) => Math.floor(((i + 0.5) * count) / n));
}

function flatten(v: unknown, prefix: string, out: Map<string, number>): void {
  if (typeof v === 'number' && Number.isFinite(v)) out.set(prefix, v);
  else if (typeof v === 'object' && v !== null && !Array.isArray(v)) {
    for (const [k, x] of Object.entries(v)) flatten(x, prefix === '' ? k : `${prefix}.${k}`, out);
  }
}

/** Mean of every numeric field that all the given figure sets have. */
export function meanFigures(list: unknown[]): Record<string, number> {
  const maps = list.map((v) => {
    const m = new Map<string, number>();
    flatten(v, '', m);
    return m;
  });
  const out: Record<string, number> = {};
  if (maps.length === 0) return out;
  for (const key of maps[0].keys()) {
    if (maps.every((m) => m.has(key)))
      out[key] = maps.reduce((s, m) => s + (m.get(key) as number), 0) / maps.length;
  }
  return out;
}
