// URL state: parsing, clamping and refusing with messages that name the parameter and range.
import { describe, expect, it } from 'vitest';
import {
  DEFAULTS,
  PARAM_NAMES,
  SPECS,
  crossCheck,
  generatorParams,
  parseQuery,
  toQuery,
  withChange,
  type Params,
} from '../../web/src/params';
import { PUSH_SIGMA } from '../../web/src/teaching/breaking';

describe('parseQuery', () => {
  it('gives the defaults for an empty query, without messages', () => {
    const r = parseQuery('');
    expect(r.params).toEqual(DEFAULTS);
    expect(r.messages).toEqual([]);
  });

  it('reads every kind of parameter', () => {
    const r = parseQuery(
      '?alpha=1.5&seed=42&crowd=20&method=sigma&k=4&comps=0-2,5&gait=blend&mix=0.25&color=y',
    );
    expect(r.messages).toEqual([]);
    expect(r.params).toMatchObject({
      alpha: 1.5,
      seed: 42,
      crowd: 20,
      method: 'sigma',
      k: 4,
      comps: [0, 1, 2, 5],
      gait: 'blend',
      mix: 0.25,
      color: 'y',
    });
  });

  it('clamps out-of-range numbers and says so, naming the parameter and its range', () => {
    const r = parseQuery('alpha=99&k=-1&crowd=2.6');
    expect(r.params.alpha).toBe(SPECS.alpha.kind === 'number' ? SPECS.alpha.max : NaN);
    expect(r.params.k).toBe(0);
    expect(r.params.crowd).toBe(3);
    expect(r.messages.find((m) => m.startsWith('alpha=99'))).toMatch(/0\.1\.\.6/);
    expect(r.messages.find((m) => m.startsWith('k=-1'))).toMatch(/0\.\.5/);
    expect(r.messages.some((m) => m.startsWith('crowd=2.6'))).toBe(true);
  });

  it('refuses non-numbers, unknown choices, bad lists and unknown names, keeping the defaults', () => {
    const r = parseQuery('alpha=abc&seed=&method=magic&comps=1,x&bogus=1');
    expect(r.params.alpha).toBe(DEFAULTS.alpha);
    expect(r.params.seed).toBe(DEFAULTS.seed);
    expect(r.params.method).toBe(DEFAULTS.method);
    expect(r.params.comps).toEqual(DEFAULTS.comps);
    const text = r.messages.join('\n');
    expect(text).toMatch(/alpha="abc" is not a number \(allowed 0\.1\.\.6\)/);
    expect(text).toMatch(/seed="" is not a number/);
    expect(text).toMatch(/method="magic" is not allowed \(one of ga, direct, sigma\)/);
    expect(text).toMatch(/comps="1,x"/);
    expect(text).toMatch(/unknown parameter "bogus"/);
  });

  it('names a fraction for a whole number, a reversed range and a repeated parameter', () => {
    const seed = parseQuery('seed=1.5');
    expect(seed.params.seed).toBe(2);
    expect(seed.messages[0]).toBe(
      'seed=1.5 is not a whole number (allowed a whole number 0..4294967295); using 2',
    );
    const comps = parseQuery('comps=5-2');
    expect(comps.params.comps).toEqual(DEFAULTS.comps);
    expect(comps.messages[0]).toMatch(
      /comps="5-2" has "5-2", a range written backwards \(write 2-5\)/,
    );
    const twice = parseQuery('alpha=1&alpha=3');
    expect(twice.params.alpha).toBe(DEFAULTS.alpha);
    expect(twice.messages[0]).toMatch(/alpha is given 2 times \(alpha=1, alpha=3\); give it once/);
  });

  it('keeps threshold inside the core range and reads the view parameters', () => {
    const t = parseQuery('threshold=1');
    expect(t.params.threshold).toBe(0.999);
    expect(t.messages[0]).toMatch(/threshold=1 is outside 0\.001\.\.0\.999/);
    const v = parseQuery('view=solo&pick=3&speed=0&present=1');
    expect(v.messages).toEqual([]);
    expect(v.params).toMatchObject({ view: 'solo', pick: 3, speed: 0, present: 1 });
    expect(toQuery(v.params)).toBe('?view=solo&pick=3&speed=0&present=1');
    const slow = parseQuery('speed=0.05');
    expect(slow.params.speed).toBe(0.1);
    expect(slow.messages[0]).toMatch(/speed=0.05 is below the slowest 0.1/);
    // None of them starts a run.
    expect(generatorParams(v.params)).toEqual(generatorParams(DEFAULTS));
  });

  it('refuses reversed and out-of-range component ranges', () => {
    expect(parseQuery('comps=3-1').messages[0]).toMatch(/comps="3-1"/);
    expect(parseQuery('comps=0,99').messages[0]).toMatch(/outside 0\.\.63/);
  });

  it('reads, clamps and refuses the GA parameters, naming each range', () => {
    const ok = parseQuery('population=64&init=samples&mutation=uniform&reach=0.5');
    expect(ok.messages).toEqual([]);
    expect(ok.params).toMatchObject({
      population: 64,
      init: 'samples',
      mutation: 'uniform',
      reach: 0.5,
    });
    const bad = parseQuery('population=3&reach=0&init=literal&mutation=&');
    expect(bad.params).toMatchObject({
      population: 8,
      reach: 0.01,
      init: DEFAULTS.init,
      mutation: DEFAULTS.mutation,
    });
    const text = bad.messages.join('\n');
    expect(text).toMatch(/population=3 is outside a whole number 8\.\.16384; using 8/);
    expect(text).toMatch(/reach=0 is outside 0\.01\.\.1; using 0\.01/);
    expect(text).toMatch(/init="literal" is not allowed \(one of grouped, samples\)/);
    expect(text).toMatch(/mutation="" is not allowed \(one of local, uniform\)/);
    expect(parseQuery('reach=1.5').params.reach).toBe(1);
    expect(parseQuery('reach=abc').messages[0]).toMatch(
      /reach="abc" is not a number \(allowed 0\.01\.\.1\)/,
    );
  });

  it('drops sigma components that are not below dims', () => {
    const r = parseQuery('dims=3&comps=1,2,7');
    expect(r.params.comps).toEqual([1, 2]);
    expect(r.messages.join()).toMatch(/comps 7 are not below dims=3/);
  });
});

