//! The control panel (lil-gui): every parameter of params.ts, each edit checked against the same
//! ranges as the URL (clamped or refused with a visible message) before it reaches the app.

import GUI, { type Controller } from 'lil-gui';
import { checkParam, crossCheck, SPECS, type Params } from './params';
import { notify } from './errors';

export interface Panel {
  /** Opens or closes the panel itself. (The lil-gui root stays inside: lil-gui keeps a single
   *  `onOpenClose` callback, and one set from outside would replace the one behind `isOpen`.) */
  setOpen(open: boolean): void;
  /** Whether the panel itself is open (its folders aside). */
  isOpen(): boolean;
  /** Calls `hook` after the panel or one of its folders opens or closes. */
  onOpenClose(hook: () => void): void;
  /** Shows new values (after a URL change or a model limit) without firing onChange. */
  set(p: Params): void;
}

/** A scene narrower than this (px) starts with the overlays folded to what a demo needs. */
export const NARROW_SCENE_PX = 900;

type Editable = Omit<Params, 'comps'> & { comps: string };

function numberRange(c: Controller, name: keyof Params, step?: number): Controller {
  const s = SPECS[name];
  // A seed is a label, not a quantity: a number box without a slider (still checked on entry).
  if (name === 'seed') return c.step(1);
  if (s.kind === 'number')
    c.min(s.min)
      .max(s.max)
      .step(step ?? (s.integer ? 1 : 0.01));
  return c;
}

/** A line of plain text under a folder's controls (lil-gui has no help text of its own). */
function help(folder: GUI, text: string): void {
  const p = document.createElement('p');
  p.className = 'gui-help';
  p.textContent = text;
  folder.$children.appendChild(p);
}

