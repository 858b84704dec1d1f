//! The curated-sets panel: choose, name and fill sets, filter their members (Y, speed, walk/run),
//! export one motion or the set as a .zip (BVH or GLB, through the export dialog), export and
//! import all sets as JSON. Saved on every change.

import { el } from './dom';
import { errorText, notify } from './errors';
import { download, type ExportOf, mimeOf, zipSet } from './export';
import type { ExportDialog } from './exportdialog';
import { memberFileName, safeName } from './manifest';
import {
  addMember,
  filterMembers,
  freeName,
  loadStore,
  mergeSets,
  NO_FILTER,
  parseSets,
  removeMember,
  saveStore,
  serialize,
  type Member,
  type MemberFilter,
  type SetStore,
} from './sets';

function numberInput(
  id: string,
  value: number,
  step: number,
  onInput: (v: number) => void,
): HTMLInputElement {
  const i = el('input', { id, type: 'number', value: String(value), step: String(step) });
  i.addEventListener('change', () => {
    const v = Number(i.value);
    if (i.value.trim() === '' || !Number.isFinite(v)) {
      notify(`filter ${id}="${i.value}" is not a number; kept the previous value`);
      return;
    }
    onInput(v);
  });
  return i;
}

/** One member's line: what it is, its export button and its remove button. */
function memberItem(m: Member, onExport: () => void, onRemove: () => void): HTMLLIElement {
  const one = el('button', {
    type: 'button',
    textContent: 'Export…',
    title: 'download this motion as BVH or GLB',
    className: 'member-export',
  });
  one.addEventListener('click', onExport);
  const remove = el('button', { type: 'button', textContent: '×', title: 'remove from the set' });
  remove.addEventListener('click', onRemove);
  const text = `${m.gait} · Y ${m.y.toFixed(2)} · ${m.speed.toFixed(2)} m/s · seed ${m.params.seed}`;
  return el('li', {}, el('span', { textContent: text }), one, remove);
}

/** The filter controls (Y, speed range, gait); each change updates `filter`, then `changed`. */
function filterRow(filter: MemberFilter, changed: () => void): HTMLDivElement {
  const gait = el(
    'select',
    { id: 'filter-gait' },
    new Option('walk and run', 'all'),
    new Option('walk', 'walk'),
    new Option('run', 'run'),
  );
  gait.addEventListener('change', () => {
    filter.gait = gait.value as MemberFilter['gait'];
    changed();
  });
  const bound = (id: string, init: number, step: number, key: 'yMin' | 'speedMin' | 'speedMax') =>
    numberInput(id, init, step, (v) => {
      filter[key] = v;
      changed();
    });
  return el(
    'div',
    { className: 'row filters' },
    el('label', {}, 'Y ≥ ', bound('filter-ymin', 0, 0.05, 'yMin')),
    el('label', {}, 'speed ', bound('filter-smin', 0, 0.1, 'speedMin')),
    el('label', {}, '– ', bound('filter-smax', 100, 0.1, 'speedMax'), ' m/s'),
    el('label', {}, gait),
  );
}

/** The hidden file input of "Import sets…": a file that parses is handed to `imported`; one
 *  that does not leaves the sets unchanged, with a message naming the field. */
function importPicker(imported: (sets: SetStore['sets']) => void): HTMLInputElement {
  const input = el('input', { id: 'sets-import', type: 'file', accept: '.json,application/json' });
  input.hidden = true;
  input.addEventListener('change', async () => {
    const file = input.files?.[0];
    input.value = '';
    if (!file) return;
    try {
      const sets = parseSets(await file.text());
      imported(sets);
      notify(`imported ${sets.length} set(s) from ${file.name}`, 'info');
    } catch (e) {
      notify(`could not import ${file.name}: ${errorText(e)}. Your sets are unchanged.`, 'error');
    }
  });
  return input;
}

export interface SetExport {
  dialog: ExportDialog;
  exportOf: ExportOf;
}

