// Set downloads: the zip holds one BVH or GLB per member and a manifest recording the export
// options and each file's fps, frame count and speed beside each motion's provenance.
import { describe, expect, it } from 'vitest';
import { strFromU8, strToU8, unzipSync } from 'fflate';
import { type ExportFile, type ExportOf, zipSet } from '../../web/src/export';
import { DEFAULT_EXPORT, type ExportOptions } from '../../web/src/exportoptions';
import { buildManifest, characterFileName, memberFileName, safeName } from '../../web/src/manifest';
import { parseQuery } from '../../web/src/params';
import type { Member } from '../../web/src/sets';
import { member } from './helpers/members';

/** A stand-in for the core's export: a file that names its member, with made-up timing. */
const fakeExport: ExportOf = (m: Member, name: string, options: ExportOptions): ExportFile => ({
  bytes: strToU8(`${options.format} for ${m.id} as ${name}\n`),
  extension: options.format,
  fps: options.fps,
  frames: options.cycles * 32 + (options.tpose ? 1 : 0),
  framesPerCycle: 32,
  cycleDuration: 32 / options.fps,
  speed: m.speed,
  warnings: m.sample === 1 ? [`${name}: no contacts found, exported without foot lock`] : [],
  options,
});

describe('set manifest', () => {
  const set = { name: 'Slow walkers / Monday', members: [member(0), member(1), member(2)] };
  const options: ExportOptions = { ...DEFAULT_EXPORT, fps: 60, cycles: 2, inPlace: true };
  const written = set.members.map((m, i) => fakeExport(m, `member ${i}`, options));

  it('records the options, each file and params, seed, scores, Y, sample, source and quality', () => {
    const man = buildManifest(set, options, written);
    expect(man.name).toBe(set.name);
    expect(man.version).toBe(2);
    expect(man.export).toEqual(options);
    expect(man.files).toMatchObject({ units: 'metres', up: '+Y', cycles: 2 });
    expect(man.files.root).toMatch(/in place/);
    expect(man.credit).toMatch(/mocap\.cs\.cmu\.edu/);
    expect(man.motions).toHaveLength(3);
    man.motions.forEach((mo, i) => {
      const m = set.members[i];
      expect(mo).toMatchObject({
        fps: 60,
        frames: 64,
        frames_per_cycle: 32,
        speed_m_per_s: m.speed,
        seed: m.params.seed,
        scores: m.scores,
        y: m.y,
        sample: m.sample,
        source: m.source,
        quality: m.quality,
        dims: 3,
      });
      expect(mo.file.endsWith('.bvh')).toBe(true);
      // The query string rebuilds the same generation run.
      expect(parseQuery(mo.query).params).toEqual(m.params);
    });
    expect(man.motions[1].warnings[0]).toMatch(/without foot lock/);
    expect(new Set(man.motions.map((m) => m.file)).size).toBe(3);
    const cm = buildManifest(
      set,
      { ...options, units: 'cm' },
      written.map((f) => ({ ...f, options: { ...options, units: 'cm' } })),
    );
    expect(cm.files.units).toBe('centimetres');
  });

  it('zips one file per member in the chosen format beside manifest.json, deterministically', () => {
    for (const format of ['bvh', 'glb'] as const) {
      const o = { ...options, format };
      const { zip, warnings } = zipSet(set, fakeExport, o);
      expect(zipSet(set, fakeExport, o).zip).toEqual(zip);
      expect(warnings).toHaveLength(1);
      const files = unzipSync(zip);
      const dir = safeName(set.name);
      const names = Object.keys(files).sort();
      expect(names).toHaveLength(4);
      expect(names.every((n) => n.startsWith(`${dir}/`))).toBe(true);
      const man = JSON.parse(strFromU8(files[`${dir}/manifest.json`]));
      expect(man.export.format).toBe(format);
      for (const [i, mo] of man.motions.entries()) {
        expect(mo.file.endsWith(`.${format}`)).toBe(true);
        expect(strFromU8(files[`${dir}/${mo.file}`])).toMatch(
          new RegExp(`^${format} for ${set.members[i].id} as set member ${i + 1}`),
        );
      }
    }
  });

  it('names files after the set position or the crowd index, not one past it', () => {
    const m = member(0, { gait: 'walk', y: 0.5 });
    expect(characterFileName(m, 480, 'bvh')).toBe('character-480-walk-y0.500.bvh');
    expect(memberFileName(m, 0, 'glb')).toBe('001-walk-y0.500.glb');
  });

  it('makes safe file names', () => {
    expect(safeName('Slow walkers / Monday')).toBe('Slow-walkers-Monday');
    expect(safeName('///')).toBe('set');
  });
});