/** `onChange` gets a complete, valid parameter set whenever an edit is accepted. */
export function createPanel(
  container: HTMLElement,
  initial: Params,
  componentCount: number,
  onChange: (p: Params) => void,
): Panel {
  let current: Params = { ...initial, comps: [...initial.comps] };
  const ui: Editable = { ...current, comps: current.comps.join(',') };
  const gui = new GUI({ container, title: 'Eigengait controls' });
  // lil-gui reports each change of the panel's or a folder's state, naming which one changed,
  // but keeps the state in a private field: the panel's own is followed here (it starts open).
  let open = true;
  const openCloseHooks: (() => void)[] = [];
  gui.onOpenClose((changed) => {
    if (changed === gui) open = !open;
    for (const hook of openCloseHooks) hook();
  });
  const modelFolder = gui.addFolder('Model');
  const gen = gui.addFolder('Generation');
  const ga = gui.addFolder('GA');
  const sigma = gui.addFolder('Sigma-multiplier sampler');
  const crowd = gui.addFolder('Crowd');
  const controllers: Partial<Record<keyof Params, Controller>> = {};
  // Only the controls that the chosen mode uses are shown.
  const showUsed = () => {
    ga.show(ui.method === 'ga');
    sigma.show(ui.method === 'sigma');
    controllers.mix?.show(ui.gait === 'blend');
  };

  const accept = (name: keyof Params) => (value: unknown) => {
    const r = checkParam(name, value, current[name]);
    const next: Params = { ...current, comps: [...current.comps], [name]: r.value };
    // Breaking beyond 3 sigma is shown by colour, so switching to the sigma sampler colours by
    // a measured figure (Y would be red from k = alpha on, whether or not the motion breaks).
    if (name === 'method' && r.value === 'sigma' && current.method !== 'sigma')
      next.color = 'range';
    const messages = r.message ? [r.message] : [];
    messages.push(...crossCheck(next, componentCount));
    for (const m of messages) notify(m, 'warn');
    current = next;
    panel.set(current);
    showUsed();
    onChange({ ...current, comps: [...current.comps] });
  };
  const add = (
    folder: GUI,
    name: keyof Params,
    label: string,
    options?: Record<string, string>,
    step?: number,
  ) => {
    const c = options
      ? folder.add(ui, name, options)
      : numberRange(folder.add(ui, name), name, step);
    c.name(label);
    // Sliders and text boxes report every keystroke; act when the edit is finished.
    c.onFinishChange(accept(name));
    // lil-gui quietly clamps typed numbers and ignores non-numbers; say so, with the range.
    const input = (c as unknown as { $input?: HTMLInputElement }).$input;
    if (SPECS[name].kind === 'number' && input) {
      input.addEventListener('change', () => {
        const r = checkParam(name, input.value, current[name]);
        if (r.message) notify(r.message, 'warn');
      });
    }
    controllers[name] = c;
  };

  add(modelFolder, 'model', 'PCA of', {
    'time frames (default)': 'time',
    'Fourier series (H = 8)': 'fourier',
    'wavelets (db2, 5 levels)': 'wavelet',
  });
  help(
    modelFolder,
    "Which model the page loads: the PCA of the 64 frames, or of each channel's Fourier or wavelet coefficients. Changing it reloads the page with the same parameters.",
  );
  add(gen, 'method', 'generation mode', {
    'fuzzy GA (paper)': 'ga',
    'direct sampler': 'direct',
    'raw sigma multiples': 'sigma',
  });
  add(gen, 'alpha', 'alpha (rule width, sigmas)');
  add(gen, 'threshold', 'selection threshold Y', undefined, 0.001);
  add(gen, 'dims', 'dimensions varied');
  add(gen, 'target', 'target count');
  add(gen, 'seed', 'seed');
  add(gen, 'gait', 'walk / run', {
    'walk and run': 'any',
    walk: 'walk',
    run: 'run',
    'blend walk-run': 'blend',
  });
  add(gen, 'mix', 'blend (0 walk, 1 run)');
  add(ga, 'population', 'population N');
  add(ga, 'init', 'generation 0', {
    'grouped by rule': 'grouped',
    'paper: eq. 12 + samples': 'samples',
  });
  add(ga, 'mutation', 'mutation', { 'local step': 'local', 'paper: uniform redraw': 'uniform' });
  add(ga, 'reach', 'reach (of alpha·sigma)');
  help(
    ga,
    'Generation 0 is N draws; grouped ones nearly all pass, so N at or above the target fills the crowd alone. The default N = 128 is below the target, so the GA breeds for several generations and alpha changes how far they wander.',
  );
  add(sigma, 'k', 'k (sigmas)', undefined, 0.1);
  add(sigma, 'comps', 'components moved (0-based)');
  add(sigma, 'from', 'start from', { 'the samples': 'samples', 'the mean': 'mean' });
  add(crowd, 'crowd', 'crowd size');
  add(crowd, 'color', 'colour by', {
    variety: 'variety',
    'Y (fuzzy inference)': 'y',
    'joint-range excess (measured)': 'range',
    'ground penetration (measured)': 'penetration',
    'foot sliding (measured)': 'sliding',
  });
  // On a small screen the panel starts folded so that the crowd stays visible; on a narrow
  // scene (a 1024 x 768 projector beside the side panel) the model and GA folders (a reload's
  // choice, and the GA's finer settings with their long help) start folded, one click away;
  // generation, crowd and the sigma sampler's three controls (its mode's point) stay open.
  const sceneWidth = container.parentElement?.clientWidth ?? Infinity;
  if (sceneWidth < 560) gui.close();
  else if (sceneWidth < NARROW_SCENE_PX) for (const f of [modelFolder, ga]) f.close();
  controllers.dims?.max(Math.min(componentCount, (SPECS.dims as { max: number }).max));
  showUsed();

  const panel: Panel = {
    setOpen(wanted) {
      if (wanted) gui.open();
      else gui.close();
    },
    isOpen: () => open,
    onOpenClose(hook) {
      openCloseHooks.push(hook);
    },
    set(p: Params) {
      current = { ...p, comps: [...p.comps] };
      Object.assign(ui, current, { comps: current.comps.join(',') });
      for (const c of Object.values(controllers)) c?.updateDisplay();
      showUsed();
    },
  };
  return panel;
}