/** One set as a .zip of BVH or GLB files and its manifest, with the dialog's options. */
function exportSet(set: SetStore['sets'][number], exporter: SetExport): void {
  if (set.members.length === 0) {
    notify('the set is empty: add characters first');
    return;
  }
  const count = `${set.members.length} motion${set.members.length === 1 ? '' : 's'}`;
  exporter.dialog.open(`Export "${set.name}" (${count}) as a .zip`, (options) => {
    const { zip, warnings } = zipSet(set, exporter.exportOf, options);
    download(zip, `${safeName(set.name)}.zip`, 'application/zip');
    for (const w of warnings) notify(w, 'warn');
  });
}

/** One member of a set as a file, with the dialog's options. */
function exportMemberFile(set: string, m: Member, i: number, exporter: SetExport): void {
  const name = `set member ${i + 1}`;
  exporter.dialog.open(`Export ${name} of "${set}"`, (options) => {
    const file = exporter.exportOf(m, name, options);
    download(file.bytes, memberFileName(m, i, file.extension), mimeOf(file.extension));
    for (const w of file.warnings) notify(w, 'warn');
  });
}

export function createSetsView(
  parent: HTMLElement,
  exporter: SetExport,
  storage: Storage = localStorage,
) {
  const loaded = loadStore(storage);
  if (loaded.problem) notify(loaded.problem, 'warn');
  let store: SetStore = loaded.store;
  const filter: MemberFilter = { ...NO_FILTER };
  const current = () => store.sets[store.current];
  const save = () => {
    try {
      saveStore(storage, store);
    } catch (e) {
      notify(`could not save the sets in local storage: ${errorText(e)}`, 'warn');
    }
  };

  const choose = el('select', { id: 'set-choose' });
  const name = el('input', { id: 'set-name', type: 'text', maxLength: 80 });
  const list = el('ul', { id: 'set-members', className: 'members' });
  const count = el('span', { id: 'set-count' });

  const render = () => {
    choose.replaceChildren(
      ...store.sets.map((s, i) => new Option(`${s.name} (${s.members.length})`, String(i))),
    );
    choose.value = String(store.current);
    name.value = current().name;
    const shown = filterMembers(current(), filter);
    count.textContent = `${shown.length} of ${current().members.length} shown`;
    list.replaceChildren(
      ...shown.map((m) => {
        const i = current().members.indexOf(m);
        return memberItem(
          m,
          () => exportMemberFile(current().name, m, i, exporter),
          () => {
            removeMember(current(), m.id);
            save();
            render();
          },
        );
      }),
    );
  };

  choose.addEventListener('change', () => {
    store.current = Number(choose.value);
    save();
    render();
  });
  name.addEventListener('change', () => {
    const wanted = name.value.trim();
    if (wanted === '') {
      notify('a set needs a name; kept the old one');
      render();
      return;
    }
    current().name = wanted === current().name ? wanted : freeName(store, wanted);
    save();
    render();
  });
  const button = (text: string, id: string, action: () => void) => {
    const b = el('button', { type: 'button', textContent: text, id });
    b.addEventListener('click', action);
    return b;
  };
  const importInput = importPicker((sets) => {
    store = mergeSets(store, sets);
    save();
    render();
  });

  parent.append(
    el('p', {
      textContent:
        'Click a character in the crowd, then "Add to set". Sets are kept in this browser and can be downloaded as BVH or GLB files for Blender, three.js or any BVH importer (Y up; metres, or centimetres for BVH).',
    }),
    el(
      'div',
      { className: 'row' },
      el('label', {}, 'set ', choose),
      button('New set', 'set-new', () => {
        store.sets.push({ name: freeName(store, 'New set'), members: [] });
        store.current = store.sets.length - 1;
        save();
        render();
      }),
    ),
    el('div', { className: 'row' }, el('label', {}, 'name ', name)),
    filterRow(filter, render),
    count,
    list,
    el(
      'div',
      { className: 'row' },
      button('Export set (.zip)…', 'set-zip', () => exportSet(current(), exporter)),
      button('Export sets (JSON)', 'sets-export', () =>
        download(serialize(store), 'eigengait-sets.json', 'application/json'),
      ),
      button('Import sets…', 'sets-import-button', () => importInput.click()),
      importInput,
    ),
  );
  render();
  return {
    /** Adds a member to the current set; false when it is already there. */
    add(m: Member): boolean {
      const added = addMember(current(), m);
      save();
      render();
      return added;
    },
  };
}
