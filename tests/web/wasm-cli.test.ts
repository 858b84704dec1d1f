// The CLI's export and metrics commands against the real WebAssembly module under Node: the
// exported BVH or GLB equals GaitModel.export's byte for byte for the same individual and
// options (one core path), and `eigengait metrics --json`
// shows the sigma multiplier's breakdown while the fuzzy-selected gaits stay near the data.
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { cli, load, ready, skipNote } from './wasm-native';

skipNote('wasm-cli');

describe.skipIf(!ready)('CLI export and metrics', async () => {
  const { model } = await load();

  it('eigengait export writes the BVH that GaitModel.export gives', () => {
    const dir = mkdtempSync(join(tmpdir(), 'eg-'));
    cli(['generate', '--target', '30', '--seed', '5', '--out', join(dir, 'set.json')]);
    const set = JSON.parse(readFileSync(join(dir, 'set.json'), 'utf8'));
    for (const index of [0, 29]) {
      cli([
        'export',
        '--set',
        join(dir, 'set.json'),
        '--index',
        String(index),
        '--out',
        join(dir, 'x.bvh'),
      ]);
      const ind = set.individuals[index];
      const out = model.export(
        Float64Array.from(ind.scores),
        ind.sample,
        'sample',
        `individual ${index}`,
        '{}',
      );
      expect(readFileSync(join(dir, 'x.bvh'), 'utf8')).toBe(out.text());
      out.free();
    }
    expect(() =>
      cli(['export', '--set', join(dir, 'set.json'), '--index', '30', '--out', join(dir, 'y.bvh')]),
    ).toThrow(/index: must be in 0..30/);

    // Any options, either format: natively and in WebAssembly, the same bytes.
    const ind = set.individuals[7];
    for (const [flags, options] of [
      [
        ['--format', 'glb', '--fps', '24', '--cycles', '2', '--in-place'],
        { format: 'glb', fps: 24, cycles: 2, inPlace: true },
      ],
      [
        ['--fps', '60', '--units', 'cm', '--straight', '--tpose'],
        { fps: 60, units: 'cm', straight: true, tpose: true },
      ],
      [['--format', 'glb', '--foot-lock'], { format: 'glb', footLock: true }],
      [['--fps', '24', '--keep', 'speed'], { fps: 24, keep: 'speed' }],
    ] as const) {
      const file = join(dir, 'z.out');
      cli(['export', '--set', join(dir, 'set.json'), '--index', '7', '--out', file, ...flags]);
      const out = model.export(
        Float64Array.from(ind.scores),
        ind.sample,
        'sample',
        'individual 7',
        JSON.stringify(options),
      );
      expect(new Uint8Array(readFileSync(file)), flags.join(' ')).toEqual(out.bytes());
      out.free();
    }
  });

  it('metrics: breakdown with k, fuzzy-selected gaits near the data', () => {
    const t = JSON.parse(cli(['metrics', '--json', '--count', '100', '--pool', '2000']));
    const sigma = [1, 2, 3, 4, 5].map((k) => t[`sigma k = ${k}`]);
    const data = t['data samples'],
      ga = t['ga (Y >= 0.01)'];
    expect(data.range_excess_deg).toBe(0);
    // Leaving the data's joint range grows with k, and past alpha = 2 the evaluation says so.
    for (let k = 1; k < 5; k++)
      expect(sigma[k].range_excess_deg).toBeGreaterThan(sigma[k - 1].range_excess_deg);
    expect(sigma[4].penetration_cm).toBeGreaterThan(sigma[0].penetration_cm);
    expect(sigma[2].mean_y).toBeLessThan(0.1);
    // The GA's gaits: closer to the data than the 3-sigma moves on joint range, than 5 sigma on penetration.
    expect(ga.range_excess_deg).toBeLessThan(sigma[2].range_excess_deg);
    expect(ga.out_of_range_frames).toBeLessThan(sigma[2].out_of_range_frames);
    expect(ga.penetration_cm).toBeLessThan(sigma[4].penetration_cm);
    expect(Math.abs(ga.skating_fraction - data.skating_fraction)).toBeLessThan(0.05);
  });
});
