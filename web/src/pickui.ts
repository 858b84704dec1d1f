//! What happens when a character is clicked: it is highlighted, the teaching views show its
//! inference, and it can be followed, exported (BVH or GLB, through the export dialog) or added
//! to the current set.

import type { GaitModel } from '../pkg/eigengait_wasm.js';
import type { ModelTables } from './tables';
import { errorText, notify } from './errors';
import { download, type ExportOf, mimeOf } from './export';
import type { ExportDialog } from './exportdialog';
import { characterFileName } from './manifest';
import type { Params } from './params';
import type { Result } from './protocol';
import type { Member } from './sets';
import type { View3D } from './view3d';

interface Deps {
  model: GaitModel;
  tables: ModelTables;
  view: View3D;
  inference: {
    show(
      p: { index: number; scores: number[]; y: number; sample: number; speed: number } | null,
    ): void;
  };
  membership: { mark(scores: number[] | null, sample: number): void };
  scatter: { pick(p: [number, number] | null): void };
  sets: { add(m: Member): boolean };
  exportDialog: ExportDialog;
  exportOf: ExportOf;
  current(): { result: Result; params: Params } | null;
  showTab(tab: string): void;
}

/** Forward speed of a gait, metres per second, from the cycle scalars at the end of its features. */
export function speedOf(features: Float32Array): number {
  const n = features.length;
  const displacement = features[n - 3],
    duration = features[n - 2];
  return duration > 0 ? Math.abs(displacement) / duration : 0;
}

export function createPicking(deps: Deps) {
  const addButton = document.getElementById('add-to-set') as HTMLButtonElement;
  const exportButton = document.getElementById('export-character') as HTMLButtonElement;
  const follow = document.getElementById('follow') as HTMLInputElement;
  let picked: { character: number; member: Member } | null = null;
  let serial = 0;

  const memberOf = (character: number, result: Result, params: Params): Member => {
    const i = deps.view.crowd.individualOf(character);
    const scores = Array.from(result.scores.subarray(i * result.dims, (i + 1) * result.dims));
    const sample = result.sample[i];
    const features = deps.model.features(Float64Array.from(scores), sample, 'winner');
    const known = result.qualityPer.find((q) => q.index === i);
    let quality: Record<string, unknown> | null = known ? known.figures : null;
    if (!quality) {
      try {
        quality = JSON.parse(
          deps.model.metricsJson(Float64Array.from(scores), sample, 'winner'),
        ) as Record<string, unknown>;
      } catch {
        quality = null;
      }
    }
    const source = sample >= 0 ? deps.tables.samples[sample] : null;
    return {
      id: `${Date.now().toString(36)}-${serial++}`,
      scores,
      sample,
      y: result.y[i],
      speed: speedOf(features),
      gait: source ? source.gait : 'none',
      source,
      params: { ...params, comps: [...params.comps] },
      quality,
    };
  };

  const pick = (character: number | null) => {
    const cur = deps.current();
    picked = null;
    if (character !== null && cur) {
      try {
        picked = { character, member: memberOf(character, cur.result, cur.params) };
      } catch (e) {
        notify(`could not read that character: ${errorText(e)}`, 'error');
      }
    }
    deps.view.crowd.highlight(picked ? picked.character : -1);
    [addButton, exportButton, follow].forEach((b) => {
      b.disabled = picked === null;
    });
    if (!picked) {
      follow.checked = false;
      deps.view.follow(null);
    } else if (follow.checked) deps.view.follow(picked.character);
    const m = picked?.member;
    deps.inference.show(
      m && picked
        ? { index: picked.character, scores: m.scores, y: m.y, sample: m.sample, speed: m.speed }
        : null,
    );
    deps.membership.mark(m ? m.scores : null, m ? m.sample : -1);
    deps.scatter.pick(m && m.scores.length >= 2 ? [m.scores[0], m.scores[1]] : null);
    if (m) deps.showTab('character');
  };

  addButton.addEventListener('click', () => {
    if (!picked) return;
    const added = deps.sets.add({ ...picked.member });
    notify(
      added ? `character ${picked.character} added to the set` : 'that gait is already in the set',
      'info',
    );
  });
  exportButton.addEventListener('click', () => {
    if (!picked) return;
    const { character, member } = picked;
    deps.exportDialog.open(`Export character ${character}`, (options) => {
      const file = deps.exportOf(member, `character ${character}`, options);
      download(
        file.bytes,
        characterFileName(member, character, file.extension),
        mimeOf(file.extension),
      );
      for (const w of file.warnings) notify(w, 'warn');
    });
  });
  follow.addEventListener('change', () =>
    deps.view.follow(follow.checked && picked ? picked.character : null),
  );

  return { pick, picked: () => picked };
}
