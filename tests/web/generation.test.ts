// The worker's run loop against a scripted stand-in Generator: progress carries each accepted
// point once, cancel stops it between batches, quality is measured on a spread sample.
import { describe, expect, it } from 'vitest';
import { EVALUATIONS_PER_STEP, runGeneration, type GeneratorLike } from '../../web/src/generation';
import type { FromWorker } from '../../web/src/protocol';
import { meanFigures, spreadIndices } from '../../web/src/quality';

/** Accepts `perStep` individuals of `dims` scores per step until `target`; score (i, c) = i + c / 10.
 *  Each step is one generation, unless `generational` is false (a sampler without them). */
function fakeGenerator(
  target: number,
  dims: number,
  perStep: number,
  generational = true,
  asked: number[] = [],
): GeneratorLike {
  let accepted = 0;
  let steps = 0;
  const rows = (n: number) =>
    Float64Array.from({ length: n * dims }, (_, k) => Math.floor(k / dims) + (k % dims) / 10);
  return {
    step(max) {
      asked.push(max);
      steps++;
      accepted = Math.min(target, accepted + perStep);
      return accepted >= target;
    },
    get accepted() {
      return accepted;
    },
    get generations() {
      return generational ? steps : 0;
    },
    get evaluations() {
      return steps * 1000;
    },
    scores: () => rows(accepted),
    y: () => Float64Array.from({ length: accepted }, (_, i) => 0.5 + (i % 5) / 10),
    sample: () => Int32Array.from({ length: accepted }, (_, i) => (i % 3) - 1),
    reportJson: () => JSON.stringify({ accepted, generations: steps }),
  };
}

const model = {
  calls: [] as Array<[number[], number, string]>,
  metricsJson(scores: Float64Array, sample: number, mode: string) {
    this.calls.push([[...scores], sample, mode]);
    return JSON.stringify({ foot_skating: { mean_m: scores[0] }, penetration_m: 1, label: 'x' });
  },
};

async function run(target: number, cancelAfter = Infinity, gen = fakeGenerator(target, 3, 7)) {
  const msgs: FromWorker[] = [];
  let pauses = 0;
  model.calls = [];
  await runGeneration(
    model,
    gen,
    { type: 'run', id: 4, params: { dims: 3, target }, qualitySample: 5 },
    {
      post: (m) => msgs.push(m),
      cancelled: () => pauses >= cancelAfter,
      pause: async () => {
        pauses++;
      },
    },
  );
  return msgs;
}

describe('runGeneration', () => {
  it('reports every accepted PC1-PC2 point exactly once and ends with the full result', async () => {
    const msgs = await run(40);
    const points = msgs.flatMap((m) => (m.type === 'progress' ? [...m.newPoints] : []));
    expect(points).toHaveLength(80);
    for (let i = 0; i < 40; i++) expect([points[2 * i], points[2 * i + 1]]).toEqual([i, i + 0.1]);
    const done = msgs.at(-1);
    if (done?.type !== 'done') throw new Error('no result');
    expect(done.scores).toHaveLength(120);
    expect(done.y).toHaveLength(40);
    expect(done.report).toEqual({ accepted: 40, generations: 6 });
  });

  it('steps generation 0 alone first, and says how many individuals it accepted', async () => {
    const asked: number[] = [];
    const msgs = await run(40, Infinity, fakeGenerator(40, 3, 7, true, asked));
    expect(asked[0]).toBe(1);
    expect(asked.slice(1).every((n) => n === EVALUATIONS_PER_STEP)).toBe(true);
    const progress = msgs.flatMap((m) => (m.type === 'progress' ? [m] : []));
    expect(progress.length).toBeGreaterThan(0);
    for (const p of progress) expect(p.firstGeneration).toBe(7);
    const flat = await run(40, Infinity, fakeGenerator(40, 3, 7, false));
    for (const m of flat) if (m.type === 'progress') expect(m.firstGeneration).toBeNull();
  });

  it('measures quality on a spread sample, each from its own winning sample', async () => {
    const msgs = await run(40);
    const done = msgs.at(-1);
    if (done?.type !== 'done') throw new Error('no result');
    const idx = spreadIndices(40, 5);
    expect(done.qualityPer.map((q) => q.index)).toEqual(idx);
    expect(model.calls.map((c) => c[0][0])).toEqual(idx);
    // The core picks the base from the winner (-1: the mean); wasm.test.ts checks that.
    expect(model.calls.map((c) => [c[1], c[2]])).toEqual(idx.map((i) => [(i % 3) - 1, 'winner']));
    expect(done.quality).toEqual({
      'foot_skating.mean_m': idx.reduce((a, b) => a + b, 0) / 5,
      penetration_m: 1,
    });
    expect(done.qualityCount).toBe(5);
  });

  it('stops on cancel between batches without a result', async () => {
    const msgs = await run(1000, 2);
    expect(msgs.at(-1)).toEqual({ type: 'cancelled', id: 4 });
    expect(msgs.some((m) => m.type === 'done')).toBe(false);
  });
});

describe('runGeneration when the quality figures fail', () => {
  it('still hands back the crowd, with the reason', async () => {
    const msgs: FromWorker[] = [];
    const broken = {
      metricsJson(): string {
        throw new Error('eigengait: no metrics');
      },
    };
    await runGeneration(
      broken,
      fakeGenerator(10, 3, 7),
      { type: 'run', id: 1, params: { dims: 3, target: 10 }, qualitySample: 4 },
      {
        post: (m) => msgs.push(m),
        cancelled: () => false,
        pause: async () => {},
      },
    );
    const done = msgs.at(-1);
    if (done?.type !== 'done') throw new Error('no result');
    expect(done.y).toHaveLength(10);
    expect(done.qualityError).toBe('eigengait: no metrics');
    expect(done.qualityPer).toEqual([]);
  });
});

describe('quality helpers', () => {
  it('spreads indices evenly and keeps all when few', () => {
    expect(spreadIndices(3, 32)).toEqual([0, 1, 2]);
    const s = spreadIndices(1000, 32);
    expect(s).toHaveLength(32);
    expect(new Set(s).size).toBe(32);
    expect(s[0]).toBeGreaterThanOrEqual(0);
    expect(s[31]).toBeLessThan(1000);
  });
  it('averages only the figures every set has', () => {
    expect(
      meanFigures([
        { a: 1, b: { c: 2 } },
        { a: 3, b: { c: 4 }, d: 9 },
      ]),
    ).toEqual({ a: 2, 'b.c': 3 });
    expect(meanFigures([])).toEqual({});
  });
});
