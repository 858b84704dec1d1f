// The Fourier and wavelet models in the real WebAssembly module under Node: they load, say
// what they are, export the same BVH as the native CLI for the same individual (so the
// coefficients are mapped back identically in both), and give a channel's harmonics.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { load, ready, skipNote } from './wasm-native';

skipNote('wasm-models');

const at = (p: string) => new URL(`../../${p}`, import.meta.url).pathname;
const CLI = at('rust/target/release/eigengait');

describe.skipIf(!ready)('Fourier and wavelet models in WebAssembly', async () => {
  const { wasm } = await load();
  for (const [file, kind, kept] of [
    ['gait-fourier.egm', 'fourier', 8],
    ['gait-wavelet.egm', 'wavelet', null],
  ] as const) {
    it(`${file}: loads, exports the CLI's BVH, gives harmonics`, () => {
      const path = at(`public/models/${file}`);
      const model = new wasm.GaitModel(new Uint8Array(readFileSync(path)));
      const summary = JSON.parse(model.summaryJson());
      expect(summary.features.kind).toBe(kind);
      expect(summary.feature_len).toBe(4611);
      expect(summary.stored_feature_len).toBeLessThan(4611);
      const dir = mkdtempSync(join(tmpdir(), 'eg-'));
      const run = (args: string[]) =>
        execFileSync(CLI, [...args, '--model', path], { encoding: 'utf8' });
      run(['generate', '--target', '20', '--seed', '3', '--out', join(dir, 'set.json')]);
      const set = JSON.parse(readFileSync(join(dir, 'set.json'), 'utf8'));
      run(['export', '--set', join(dir, 'set.json'), '--index', '7', '--out', join(dir, 'x.bvh')]);
      const ind = set.individuals[7];
      const out = model.export(
        Float64Array.from(ind.scores),
        ind.sample,
        'sample',
        'individual 7',
        '{}',
      );
      expect(readFileSync(join(dir, 'x.bvh'), 'utf8')).toBe(out.text());
      out.free();
      const s = JSON.parse(model.spectrumJson(new Float64Array(0), -1, 'mean', 10, 4));
      expect(s.kept).toBe(kept);
      expect(s.values).toHaveLength(64);
      expect(s.harmonics).toHaveLength(4);
      expect(s.amplitudes).toHaveLength(33);
      // A Fourier model's cycles hold nothing above its H.
      if (kept !== null)
        expect(Math.max(...s.amplitudes.slice(kept + 1))).toBeLessThan(1e-5 * s.amplitudes[1]);
      expect(() => model.spectrumJson(new Float64Array(0), -1, 'mean', 72, 4)).toThrow(
        /eigengait: .*channel: must be a whole number in 0\.\.=71 \(got 72\)/,
      );
    });
  }
});
