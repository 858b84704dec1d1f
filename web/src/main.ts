//! Entry point: loads the model and WebAssembly, builds the scene, panel and teaching views, and
//! regenerates the crowd in a worker whenever a parameter changes (debounced, URL kept in step).

import { fetchModel, loadModel, BootError } from './boot';
import { tablesFromSummary } from './tables';
import { exportMember } from './export';
import { createExportDialog } from './exportdialog';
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
  const drawViews = () => {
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
  const view = createView(stage, model, (i) => picking.pick(i));
  const exportDialog = createExportDialog();
  const exportOf = exportMember.bind(null, model);
  const sets = createSetsView(document.getElementById('tab-set') as HTMLElement, {
    dialog: exportDialog,
    exportOf,
  });
  const picking = createPicking({
    model,
    tables,
    view,
    inference,
    membership,
    scatter,
    sets,
    exportDialog,
    exportOf,
    current: () => (result ? { result, params: resultParams } : null),
    showTab,
  });

  const applyLook = () => {
    view.crowd.setCount(params.crowd);
    view.crowd.setColorMode(params.color);
  };
  const runner = new Runner(
    () => new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' }),
    bytes,
    {
      onProgress: (p) => scatter.add(p),
      onResult: (r) => {
        if (r.y.length === 0) {
          notify(
            'this run accepted no individuals (try a larger alpha or a lower threshold); the previous crowd stays',
            'warn',
          );
          return;
        }
        try {
          view.crowd.setIndividuals(r.scores, r.sample, r.y, r.dims);
          applyLook();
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
        picking.pick(null);
        generation.done++;
      },
      onError: (msg) => notify(`generation failed: ${msg}. The last good crowd stays.`, 'error'),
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
    if (result) applyLook();
    if (moreCharacters) view.frameCrowd(params.crowd);
    if (!needsRun) return;
    clearTimeout(timer);
    timer = setTimeout(regenerate, DEBOUNCE_MS);
  };
  const panel = createPanel(document.getElementById('gui') as HTMLElement, params, k, update);
  createBreaking(method, (change) => {
    const next = { ...params, comps: [...params.comps], ...change };
    crossCheck(next, k);
    panel.set(next);
    update(next);
  });
  view.frameCrowd(params.crowd);
  // Handles for the browser tests and for people poking at the page from the console.
  Object.assign(window, {
    eigengait: {
      model,
      view,
      generation,
      params: () => params,
      result: () => result,
      picking,
      runner,
      regenerate,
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
