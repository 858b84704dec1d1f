//! Entry point: loads the model and WebAssembly, builds the scene, panel and teaching views, and
//! regenerates the crowd in a worker whenever a parameter changes (debounced, URL kept in step).

import type { GaitModel } from '../pkg/eigengait_wasm.js';
import { fetchModel, loadModel, BootError, MODEL_FILES } from './boot';
import type { AppHandle, ModelFeatures } from './handle';
import { tablesFromSummary, type ModelTables } from './tables';
import { exportMember } from './export';
import { createExportDialog } from './exportdialog';
import { errorText, notify, showFatal } from './errors';
import { createPanel, NARROW_SCENE_PX } from './panel';
import {
  crossCheck,
  generatorParams,
  parseQuery,
  toQuery,
  withChange,
  type Params,
} from './params';
import { createPicking } from './pickui';
import type { Result } from './protocol';
import { showQuality } from './qualityview';
import { createProgressBar } from './progressbar';
import { Runner } from './runner';
import { createSetsView } from './setsview';
import { setupTabs } from './tabs';
import { createInference, type Infer, type Inference } from './teaching/inference';
import { createMembership } from './teaching/membership';
import { createScatter } from './teaching/scatter';
import { createScree } from './teaching/scree';
import { createBreaking } from './teaching/breaking';
import { createHarmonics } from './teaching/harmonics';
import { createView } from './view3d';
import { Generator } from '../pkg/eigengait_wasm.js';
import { createBreakdown } from './teaching/breakdown';
import { createViews } from './views/index';
import { crowdNote, firstCrowdFailed } from './views/notes';

/** Individuals whose quality figures are computed after each run. */
const QUALITY_SAMPLE = 32;
/** Longest wait for the worker's script to have run before the page builds its views, ms. */
const WORKER_START_WAIT_MS = 300;
/** Wait after the last edit before regenerating, milliseconds. */
const DEBOUNCE_MS = 350;

/** Keeps the address bar in step with the parameters, without adding history entries. */
const writeUrl = (p: Params) =>
  history.replaceState(null, '', `${location.pathname}${toQuery(p)}${location.hash}`);

/** The parameters of the address bar, checked against the model; what had to be fixed is said,
 *  and a shared link that needed fixing is replaced by the one that rebuilds what is shown. */
function paramsFromUrl(componentCount: number): Params {
  const parsed = parseQuery(location.search);
  const params = parsed.params;
  const messages = [...parsed.messages, ...crossCheck(params, componentCount)];
  for (const m of messages) notify(m, 'warn');
  if (messages.length > 0) writeUrl(params);
  return params;
}

/** The page's one-line description, with the model's own walk and run counts. */
function showSampleCounts(tables: ModelTables): void {
  const walks = tables.samples.filter((x) => x.gait === 'walk').length;
  const what = document.getElementById('what') as HTMLElement;
  what.textContent = (what.textContent ?? '').replace(
    'a few dozen real CMU walks and runs',
    `${walks} real CMU walks and ${tables.sampleCount - walks} runs`,
  );
}

/** The teaching views (scree, scatter, memberships, inference, and those added by drawWith)
 *  and the tabs that hold them, redrawn on a tab change (a click or showTab) and a resize;
 *  `params` gives the current alpha and dims. */
function createTeachingViews(model: GaitModel, tables: ModelTables, params: () => Params) {
  const method = document.getElementById('tab-method') as HTMLElement;
  const infer: Infer = (x, alpha, dims) =>
    JSON.parse(model.inferenceJson(Float64Array.from(x), alpha, dims)) as Inference;
  const alpha = () => params().alpha;
  const scree = createScree(method, tables.explained, () => params().dims);
  const scatter = createScatter(method, tables);
  const membership = createMembership(method, tables, alpha, () => params().dims, infer);
  const character = document.getElementById('tab-character') as HTMLElement;
  const inference = createInference(character, tables, alpha, infer);
  const joints = (JSON.parse(model.skeletonJson()) as { joints: { name: string }[] }).joints.map(
    (j) => j.name,
  );
  const harmonics = createHarmonics(method, joints, (channel, first, who) =>
    who
      ? model.spectrumJson(Float64Array.from(who.scores), who.sample, 'winner', channel, first)
      : model.spectrumJson(new Float64Array(0), -1, 'mean', channel, first),
  );
  // The picked character is marked on the memberships and followed by the harmonics view.
  const marked = {
    draw: () => membership.draw(),
    mark: (scores: number[] | null, sample: number) => {
      membership.mark(scores, sample);
      harmonics.mark(scores, sample);
    },
  };
  // Views made later (the breakdown, after the demonstration's buttons) join through drawWith.
  const later: { draw(): void }[] = [];
  const drawViews = () => {
    harmonics.draw();
    scree.draw();
    scatter.draw();
    membership.draw();
    inference.draw();
    for (const v of later) v.draw();
  };
  const showTab = setupTabs(drawViews);
  requestAnimationFrame(drawViews);
  window.addEventListener('resize', () => requestAnimationFrame(drawViews));
  /** Draws `v` with the teaching views from now on (a tab shown, a resize), first on the next frame. */
  const drawWith = (v: { draw(): void }) => {
    later.push(v);
    requestAnimationFrame(() => v.draw());
  };
  return { method, scree, scatter, membership: marked, inference, showTab, drawWith };
}

