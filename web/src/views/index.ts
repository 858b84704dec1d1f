//! The teacher's views around the crowd, wired together: the view switch (crowd, solo,
//! compare), playback, presentation mode, the pick that survives a regeneration, and colouring
//! by a measured naturalness figure. main.ts hands over what it owns; this module keeps the
//! URL's view, pick, speed and present parameters in step through `change`.

import type { GaitModel } from '../../pkg/eigengait_wasm.js';
import { notify } from '../errors';
import type { ColorMode, Params, ViewName } from '../params';
import type { Result } from '../protocol';
import type { ModelTables } from '../tables';
import type { View3D } from '../view3d';
import { individualOf, shownFor } from './compare';
import {
  colourKey,
  createDataBands,
  FIGURES,
  measureMany,
  naturalness,
  type FigureName,
} from './naturalness';
import { CROWD_FRAME_S, CYCLE_FRAMES, createPlayback } from './playback';
import { createPresentation } from './presentation';
import { Screen } from './screen';

interface Deps {
  model: GaitModel;
  tables: ModelTables;
  view: View3D;
  stage: HTMLElement;
  picking: { pick(character: number | null): void; picked(): { character: number } | null };
  /** Folds or unfolds the control panel. */
  foldPanel(folded: boolean): void;
  params(): Params;
  /** Applies a change of the view parameters (URL, panel) without a new run. */
  change(p: Partial<Params>): void;
  current(): { result: Result; params: Params } | null;
}

function button(parent: HTMLElement, id: string, text: string, title: string): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.id = id;
  b.textContent = text;
  b.title = title;
  parent.appendChild(b);
  return b;
}

