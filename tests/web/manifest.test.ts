// Set downloads: the zip holds one BVH per member and a manifest with each motion's provenance.
import { describe, expect, it } from 'vitest';
import { strFromU8, unzipSync } from 'fflate';
import { zipSet, EXPORT_CYCLES } from '../../web/src/export';
import { buildManifest, safeName } from '../../web/src/manifest';
import { parseQuery } from '../../web/src/params';
import { member } from './helpers/members';

describe('set manifest', () => {
  const set = { name: 'Slow walkers / Monday', members: [member(0), member(1), member(2)] };

  it('records params, seed, scores, Y, winning sample, source and quality of every motion', () => {
    const man = buildManifest(set, EXPORT_CYCLES);
    expect(man.name).toBe(set.name);
    expect(man.bvh).toMatchObject({ units: 'metres', up: '+Y', cycles: EXPORT_CYCLES });
    expect(man.credit).toMatch(/mocap\.cs\.cmu\.edu/);
    expect(man.motions).toHaveLength(3);
    man.motions.forEach((mo, i) => {
      const m = set.members[i];
      expect(mo).toMatchObject({
        seed: m.params.seed,
        scores: m.scores,
        y: m.y,
        sample: m.sample,
        source: m.source,
        quality: m.quality,
        dims: 3,
      });
      // The query string rebuilds the same generation run.
      expect(parseQuery(mo.query).params).toEqual(m.params);
    });
    expect(new Set(man.motions.map((m) => m.file)).size).toBe(3);
  });

  it('zips one BVH per member beside manifest.json, deterministically', () => {
    const bvhOf = (m: (typeof set.members)[0]) => `HIERARCHY for ${m.id}\n`;
    const bytes = zipSet(set, bvhOf);
    expect(zipSet(set, bvhOf)).toEqual(bytes);
    const files = unzipSync(bytes);
    const dir = safeName(set.name);
    const names = Object.keys(files).sort();
    expect(names).toHaveLength(4);
    expect(names.every((n) => n.startsWith(`${dir}/`))).toBe(true);
    const man = JSON.parse(strFromU8(files[`${dir}/manifest.json`]));
    for (const [i, mo] of man.motions.entries()) {
      expect(strFromU8(files[`${dir}/${mo.file}`])).toBe(`HIERARCHY for ${set.members[i].id}\n`);
    }
  });

  it('makes safe file names', () => {
    expect(safeName('Slow walkers / Monday')).toBe('Slow-walkers-Monday');
    expect(safeName('///')).toBe('set');
  });
});
