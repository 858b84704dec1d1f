//! The export dialog: frame rate (24/30/60/120 or any whole number 1-240), what resampling
//! keeps (the stride or the speed), cycles, units, in-place, straight path, foot lock, T-pose
//! frame and format, for one character or a whole set.
//! The last choice is remembered; the core validates it, and its message shows in the dialog,
//! which stays open until the file is written or the user cancels.

import { el } from './dom';
import { errorText } from './errors';
import {
  type ExportOptions,
  FPS_PRESETS,
  loadExportOptions,
  saveExportOptions,
} from './exportoptions';

/** Writes the file(s) with the chosen options; throws to keep the dialog open with a message. */
export type ExportAction = (options: ExportOptions) => void;

const CUSTOM = 'custom';

export function createExportDialog(storage: Storage = localStorage) {
  const fps = el(
    'select',
    { id: 'export-fps' },
    ...FPS_PRESETS.map((f) => new Option(`${f} fps`, String(f))),
    new Option('other…', CUSTOM),
  );
  const fpsCustom = el('input', {
    id: 'export-fps-custom',
    type: 'number',
    min: '1',
    max: '240',
    step: '1',
    title: 'frames per second, a whole number from 1 to 240',
  });
  const keep = el(
    'select',
    {
      id: 'export-keep',
      title:
        'a whole number of frames per cycle moves the duration by up to half a frame: keep the stride (feet land where they did, the speed moves) or the speed (the stride moves, the planted foot slides by it; foot lock pins it)',
    },
    new Option('stride exact', 'stride'),
    new Option('speed exact', 'speed'),
  );
  const cycles = el('input', {
    id: 'export-cycles',
    type: 'number',
    min: '1',
    max: '100',
    step: '1',
  });
  const units = el(
    'select',
    { id: 'export-units' },
    new Option('metres', 'm'),
    new Option('centimetres', 'cm'),
  );
  const format = el(
    'select',
    { id: 'export-format' },
    new Option('BVH (motion only)', 'bvh'),
    new Option('GLB (glTF with the mannequin)', 'glb'),
  );
  const check = (id: string, text: string, title: string) => {
    const box = el('input', { id, type: 'checkbox' });
    return { box, label: el('label', { title }, box, ` ${text}`) };
  };
  const inPlace = check(
    'export-in-place',
    'in place',
    'remove the horizontal root travel (the speed goes into the manifest)',
  );
  const straight = check('export-straight', 'straight path', 'remove the turn per cycle');
  const footLock = check(
    'export-foot-lock',
    'foot lock',
    'pin planted feet with two-bone IK at the detected contacts',
  );
  const tpose = check('export-tpose', 'T-pose first frame', 'a rest-pose frame before the motion');
  const unitsNote = el('span', { className: 'export-note', textContent: '' });
  const error = el('p', { id: 'export-error', className: 'export-error', role: 'alert' });
  const heading = el('h3', { id: 'export-title' });
  const go = el('button', { type: 'submit', id: 'export-go', textContent: 'Download' });
  const cancel = el('button', { type: 'button', id: 'export-cancel', textContent: 'Cancel' });
  const row = (...children: (Node | string)[]) => el('div', { className: 'row' }, ...children);
  const form = el(
    'form',
    // The core checks the ranges and names the option; the browser's own tooltip would not.
    { method: 'dialog', noValidate: true },
    heading,
    row(el('label', {}, 'format ', format)),
    row(el('label', {}, 'frame rate ', fps), fpsCustom, el('label', {}, 'keep ', keep)),
    row(el('label', {}, 'cycles ', cycles), el('label', {}, 'units ', units), unitsNote),
    row(inPlace.label, straight.label),
    row(footLock.label, tpose.label),
    error,
    row(go, cancel),
  );
  const dialog = el('dialog', { id: 'export-dialog', className: 'export-dialog' }, form);
  document.body.append(dialog);

  let action: ExportAction | null = null;
  const syncControls = () => {
    fpsCustom.hidden = fps.value !== CUSTOM;
    // glTF's unit is the metre by definition; the core refuses cm for a GLB.
    const glb = format.value === 'glb';
    units.disabled = glb;
    if (glb) units.value = 'm';
    unitsNote.textContent = glb ? 'glTF is always in metres' : '';
  };
  const show = (o: ExportOptions) => {
    const preset = (FPS_PRESETS as readonly number[]).includes(o.fps);
    fps.value = preset ? String(o.fps) : CUSTOM;
    fpsCustom.value = String(o.fps);
    keep.value = o.keep;
    cycles.value = String(o.cycles);
    units.value = o.units;
    format.value = o.format;
    inPlace.box.checked = o.inPlace;
    straight.box.checked = o.straight;
    footLock.box.checked = o.footLock;
    tpose.box.checked = o.tpose;
    syncControls();
  };
  /** The form's options; throws naming the field when a number field is not a number. */
  const read = (): ExportOptions => {
    const number = (input: HTMLInputElement, name: string, range: string) => {
      const v = Number(input.value);
      if (input.value.trim() === '' || !Number.isFinite(v))
        throw new Error(`${name}: "${input.value}" is not a number (a whole number, ${range})`);
      return v; // ranges and whole numbers are the core's to check
    };
    return {
      fps: fps.value === CUSTOM ? number(fpsCustom, 'frame rate', '1-240') : Number(fps.value),
      keep: keep.value as ExportOptions['keep'],
      cycles: number(cycles, 'cycles', '1-100'),
      units: units.value as ExportOptions['units'],
      inPlace: inPlace.box.checked,
      straight: straight.box.checked,
      footLock: footLock.box.checked,
      tpose: tpose.box.checked,
      format: format.value as ExportOptions['format'],
    };
  };

  fps.addEventListener('change', () => {
    if (fps.value !== CUSTOM) fpsCustom.value = fps.value;
    syncControls();
    if (fps.value === CUSTOM) fpsCustom.focus();
  });
  format.addEventListener('change', syncControls);
  cancel.addEventListener('click', () => dialog.close());
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    error.textContent = '';
    try {
      const options = read();
      action?.(options);
      saveExportOptions(storage, options);
      dialog.close();
    } catch (err) {
      error.textContent = errorText(err);
    }
  });

  return {
    /** Opens the dialog with the last options; `run` writes the file(s) on Download. */
    open(title: string, run: ExportAction): void {
      heading.textContent = title;
      error.textContent = '';
      action = run;
      show(loadExportOptions(storage));
      dialog.showModal();
    },
    close: () => dialog.close(),
    element: dialog,
  };
}

export type ExportDialog = ReturnType<typeof createExportDialog>;