/** Puts a finished run on the crowd; false (with a message) when it cannot, so the last good
 *  crowd stays. */
function showOnCrowd(view: ReturnType<typeof createView>, r: Result, p: Params): boolean {
  if (r.y.length === 0) {
    notify(
      'this run accepted no individuals (try a larger alpha or a lower threshold); the previous crowd stays',
      'warn',
    );
    return false;
  }
  try {
    view.crowd.setIndividuals(r.scores, r.sample, r.y, r.dims);
    view.crowd.setCount(p.crowd);
    // Colouring by a measured figure is the views' (views/index.ts): it measures first.
    view.crowd.setColorMode(p.color === 'variety' ? 'variety' : 'y');
  } catch (e) {
    notify(
      `the crowd could not show this result: ${errorText(e)}; the previous crowd stays`,
      'error',
    );
    return false;
  }
  return true;
}

async function start() {
  // The model comes first (its size checks the other parameters); the URL names which.
  const modelUrl = MODEL_FILES[parseQuery(location.search).params.model];
  // Time to first crowd (bench/first-crowd.mjs) is read from the eigengait: marks.
  let result: Result | null = null;
  let resultParams: Params;
  let params: Params;
  // The worker starts before anything else, so that it fetches and compiles its WebAssembly
  // while the page fetches the model and builds its views; it is handed the model once the page
  // has checked it (a broken file is reported once, by the page).
  let giveModel: (bytes: Uint8Array) => void = () => {};
  const workerModel = new Promise<Uint8Array>((resolve) => {
    giveModel = resolve;
  });
  const generation = { started: 0, done: 0 };
  // The hooks below use `scatter`, `view` and `screens`, declared further down. That is safe
  // only because no progress or result can arrive before the first run, and nothing between
  // that run and the views' build awaits: an `await` added there must move the build up.
  const runner = new Runner(
    () => new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' }),
    workerModel,
    {
      onProgress: (p) => scatter.add(p),
      onResult: (r) => {
        if (!showOnCrowd(view, r, params)) {
          if (!result) {
            firstCrowdFailed('the first run could not be shown (the message says why)');
            firstCrowdSettled();
          }
          return;
        }
        if (!result) {
          view.frameCrowd(params.crowd);
          // The first result is in; once the view has drawn two more frames (it draws none
          // while its shaders compile), the first frame that drew the crowd is on screen.
          // The frames drawn so far say whether the stand-in's frame came first (firstframe.spec).
          performance.mark('eigengait:first-result', { detail: { frames: view.frames() } });
          const drawn = view.frames() + 2;
          const waitFrame = () => {
            if (view.frames() < drawn) return requestAnimationFrame(waitFrame);
            performance.mark('eigengait:first-frame');
            firstCrowdSettled();
          };
          requestAnimationFrame(waitFrame);
        }
        result = r;
        resultParams = { ...params, comps: [...params.comps] };
        showQuality(r, resultParams);
        firstCrowdFailed(null);
        applyLook();
        // Keeps the pick where its individual still exists, and the solo or compare view on it.
        screens.afterResult(r);
        generation.done++;
      },
      onError: (msg) => {
        if (!result) {
          firstCrowdFailed(`generation failed: ${msg}`);
          firstCrowdSettled();
        }
        notify(
          result
            ? `generation failed: ${msg}. The last good crowd stays.`
            : `generation failed: ${msg}. There is no crowd yet: change the parameter named above to try again.`,
          'error',
        );
      },
      onCancelled: () => {},
    },
    createProgressBar,
  );
  const workerReady = runner.whenReady();
  workerReady.then(
    () => performance.mark('eigengait:worker-ready'),
    () => {},
  );
  // What waits for the first crowd on screen (the breakdown's measuring, on this thread). A first
  // run that fails settles it too: the breakdown runs on the page's own model and must not wait
  // for a worker that never delivers.
  let firstCrowdSettled: () => void = () => {};
  const firstCrowdShown = new Promise<void>((resolve) => {
    firstCrowdSettled = resolve;
  });

  const bytes = await fetchModel(modelUrl);
  performance.mark('eigengait:model-fetched');
  const model = await loadModel(bytes, modelUrl);
  performance.mark('eigengait:wasm-ready');
  giveModel(bytes);
  // The page's build below keeps its thread busy for a few hundred ms: what it posts to a worker
  // whose script has not run yet would wait all that time (docs/figures-ga.md).
  await runner.whenStarted(WORKER_START_WAIT_MS);
  const k = model.componentCount;
  const tables = tablesFromSummary(model.summaryJson());
  params = paramsFromUrl(k);
  // The first run goes to the worker before the page builds its views, so both work at once.
  runner.run(generatorParams(params), QUALITY_SAMPLE);
  generation.started++;
  document.getElementById('loading')?.remove();
  showSampleCounts(tables);
  const views = createTeachingViews(model, tables, () => params);
  const { scree, scatter, membership } = views;

  const stage = document.getElementById('stage') as HTMLElement;
  const view = createView(stage, model, (i) => screens.pickCharacter(i));
  const exportDialog = createExportDialog();
  const exportOf = exportMember.bind(null, model);
  const sets = createSetsView(document.getElementById('tab-set') as HTMLElement, {
    dialog: exportDialog,
    exportOf,
  });
  const picking = createPicking({
    ...views,
    model,
    tables,
    view,
    sets,
    exportDialog,
    exportOf,
    current: () => (result ? { result, params: resultParams } : null),
  });

  const regenerate = () => {
    scatter.clear();
    runner.run(generatorParams(params), QUALITY_SAMPLE);
    generation.started++;
  };
  /** Crowd size and colour: reframes when the size changes, says when gaits repeat. */
  const applyLook = () => {
    const before = view.crowd.stats().characters;
    view.crowd.setCount(params.crowd);
    if (view.crowd.stats().characters !== before) view.frameCrowd(params.crowd);
    if (result) crowdNote(params.crowd, result.y.length);
    screens.applyColour(params.color);
  };
  let timer: ReturnType<typeof setTimeout> | undefined;
  const update = (next: Params) => {
    // Everything (worker, crowd bases, tables) stands on the model: another one is a reload.
    if (next.model !== params.model) {
      writeUrl(next);
      location.reload();
      return;
    }
    // Whatever changes what the worker's Generator is given needs a new run; nothing else does.
    const needsRun =
      JSON.stringify(generatorParams(next)) !== JSON.stringify(generatorParams(params));
    const moreCharacters = next.crowd !== params.crowd;
    params = next;
    writeUrl(params);
    scree.draw();
    membership.draw();
    breakdown.draw();
    if (result) applyLook();
    if (moreCharacters && !result) view.frameCrowd(params.crowd);
    if (!needsRun) return;
    clearTimeout(timer);
    timer = setTimeout(regenerate, DEBOUNCE_MS);
  };
  const guiBox = document.getElementById('gui') as HTMLElement;
  const panel = createPanel(guiBox, params, k, update);
  // On a narrow scene the quality box starts folded to its one-line summary, clear of the crowd.
  if (stage.clientWidth < NARROW_SCENE_PX)
    (document.getElementById('quality') as HTMLDetailsElement).open = false;
  // The crowd is framed in the part of the scene the open control panel leaves free: up to the
  // panel's right edge within the stage (its margin is the stylesheet's).
  const insetPanel = () =>
    view.setInset(panel.isOpen() ? guiBox.offsetLeft + guiBox.offsetWidth : 0);
  panel.onOpenClose(insetPanel);
  insetPanel();
  createBreaking(views.method, (change) => {
    const { params: next, messages } = withChange(params, change, k);
    for (const m of messages) notify(m, 'warn');
    panel.set(next);
    update(next);
  });
  const change = (c: Partial<Params>) => {
    const next = { ...params, comps: [...params.comps], ...c };
    panel.set(next);
    update(next);
  };
  // After the demonstration's buttons: where the motion breaks, measured on the main thread's
  // model. Made before the views, whose URL state (present=1) already runs update().
  const breakdown = createBreakdown(
    views.method,
    {
      metricsJson: (scores, sample, mode) => model.metricsJson(scores, sample, mode),
      sigmaRun: (p) => {
        const g = new Generator(model, JSON.stringify(p));
        try {
          g.step(1);
          return { scores: g.scores(), sample: g.sample(), y: g.y() };
        } finally {
          g.free();
        }
      },
    },
    () => screens.bands(),
    () => params,
    firstCrowdShown,
  );
  const screens = createViews({
    model,
    tables,
    view,
    stage,
    picking,
    foldPanel: (folded) => panel.setOpen(!folded),
    params: () => params,
    change,
    current: () => (result ? { result, params: resultParams } : null),
  });
  views.drawWith(breakdown);
  view.frameCrowd(params.crowd);
  // Handles for the browser tests and for people poking at the page from the console.
  const handle: AppHandle = {
    model,
    view,
    generation,
    params: () => params,
    result: () => result,
    picking,
    runner,
    regenerate,
    views: screens,
    features: () => (JSON.parse(model.summaryJson()) as { features: ModelFeatures }).features,
  };
  window.eigengait = handle;
  performance.mark('eigengait:views-built');
  await workerReady;
}

start().catch((e) => {
  document.getElementById('loading')?.remove();
  if (e instanceof BootError) showFatal(e.headline, e.message);
  else showFatal('Eigengait could not start', errorText(e));
  console.warn(e);
});