describe('toQuery', () => {
  it('leaves defaults out', () => {
    expect(toQuery(DEFAULTS)).toBe('');
  });

  it('round-trips random valid parameter sets exactly', () => {
    let s = 12345;
    const rnd = () => {
      s = (s * 1103515245 + 12345) % 2147483648;
      return s / 2147483648;
    };
    for (let trial = 0; trial < 200; trial++) {
      const p: Params = { ...DEFAULTS, comps: [] };
      for (const name of PARAM_NAMES) {
        const spec = SPECS[name];
        const rec = p as unknown as Record<string, unknown>;
        if (spec.kind === 'number') {
          const x = spec.min + rnd() * (spec.max - spec.min);
          rec[name] = spec.integer ? Math.round(x) : x;
        } else if (spec.kind === 'choice') {
          rec[name] = spec.values[Math.floor(rnd() * spec.values.length)];
        }
      }
      // speed has a hole: 0 pauses, and the slowest playing speed is 0.1.
      if (p.speed < 0.1) p.speed = 0;
      p.comps = [0, Math.floor(rnd() * p.dims)]
        .filter((c, i, a) => a.indexOf(c) === i)
        .sort((a, b) => a - b);
      expect(crossCheck(p)).toEqual([]);
      const back = parseQuery(toQuery(p));
      expect(back.messages).toEqual([]);
      expect(back.params).toEqual(p);
    }
  });
});

describe('withChange', () => {
  it('says which of "Push 4 sigma"\'s components a smaller dims drops', () => {
    const { params, messages } = withChange({ ...DEFAULTS, dims: 4 }, PUSH_SIGMA, 86);
    expect(params.comps).toEqual([0, 1, 2, 3]);
    expect(params).toMatchObject({ method: 'sigma', k: 4, dims: 4 });
    expect(messages).toEqual(['comps 4,5 are not below dims=4; dropped']);
    // Nothing to say when everything fits; the parameters it started from are left alone.
    const start = { ...DEFAULTS, dims: 20 };
    expect(withChange(start, PUSH_SIGMA, 86).messages).toEqual([]);
    expect(start.comps).toEqual(DEFAULTS.comps);
  });
});

describe('generatorParams', () => {
  it('maps the gait choice to the blend field of the contract', () => {
    expect(generatorParams({ ...DEFAULTS, gait: 'any' }).blend).toBeNull();
    expect(generatorParams({ ...DEFAULTS, gait: 'walk' }).blend).toBe(0);
    expect(generatorParams({ ...DEFAULTS, gait: 'run' }).blend).toBe(1);
    expect(generatorParams({ ...DEFAULTS, gait: 'blend', mix: 0.3 }).blend).toBe(0.3);
    expect(generatorParams({ ...DEFAULTS, method: 'sigma', k: 4, comps: [1] })).toMatchObject({
      method: 'sigma',
      sigma_k: 4,
      sigma_components: [1],
    });
  });

  it('passes the GA parameters under the contract names', () => {
    const p = {
      ...DEFAULTS,
      population: 32,
      init: 'samples',
      mutation: 'uniform',
      reach: 0.7,
    } as Params;
    expect(generatorParams(p)).toMatchObject({
      population: 32,
      init: 'samples',
      mutation: 'uniform',
      reach: 0.7,
    });
  });
});