export function createViews(d: Deps) {
  const initial = d.params();
  const playback = createPlayback(d.stage, initial.speed, (speed) => d.change({ speed }));
  const switcher = document.createElement('div');
  switcher.className = 'view-switch';
  const buttons: Record<ViewName, HTMLButtonElement> = {
    crowd: button(switcher, 'view-crowd', 'Crowd', 'the whole crowd'),
    solo: button(
      switcher,
      'view-solo',
      'Solo',
      'the picked character alone, large, with side and front views',
    ),
    compare: button(
      switcher,
      'view-compare',
      'Compare',
      'the picked character beside the real gait it comes from',
    ),
  };
  playback.root.prepend(switcher);
  // While one gait is shown the panel is out of the way; this brings it back above the bar.
  const controls = button(
    playback.root,
    'show-controls',
    'Controls',
    'show or hide the control panel',
  );
  controls.addEventListener('click', () => {
    const on = !document.body.classList.contains('show-gui');
    document.body.classList.toggle('show-gui', on);
    d.foldPanel(!on);
  });
  const presentButton = button(playback.root, 'present', 'Present', 'presentation mode (P)');
  // The same two buttons where a picked character's actions are.
  const actions = document.getElementById('pick-actions');
  const soloHere = actions
    ? button(actions, 'pick-solo', 'Solo view', 'this character alone, large')
    : null;
  const compareHere = actions
    ? button(
        actions,
        'pick-compare',
        'Compare with its real gait',
        'beside the real gait it comes from',
      )
    : null;
  // Clear of the playback bar and, above it, the folded control panel (css: body[data-view]).
  let barHeight = -1;
  const screen = new Screen(d.view.renderer, d.model, d.stage, 7, () => {
    // An opened panel may cover the views. Written only on a change: a style write before the
    // next frame's layout read would lay the page out again.
    const bar = playback.root.offsetHeight;
    if (bar !== barHeight) document.body.style.setProperty('--bar-h', `${bar}px`);
    barHeight = bar;
    return bar + 16;
  });
  const bands = createDataBands(d.model, d.tables);
  let view: ViewName = 'crowd';
  let panelFolded = false;

  const pickedIndividual = () => d.params().pick;
  const enable = () => {
    const has = pickedIndividual() >= 0;
    for (const b of [buttons.solo, buttons.compare, soloHere, compareHere])
      if (b) b.disabled = !has;
    for (const [name, b] of Object.entries(buttons))
      b.setAttribute('aria-pressed', String(name === view));
  };

  const showView = (next: ViewName) => {
    const cur = d.current();
    const i = pickedIndividual();
    if (next !== 'crowd' && (!cur || i < 0 || i >= cur.result.y.length)) {
      if (next !== view || !cur)
        notify(
          `the ${next} view needs a picked character: click one in the crowd (or add pick=I to the address)`,
          'info',
        );
      next = 'crowd';
    }
    if (next !== 'crowd' && cur) {
      screen.show(shownFor(next, cur.result, cur.params, d.tables, d.model, i));
      if (view === 'crowd') screen.phase = 0;
    } else screen.hide();
    const was = view;
    view = next;
    document.body.dataset.view = view;
    // The panel would cover the walker: fold it while a gait is shown, as it was before after.
    if (was === 'crowd' && view !== 'crowd') {
      d.foldPanel(true);
      panelFolded = true;
    } else if (was !== 'crowd' && view === 'crowd' && panelFolded && !presentation.on) {
      d.foldPanel(false);
      panelFolded = false;
    }
    if (view === 'crowd') document.body.classList.remove('show-gui');
    playback.showPhase(view === 'crowd' ? null : screen.phase);
    enable();
    if (d.params().view !== view) d.change({ view });
  };
  for (const [name, b] of Object.entries(buttons))
    b.addEventListener('click', () => showView(name as ViewName));
  soloHere?.addEventListener('click', () => showView('solo'));
  compareHere?.addEventListener('click', () => showView('compare'));
  playback.onScrub((phase) => {
    screen.phase = phase;
  });

  const quality = document.getElementById('quality') as HTMLDetailsElement | null;
  let qualityWasOpen = quality?.open ?? false;
  const presentation = createPresentation(
    presentButton,
    (folded) => {
      d.foldPanel(folded || view !== 'crowd');
      // The quality box folds to its title line too, and opens again as it was.
      if (!quality) return;
      if (folded) {
        qualityWasOpen = quality.open;
        quality.open = false;
      } else quality.open = qualityWasOpen;
    },
    (on) => d.change({ present: on ? 1 : 0 }),
  );

  d.view.setDriver({
    advance(dt) {
      const { dt: play, frames } = playback.consume(dt);
      if (view === 'crowd') return play + frames * CROWD_FRAME_S;
      screen.advance(play, frames, CYCLE_FRAMES);
      return 0;
    },
    draw() {
      if (view === 'crowd') return false;
      screen.render();
      playback.showPhase(screen.phase);
      return true;
    },
  });

  /** A click in the crowd (null: on empty ground); ignored while a single gait is shown. */
  const pickCharacter = (c: number | null) => {
    if (view !== 'crowd') return;
    d.picking.pick(c);
    const p = d.picking.picked();
    d.change({ pick: p ? d.view.crowd.individualOf(p.character) : -1 });
    enable();
  };

  // Colouring by a measured figure: measured for every individual once per result.
  let colourSerial = 0;
  const key = document.createElement('div');
  key.id = 'colour-key';
  document.getElementById('quality')?.appendChild(key);
  let coloured: { result: Result | null; mode: ColorMode } = { result: null, mode: 'variety' };
  const applyColour = (mode: ColorMode) => {
    const cur = d.current();
    // Every parameter change calls this; only a new crowd or a new mode needs new colours.
    if (cur && coloured.result === cur.result && coloured.mode === mode) return;
    coloured = { result: cur?.result ?? null, mode };
    const mine = ++colourSerial;
    d.view.crowd.setColorMode(mode === 'variety' ? 'variety' : 'y');
    if (mode === 'variety' || mode === 'y' || !cur) {
      d.view.crowd.setColourValues(null);
      key.textContent =
        mode === 'y'
          ? `colour: Y, the fuzzy inference at alpha = ${d.params().alpha} (red 0: unlike every real sample; teal 1: a real sample). Y says how like a sample a gait is, not whether it breaks.`
          : '';
      return;
    }
    const name = mode as FigureName;
    const r = cur.result;
    const n = r.y.length;
    // Until every figure is in, plain looks: Y's colours would say something the figure does not.
    d.view.crowd.setColorMode('variety');
    key.textContent = `colour: ${FIGURES[name].label}, measuring…`;
    void (async () => {
      const band = (await bands())[name];
      const figs = await measureMany(
        d.model,
        n,
        (i) => individualOf(r, i),
        () => mine !== colourSerial,
        (done) => {
          if (mine === colourSerial)
            key.textContent = `colour: ${FIGURES[name].label}, measured ${done} of ${n}…`;
        },
      );
      if (!figs || mine !== colourSerial) return;
      d.view.crowd.setColourValues(
        Float64Array.from(figs, (f) => naturalness(name, f[FIGURES[name].key], band)),
      );
      d.view.crowd.setColorMode('y');
      key.textContent = colourKey(name, band);
    })();
  };

  /** After every new crowd: keep the pick where its individual still exists, refresh the view. */
  const afterResult = (r: Result) => {
    const i = pickedIndividual();
    const characters = d.view.crowd.stats().characters;
    if (i >= 0 && i < r.y.length && i < characters) {
      d.picking.pick(i);
    } else {
      if (i >= 0)
        notify(
          `individual ${i} does not exist in the new crowd (it has ${Math.min(r.y.length, characters)}); the pick is dropped`,
          'info',
        );
      d.picking.pick(null);
      if (i >= 0) d.change({ pick: -1 });
    }
    applyColour(d.params().color);
    showView(d.params().pick >= 0 ? (view === 'crowd' ? d.params().view : view) : 'crowd');
  };

  presentation.set(initial.present === 1);
  enable();
  return {
    playback,
    screen,
    pickCharacter,
    afterResult,
    applyColour,
    showView,
    bands,
    presentation,
    /** The view shown now. */
    current: () => view,
  };
}
