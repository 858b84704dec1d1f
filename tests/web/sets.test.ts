// Curated sets: filters, storage, and import validation that names the bad field and keeps the current sets.
import { describe, expect, it } from 'vitest';
import {
  STORAGE_KEY,
  addMember,
  emptyStore,
  filterMembers,
  loadStore,
  mergeSets,
  parseSets,
  saveStore,
  serialize,
  SetFormatError,
} from '../../web/src/sets';
import { member } from './helpers/members';

class MemoryStorage {
  items = new Map<string, string>();
  getItem(k: string) {
    return this.items.get(k) ?? null;
  }
  setItem(k: string, v: string) {
    this.items.set(k, v);
  }
}

describe('sets', () => {
  it('does not add the same individual twice', () => {
    const s = emptyStore().sets[0];
    expect(addMember(s, member(1))).toBe(true);
    expect(addMember(s, { ...member(1), id: 'other' })).toBe(false);
    expect(addMember(s, member(2))).toBe(true);
    expect(s.members.map((m) => m.id)).toEqual(['m1', 'm2']);
  });

  it('filters by Y, speed and gait', () => {
    const s = { name: 'x', members: [0, 1, 2, 3, 4].map((i) => member(i)) };
    expect(
      filterMembers(s, { yMin: 0.25, yMax: 1, speedMin: 0, speedMax: 100, gait: 'all' }).map(
        (m) => m.id,
      ),
    ).toEqual(['m2', 'm3', 'm4']);
    expect(
      filterMembers(s, { yMin: 0, yMax: 1, speedMin: 1.5, speedMax: 2.3, gait: 'all' }).map(
        (m) => m.id,
      ),
    ).toEqual(['m2', 'm3']);
    expect(
      filterMembers(s, { yMin: 0, yMax: 1, speedMin: 0, speedMax: 100, gait: 'run' }).map(
        (m) => m.id,
      ),
    ).toEqual(['m1', 'm3']);
  });

  it('survives a save and load through storage', () => {
    const st = new MemoryStorage();
    const store = emptyStore();
    store.sets[0].name = 'Walkers';
    store.sets[0].members.push(member(0), member(3));
    store.sets.push({ name: 'Empty', members: [] });
    store.current = 1;
    saveStore(st, store);
    const back = loadStore(st);
    expect(back.problem).toBeUndefined();
    expect(back.store).toEqual(store);
  });

  it('keeps unreadable saved data aside instead of overwriting it', () => {
    const st = new MemoryStorage();
    st.setItem(STORAGE_KEY, '{"version":1,"sets":[{"name":3,"members":[]}]}');
    const back = loadStore(st);
    expect(back.problem).toMatch(/sets\[0\]\.name/);
    expect(back.store.sets[0].members).toEqual([]);
    expect(st.getItem(`${STORAGE_KEY}.unreadable`)).toBe(
      '{"version":1,"sets":[{"name":3,"members":[]}]}',
    );
  });
});

describe('parseSets (import validation)', () => {
  const good = () =>
    JSON.parse(
      serialize({ version: 1, sets: [{ name: 'A', members: [member(0), member(1)] }], current: 0 }),
    );

  it('accepts an exported file unchanged', () => {
    expect(parseSets(JSON.stringify(good()))).toEqual([
      { name: 'A', members: [member(0), member(1)] },
    ]);
  });

  /** Sets (or, given undefined, deletes) the field at `path` of a parsed file. */
  const spoil = (file: unknown, path: Array<string | number>, value: unknown) => {
    let at = file as Record<string | number, unknown>;
    for (const key of path.slice(0, -1)) at = at[key] as Record<string | number, unknown>;
    const last = path[path.length - 1];
    if (value === undefined) delete at[last];
    else at[last] = value;
  };
  const cases: Array<[string, Array<string | number>, unknown, RegExp]> = [
    ['wrong version', ['version'], 2, /file\.version: expected 1, got 2/],
    ['no sets array', ['sets'], {}, /file\.sets: expected an array/],
    [
      'Y out of range',
      ['sets', 0, 'members', 1, 'y'],
      1.5,
      /sets\[0\]\.members\[1\]\.y: expected a number 0\.\.1, got 1\.5/,
    ],
    [
      'score not a number',
      ['sets', 0, 'members', 0, 'scores', 2],
      'x',
      /sets\[0\]\.members\[0\]\.scores\[2\]: expected a number/,
    ],
    [
      'fractional sample',
      ['sets', 0, 'members', 0, 'sample'],
      1.5,
      /members\[0\]\.sample: expected a whole number/,
    ],
    [
      'missing parameter',
      ['sets', 0, 'members', 0, 'params', 'alpha'],
      undefined,
      /members\[0\]\.params\.alpha: expected a value/,
    ],
    [
      'parameter out of range',
      ['sets', 0, 'members', 0, 'params', 'k'],
      9,
      /members\[0\]\.params\.k: k=9 is outside 0\.\.5/,
    ],
    [
      'bad method',
      ['sets', 0, 'members', 0, 'params', 'method'],
      'x',
      /params\.method: method="x" is not allowed/,
    ],
    [
      'member not an object',
      ['sets', 0, 'members', 0],
      7,
      /members\[0\]: expected an object, got 7/,
    ],
  ];
  for (const [what, path, value, message] of cases) {
    it(`refuses ${what}, naming the field`, () => {
      const f = good();
      spoil(f, path, value);
      expect(() => parseSets(JSON.stringify(f))).toThrow(SetFormatError);
      expect(() => parseSets(JSON.stringify(f))).toThrow(message);
    });
  }

  it('refuses text that is not JSON', () => {
    expect(() => parseSets('{oops')).toThrow(/not JSON/);
  });

  it('merges imports after the current sets, renaming clashes', () => {
    const store = emptyStore();
    store.sets[0].name = 'A';
    store.sets[0].members.push(member(5));
    const merged = mergeSets(store, parseSets(JSON.stringify(good())));
    expect(merged.sets.map((s) => s.name)).toEqual(['A', 'A (2)']);
    expect(merged.sets[0].members).toEqual([member(5)]);
    expect(store.sets).toHaveLength(1);
  });
});
