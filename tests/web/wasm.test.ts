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
  // The CLI runs on every core with the fastest native kernel unless told otherwise; the third
  // entry pins other thread counts and kernels (WebAssembly has one thread and its own kernel).
  const cases: Array<[string, Record<string, string>, string[]]> = [
    ['ga', {}, []],
    ['ga', {}, ['--threads', '1', '--kernel', 'scalar']],
    ['ga', { reach: '0.5' }, ['--threads', '3']],
    ['ga', { init: 'samples', mutation: 'uniform' }, []],
    ['direct', {}, []],
    ['direct', {}, ['--threads', '1', '--kernel', 'tiled']],
  ];
  for (const [method, extra, native] of cases) {
    it(`${method} ${JSON.stringify(extra)} ${native.join(' ')}: the same individuals as eigengait generate on the same seed`, () => {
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
          ...native,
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

  it('scoresSince gives only the rows accepted after the first `from`, and refuses a `from` past the end', () => {
    const g = new wasm.Generator(model, JSON.stringify({ target: 2500, seed: 3 }));
    expect(g.step(1)).toBe(false);
    const early = g.accepted;
    while (!g.step(500));
    const all: Float64Array = g.scores();
    expect(Array.from(g.scoresSince(early))).toEqual(Array.from(all.slice(early * 20)));
    expect(g.scoresSince(2500).length).toBe(0);
    expect(() => g.scoresSince(2501)).toThrow(
      /^eigengait: parameter from: must be in 0..=2500 \(got 2501\)$/,
    );
    g.free();
  });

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
      [
        () => model.features(new Float64Array(20), -2, 'winner'),
        /^eigengait: .*sample.*in -1\.\.\d+ \(got -2\)/,
      ],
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

  it('checks numbers whole and in range before converting them (no wrap modulo 2^32), and refuses overflow', () => {
    const z = new Float64Array(20);
    const wrap = 2 ** 32;
    const g = new wasm.Generator(model, '{"target": 10}');
    const cases: Array<[() => unknown, RegExp]> = [
      [
        () => model.features(z, wrap + 5, 'sample'),
        /^eigengait: parameter sample: must be a whole number in -1\.\.\d+ \(got 4294967301\)/,
      ],
      [
        () => model.evaluate(z, 2, wrap + 20),
        /^eigengait: parameter dims: must be a whole number in 1\.\.=\d+ \(got 4294967316\)/,
      ],
      [() => model.poseBasis(wrap), /^eigengait: parameter dims: must be a whole number/],
      [
        () => model.inferenceJson(z, 2, wrap + 20),
        /^eigengait: parameter dims: must be a whole number/,
      ],
      [
        () => model.features(z, wrap - 1, 'winner'),
        /^eigengait: parameter sample: must be a whole number/,
      ],
      [() => model.scalarBasis(2.5), /^eigengait: parameter dims: must be a whole number/],
      [
        () => model.export(z, -1, 'mean', 'x', JSON.stringify({ cycles: wrap + 1 })),
        /^eigengait: parameter cycles: must be a whole number of cycles in 1\.\.=100/,
      ],
      [
        () => model.metricsJson(z, Number.NaN, 'mean'),
        /^eigengait: parameter sample: must be a whole number .*\(got NaN\)/,
      ],
      [
        () => g.step(wrap),
        /^eigengait: parameter maxEvaluations: must be a whole number in 1\.\.=4294967295/,
      ],
      [() => g.step(0), /^eigengait: parameter maxEvaluations/],
      [
        () => model.features(new Float64Array([1e308]), -1, 'mean'),
        /^eigengait: parameter scores: feature \d+ overflows/,
      ],
      [
        () => new wasm.Generator(model, '[]'),
        /^eigengait: parameter params: must be a JSON object .* \(got an array\)/,
      ],
      [
        () => new wasm.Generator(model, '{"max_evaluations": 0}'),
        /^eigengait: parameter max_evaluations: must be at least 1/,
      ],
    ];
    for (const [f, re] of cases) expect(f).toThrow(re);
    // Whole numbers in range still work, whatever their JavaScript spelling.
    expect(model.poseBasis(2.0).length).toBe((m + 1 + 2) * FP);
    expect(model.features(z, m - 1, 'sample').length).toBe(64 * 72 + 3);
    expect(g.step(1e6)).toBe(true);
  });

  it('refuses a model file with a flipped bit (its checksum) and an old EGM1 file', () => {
    const bytes = new Uint8Array(
      readFileSync(new URL('../../public/models/gait.egm', import.meta.url)),
    );
    for (const at of [5, 1000, bytes.length >> 1, bytes.length - 1]) {
      const flipped = bytes.slice();
      flipped[at] ^= 0x10;
      expect(() => new wasm.GaitModel(flipped)).toThrow(
        /^eigengait: model: (checksum mismatch|header length)/,
      );
    }
    const old = bytes.slice();
    old.set([69, 71, 77, 49]); // "EGM1"
    expect(() => new wasm.GaitModel(old)).toThrow(
      /^eigengait: model: an EGM1 model from an earlier build/,
    );
  });

  // A valid many-cycle BVH takes seconds, so whole cycle counts in range are asked as 1.
  it('random numeric arguments either work or throw an eigengait: Error naming the parameter', () => {
    let seed = 9;
    const next = () => {
      seed = (seed * 1103515245 + 12345) % 2 ** 31;
      return seed / 2 ** 31;
    };
    const numbers = [
      0,
      1,
      2,
      19,
      20,
      -1,
      -0.5,
      2.5,
      m,
      k,
      k + 1,
      2 ** 32,
      2 ** 32 + 3,
      2 ** 53,
      1e308,
      -1e308,
      Number.NaN,
      Number.POSITIVE_INFINITY,
    ];
    const pick = () =>
      next() < 0.5 ? numbers[Math.floor(next() * numbers.length)] : Math.floor(next() * 200) - 50;
    for (let i = 0; i < 25; i++) {
      const v = pick();
      const scores = Float64Array.from({ length: 20 }, () =>
        next() < 0.2 ? pick() : next() * 4 - 2,
      );
      const calls: Array<[string, () => unknown]> = [
        ['dims', () => model.scalarBasis(v)],
        ['dims|scores|alpha', () => model.evaluate(scores, 2, v)],
        ['sample|scores', () => model.features(scores, v, next() < 0.5 ? 'sample' : 'mean')],
        [
          'cycles|sample|scores|duration',
          () =>
            model
              .export(
                scores.subarray(0, 5),
                -1,
                'mean',
                'x',
                JSON.stringify({ cycles: Number.isInteger(v) && v > 2 && v <= 100 ? 1 : v }),
              )
              .text(),
        ],
      ];
      for (const [names, call] of calls) {
        try {
          const out = call() as ArrayLike<number> | string;
          if (typeof out !== 'string')
            for (let j = 0; j < out.length; j += 97) expect(Number.isFinite(out[j])).toBe(true);
        } catch (e) {
          expect(e).toBeInstanceOf(Error);
          expect((e as Error).message).toMatch(new RegExp(`^eigengait: .*(${names})`));
          expect((e as Error).message.length).toBeLessThan(300);
        }
      }
    }
  });
});
