// The export dialog's memory: the last options come back, a malformed field gets its default.
import { describe, expect, it } from 'vitest';
import {
  DEFAULT_EXPORT,
  describeOptions,
  EXPORT_STORAGE_KEY,
  loadExportOptions,
  saveExportOptions,
} from '../../web/src/exportoptions';

function memoryStorage() {
  const items = new Map<string, string>();
  return {
    getItem: (k: string) => items.get(k) ?? null,
    setItem: (k: string, v: string) => void items.set(k, v),
  };
}

describe('export options memory', () => {
  it('starts from the core defaults and remembers the last choice', () => {
    const s = memoryStorage();
    expect(loadExportOptions(s)).toEqual(DEFAULT_EXPORT);
    const chosen = {
      ...DEFAULT_EXPORT,
      fps: 120,
      keep: 'speed' as const,
      cycles: 3,
      format: 'glb' as const,
      tpose: true,
    };
    saveExportOptions(s, chosen);
    expect(loadExportOptions(s)).toEqual(chosen);
  });

  it('keeps the good fields of a damaged entry and defaults the rest', () => {
    const s = memoryStorage();
    s.setItem(
      EXPORT_STORAGE_KEY,
      JSON.stringify({
        fps: 29.97,
        keep: 'time',
        cycles: 4,
        units: 'ft',
        inPlace: 'yes',
        straight: true,
      }),
    );
    expect(loadExportOptions(s)).toEqual({ ...DEFAULT_EXPORT, cycles: 4, straight: true });
    s.setItem(EXPORT_STORAGE_KEY, '{not json');
    expect(loadExportOptions(s)).toEqual(DEFAULT_EXPORT);
  });

  it('describes the options in one line', () => {
    expect(describeOptions({ ...DEFAULT_EXPORT, inPlace: true, cycles: 2 })).toBe(
      'BVH, 30 fps, 2 cycles, m, in place',
    );
    expect(describeOptions({ ...DEFAULT_EXPORT, keep: 'speed', fps: 24 })).toBe(
      'BVH, 24 fps, 1 cycle, m, speed kept',
    );
  });
});
