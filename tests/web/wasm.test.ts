// The real WebAssembly module under Node, checked against the native CLI: the same individuals
// for the same seed (bit for bit), the same evaluations, the documented buffer layouts, and
// errors thrown as JavaScript Errors with the `eigengait: ` prefix.
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { DEFAULTS, SPECS, generatorParams, type Params } from '../../web/src/params';
import { cli, load, ready, skipNote } from './wasm-native';

skipNote('wasm');

describe.skipIf(!ready)('WebAssembly facade against the native CLI', async () => {
  const { wasm, model } = await load();
  const m: number = model?.sampleCount ?? 0,
    k: number = model?.componentCount ?? 0;
  const FP = 64 * (6 + 3 * 22);

  function run(params: object) {
    const g = new wasm.Generator(model, JSON.stringify(params));
    let steps = 0;
    while (!g.step(500)) steps++;
    return { g, steps };
  }

  // The literal GA (init samples, uniform mutation) copies sample genes, so copy_share is not 0 there.
  const cases: Array<[string, Record<string, string>]> = [
    ['ga', {}],
    ['ga', { reach: '0.5' }],
    ['ga', { init: 'samples', mutation: 'uniform' }],
    ['direct', {}],
  ];
  for (const [method, extra] of cases) {
    it(`${method} ${JSON.stringify(extra)}: the same individuals as eigengait generate on the same seed`, () => {
      const dir = mkdtempSync(join(tmpdir(), 'eg-'));
      const out = join(dir, 'set.json');
      const flags = Object.entries(extra).flatMap(([key, v]) => [`--${key}`, v]);
      const report = JSON.parse(
        cli([
          'generate',
          '--method',
          method,
          '--target',
          '3000',
          '--seed',
          '42',
          ...flags,
          '--out',
          out,
        ]),
      );
      const set = JSON.parse(readFileSync(out, 'utf8'));
      const wasmExtra = Object.fromEntries(
        Object.entries(extra).map(([key, v]) => [key, key === 'reach' ? Number(v) : v]),
      );
      const { g, steps } = run({ method, target: 3000, seed: 42, ...wasmExtra });
      expect(steps).toBeGreaterThan(1); // stepped in batches, as a worker does
      expect(g.accepted).toBe(3000);
      const scores: Float64Array = g.scores(),
        y: Float64Array = g.y(),
        sample: Int32Array = g.sample();
      expect(scores.length).toBe(3000 * 20);
      set.individuals.forEach(
        (ind: { scores: number[]; y: number; sample: number | null }, i: number) => {
          for (let c = 0; c < 20; c++) expect(scores[i * 20 + c]).toBe(ind.scores[c]);
          expect(y[i]).toBe(ind.y);
          expect(sample[i]).toBe(ind.sample ?? -1);
        },
      );
      const mine = JSON.parse(g.reportJson());
      if (extra.init === 'samples') expect(report.copy_share).toBeGreaterThan(0);
      for (const key of [
        'target',
        'accepted',
        'generations',
        'evaluations',
        'supports_covered',
        'copy_share',
      ])
        expect(mine[key]).toBe(report[key]);
      for (const key of ['mean_pairwise_distance', 'mean_distance_to_winner']) {
        expect(typeof mine[key]).toBe('number');
        expect(mine[key]).toBeCloseTo(report[key], 12);
      }
      expect(mine.seconds).toBeGreaterThan(0);
      g.free();
    });
  }

  it("the app's GA ranges and choices are all accepted by the core, under the contract's keys", () => {
    const edges: Array<Partial<Params>> = [];
    for (const name of ['population', 'reach'] as const) {
      const spec = SPECS[name] as { min: number; max: number };
      edges.push({ [name]: spec.min }, { [name]: spec.max });
    }
    for (const name of ['init', 'mutation'] as const) {
      for (const v of (SPECS[name] as { values: readonly string[] }).values)
        edges.push({ [name]: v } as Partial<Params>);
    }
    for (const change of edges) {
      const { g } = run(generatorParams({ ...DEFAULTS, target: 50, ...change }));
      expect(g.accepted).toBe(50);
      g.free();
    }
  });

  it('a step of one evaluation runs exactly generation 0 of the GA (the worker counts it apart)', () => {
    const g = new wasm.Generator(model, JSON.stringify({ target: 500, population: 8 }));
    expect(g.step(1)).toBe(false);
    expect(g.generations).toBe(1);
    expect(g.evaluations).toBe(8);
    expect(g.accepted).toBeLessThanOrEqual(8);
    expect(g.accepted).toBeGreaterThan(0);
    g.free();
  });

  it('evaluate agrees with eigengait evaluate', () => {
    const { g } = run({ method: 'direct', target: 50, seed: 3, threshold: 0.5 });
    const scores: Float64Array = g.scores();
    const far = Float64Array.from({ length: 20 }, () => 1e4);
    const all = new Float64Array([...scores, ...far]);
    const lines = [];
    for (let i = 0; i < all.length / 20; i++)
      lines.push(JSON.stringify([...all.subarray(i * 20, i * 20 + 20)]));
    const native = cli(['evaluate', '--alpha', '2', '--dims', '20'], lines.join('\n'))
      .trim()
      .split('\n')
      .map((l) => JSON.parse(l));
    const ys = model.evaluate(all, 2, 20);
    expect(ys.length).toBe(2 * lines.length);
    native.forEach((e: { y: number; sample: number | null }, i: number) => {
      expect(ys[2 * i]).toBe(e.y);
      expect(ys[2 * i + 1]).toBe(e.sample ?? -1);
    });
    expect(ys[2 * 50]).toBe(0);
    expect(ys[2 * 50 + 1]).toBe(-1);
    g.free();
  });

  it('poseBasis and scalarBasis follow the documented layout', () => {
    const dims = 20;
    const pose: Float32Array = model.poseBasis(dims),
      scal: Float32Array = model.scalarBasis(dims);
    expect(pose.length).toBe((m + 1 + dims) * FP);
    expect(scal.length).toBe((m + 1 + dims) * 3);
    // Sample j rebuilt from its base row plus its first `dims` scores times the component rows
    // equals features(a_j[:dims], j, "sample").
    const summary = JSON.parse(model.summaryJson());
    for (const j of [0, m - 1]) {
      const a = Float64Array.from(summary.scores[j].slice(0, dims));
      const want: Float32Array = model.features(a, j, 'sample');
      expect(model.features(a, j, 'winner')).toEqual(want);
      for (const f of [0, 1234, FP - 1]) {
        let v = pose[j * FP + f];
        for (let i = 0; i < dims; i++) v += a[i] * pose[(m + 1 + i) * FP + f];
        expect(Math.abs(v - want[f])).toBeLessThan(1e-4 * (1 + Math.abs(want[f])));
      }
      for (let s = 0; s < 3; s++) {
        let v = scal[j * 3 + s];
        for (let i = 0; i < dims; i++) v += a[i] * scal[(m + 1 + i) * 3 + s];
        expect(Math.abs(v - want[FP + s])).toBeLessThan(1e-4 * (1 + Math.abs(want[FP + s])));
      }
    }
    const mean: Float32Array = model.features(new Float64Array(dims), -1, 'mean');
    expect(model.features(new Float64Array(dims), -1, 'winner')).toEqual(mean);
    for (const f of [0, 77, FP - 1]) expect(pose[m * FP + f]).toBeCloseTo(mean[f], 5);
  });

  it('throws Errors with the eigengait: prefix naming the parameter', () => {
    const cases: Array<[() => unknown, RegExp]> = [
      [() => model.evaluate(new Float64Array(20), 0, 20), /^eigengait: .*alpha.*> 0/],
      [
        () => model.evaluate(new Float64Array(20), 2, m),
        new RegExp(`^eigengait: .*dims.*1..=${Math.min(m - 1, k)}`),
      ],
      [() => model.evaluate(new Float64Array(21), 2, 20), /^eigengait: .*multiple of dims/],
      [() => new wasm.Generator(model, '{"target": 0}'), /^eigengait: .*target/],
      [() => new wasm.Generator(model, '{"method": "annealing"}'), /^eigengait: .*params/],
      [() => new wasm.Generator(model, '{"threshold": 2}'), /^eigengait: .*threshold.*\(0, 1\)/],
      [() => model.poseBasis(k + 1), /^eigengait: .*dims/],
      [() => model.features(new Float64Array(20), m, 'sample'), /^eigengait: .*sample/],
      [() => model.features(new Float64Array(20), -2, 'winner'), /^eigengait: .*sample.*-1 or/],
      [() => new wasm.GaitModel(new Uint8Array([1, 2, 3])), /^eigengait: /],
      // An unreachable threshold stops at its evaluation budget instead of running for ever.
      [
        () => run({ target: 40, threshold: 0.99, blend: 0.5, max_evaluations: 20000 }),
        /^eigengait: .*gave up.*threshold 0.99/,
      ],
    ];
    for (const [f, re] of cases) {
      expect(f).toThrow(Error);
      expect(f).toThrow(re);
    }
  });
});
