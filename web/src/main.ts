//! Entry point: loads the model and WebAssembly, builds the scene, panel and teaching views, and
//! regenerates the crowd in a worker whenever a parameter changes (debounced, URL kept in step).

import { fetchModel, loadModel, BootError } from './boot';
import { tablesFromSummary } from './tables';
import { EXPORT_CYCLES } from './export';
import { modeOf } from './generation';
import { errorText, notify, showFatal } from './errors';
import { createPanel } from './panel';
import { crossCheck, generatorParams, parseQuery, toQuery, type Params } from './params';
import { createPicking } from './pickui';
import type { Result } from './protocol';
import { showQuality } from './qualityview';
import { Runner } from './runner';
import { createSetsView } from './setsview';
import { setupTabs } from './tabs';
import { createInference } from './teaching/inference';
import { createMembership } from './teaching/membership';
import { createScatter } from './teaching/scatter';
import { createScree } from './teaching/scree';
import { createBreaking } from './teaching/breaking';
import { createView } from './view3d';
import { Generator } from '../pkg/eigengait_wasm.js';
import { createBreakdown } from './teaching/breakdown';
import { createViews } from './views/index';
import { crowdNote, firstCrowdFailed } from './views/notes';

/** Individuals whose quality figures are computed after each run. */
const QUALITY_SAMPLE = 32;
/** Wait after the last edit before regenerating, milliseconds. */
const DEBOUNCE_MS = 350;

/** Keeps the address bar in step with the parameters, without adding history entries. */
const writeUrl = (p: Params) =>
  history.replaceState(null, '', `${location.pathname}${toQuery(p)}${location.hash}`);

async function start() {
  const parsed = parseQuery(location.search);
  const bytes = await fetchModel();
  const model = await loadModel(bytes);
  const k = model.componentCount;
  const tables = tablesFromSummary(model.summaryJson());
  let params: Params = parsed.params;
  const messages = [...parsed.messages, ...crossCheck(params, k)];
  messages.forEach((m) => notify(m, 'warn'));
  // A shared link that needed fixing is replaced by the one that rebuilds what is shown.
  if (messages.length > 0) writeUrl(params);
  document.getElementById('loading')?.remove();
  const walks = tables.samples.filter((x) => x.gait === 'walk').length;
  const what = document.getElementById('what') as HTMLElement;
  what.textContent = what.textContent!.replace(
    'a few dozen real CMU walks and runs',
    `${walks} real CMU walks and ${tables.sampleCount - walks} runs`,
  );

  const stage = document.getElementById('stage') as HTMLElement;
  const method = document.getElementById('tab-method') as HTMLElement;
  const scree = createScree(method, tables.explained, () => params.dims);
  const scatter = createScatter(method, tables);
  const membership = createMembership(
    method,
    tables,
    () => params.alpha,
    () => params.dims,
  );
  const inference = createInference(
    document.getElementById('tab-character') as HTMLElement,
    tables,
    () => params.alpha,
  );
  const breakdown = createBreakdown(
    method,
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
    () => views.bands(),
    () => params,
  );
  const drawViews = () => {
    breakdown.draw();
    scree.draw();
    scatter.draw();
    membership.draw();
    inference.draw();
  };
  const showTab = setupTabs(drawViews);
  requestAnimationFrame(drawViews);
  window.addEventListener('resize', () => requestAnimationFrame(drawViews));

  let result: Result | null = null;
  let resultParams: Params = params;
  const view = createView(stage, model, (i) => views.pickCharacter(i));
  const sets = createSetsView(document.getElementById('tab-set') as HTMLElement, (m) =>
    model.bvh(Float64Array.from(m.scores), m.sample, modeOf(m.sample), EXPORT_CYCLES),
  );
  const picking = createPicking({
    model,
    tables,
    view,
    inference,
    membership,
    scatter,
    sets,
    current: () => (result ? { result, params: resultParams } : null),
    showTab,
  });

  const applyLook = () => {
    const before = view.crowd.stats().characters;
    view.crowd.setCount(params.crowd);
    if (view.crowd.stats().characters !== before) view.frameCrowd(params.crowd);
    if (result) crowdNote(params.crowd, result.y.length);
    views.applyColour(params.color);
  };
  const runner = new Runner(
    () => new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' }),
    bytes,
    {
      onProgress: (p) => scatter.add(p),
      onResult: (r) => {
        if (r.y.length === 0) {
          if (!result)
            firstCrowdFailed(
              'this run accepted no individuals (try a larger alpha or a lower threshold)',
            );
          notify(
            'this run accepted no individuals (try a larger alpha or a lower threshold); the previous crowd stays',
            'warn',
          );
          return;
        }
        try {
          view.crowd.setIndividuals(r.scores, r.sample, r.y, r.dims);
          view.crowd.setCount(params.crowd);
        } catch (e) {
          notify(
            `the crowd could not show this result: ${errorText(e)}; the previous crowd stays`,
            'error',
          );
          return;
        }
        if (!result) view.frameCrowd(params.crowd);
        result = r;
        resultParams = { ...params, comps: [...params.comps] };
        showQuality(r, resultParams);
        firstCrowdFailed(null);
        applyLook();
        views.afterResult(r);
        generation.done++;
      },
      onError: (msg) => {
        if (!result) firstCrowdFailed(`generation failed: ${msg}`);
        notify(
          result
            ? `generation failed: ${msg}. The last good crowd stays.`
            : `generation failed: ${msg}. There is no crowd yet: change the parameter named above to try again.`,
          'error',
        );
      },
      onCancelled: () => {},
    },
  );

  const generation = { started: 0, done: 0 };
  const regenerate = () => {
    scatter.clear();
    runner.run(generatorParams(params), QUALITY_SAMPLE);
    generation.started++;
  };
  let timer: ReturnType<typeof setTimeout> | undefined;
  const update = (next: Params) => {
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
  const panel = createPanel(document.getElementById('gui') as HTMLElement, params, k, update);
  const change = (c: Partial<Params>) => {
    const next = { ...params, comps: [...params.comps], ...c };
    panel.set(next);
    update(next);
  };
  const views = createViews({
    model,
    tables,
    view,
    stage,
    picking,
    foldPanel: (folded) => (folded ? panel.gui.close() : panel.gui.open()),
    params: () => params,
    change,
    current: () => (result ? { result, params: resultParams } : null),
  });
  createBreaking(method, (change) => {
    const next = { ...params, comps: [...params.comps], ...change };
    crossCheck(next, k);
    panel.set(next);
    update(next);
  });
  // The measured breakdown reads best after the demonstration's buttons.
  method.appendChild(breakdown.root);
  view.frameCrowd(params.crowd);
  // Handles for the browser tests and for people poking at the page from the console.
  Object.assign(window, {
    eigengait: {
      view,
      generation,
      params: () => params,
      result: () => result,
      picking,
      runner,
      regenerate,
      views,
    },
  });
  await runner.whenReady();
  regenerate();
}

start().catch((e) => {
  document.getElementById('loading')?.remove();
  if (e instanceof BootError) showFatal(e.headline, e.message);
  else showFatal('Eigengait could not start', errorText(e));
  console.warn(e);
});
