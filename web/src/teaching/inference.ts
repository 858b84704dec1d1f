//! Teaching view: the inference for one picked character: its scores, its membership against the
//! winning sample on each dimension, mu_j for the closest samples, Y, and the real trial behind it.
//! Every figure is the core's (GaitModel.inferenceJson); the view only picks what to show.

import { escapeHtml } from '../html';
import type { ModelTables } from '../tables';
import { COLORS, frame, gaitColor, section } from './chart';

/** The core's inference for one score vector (fuzzy::Inference, docs/CONTRACTS.md). */
export interface Inference {
  /** M_ij(x_i) (eq. 6), m x dims row-major. */
  memberships: number[];
  /** mu_j (eq. 8) per sample. */
  mu: number[];
  /** Y (eq. 9). */
  y: number;
  /** The winning sample, null when Y is 0. */
  winner: number | null;
}

/** The core's inference of a character's first `dims` scores at `alpha`. */
export type Infer = (scores: number[], alpha: number, dims: number) => Inference;

/** What the view shows of an inference: the memberships against the winner (one bar per
 *  dimension, empty without a winner), the weakest of them, and the samples of largest mu. */
export function inferenceFigures(r: Inference, dims: number) {
  const bars = r.winner === null ? [] : r.memberships.slice(r.winner * dims, (r.winner + 1) * dims);
  let lowest = 0;
  bars.forEach((m, i) => {
    if (m < bars[lowest]) lowest = i;
  });
  const closest = [...r.mu.keys()]
    .sort((a, b) => r.mu[b] - r.mu[a])
    .slice(0, 4)
    .filter((j) => r.mu[j] > 0);
  return { bars, lowest, closest };
}

export interface Picked {
  index: number;
  scores: number[];
  /** Y and winning sample as the generator (the core) computed them. */
  y: number;
  sample: number;
  speed: number;
}

export function createInference(
  parent: HTMLElement,
  t: ModelTables,
  alpha: () => number,
  infer: Infer,
) {
  const v = section(
    parent,
    'Why this character was accepted',
    'Click a character in the crowd. The bars are its membership on each component against the real sample it resembles most; the shortest bar is its fitness mu to that sample, and the best fitness over all samples is its Y. Its remaining, finer components are copied from that sample, which is why it moves like a real person.',
    'teaching-inference',
  );
  const info = document.createElement('div');
  info.className = 'inference-info';
  info.id = 'inference-info';
  info.textContent = 'No character picked yet: click one in the crowd.';
  v.root.insertBefore(info, v.canvas);
  let current: Picked | null = null;

  const draw = () => {
    if (!current) {
      frame(v.canvas, 0.5, 1.5, 0, 1, 'component', 'membership');
      return;
    }
    const p = current;
    const dims = p.scores.length;
    const r = infer(p.scores, alpha(), dims);
    const { bars, lowest, closest } = inferenceFigures(r, dims);
    const f = frame(
      v.canvas,
      0.5,
      dims + 0.5,
      0,
      1,
      'component (against the winning sample)',
      'membership M',
    );
    const bw = Math.max(2, (f.px(1) - f.px(0)) * 0.7);
    bars.forEach((m, i) => {
      f.ctx.fillStyle = i === lowest ? COLORS.mark : COLORS.walk;
      f.ctx.fillRect(f.px(i + 1) - bw / 2, f.py(m), bw, f.py(0) - f.py(m));
    });
    const src = p.sample >= 0 ? t.samples[p.sample] : null;
    // The sigma sampler rebuilds a pushed gait on the sample it was pushed from, whichever rule wins.
    const winner = r.mu.reduce((b, m, j) => (m > 0 && (b < 0 || m > r.mu[b]) ? j : b), -1);
    const origin = src !== null && winner !== p.sample;
    const rows: string[] = [
      `<b>Character ${p.index}</b>: Y = <b>${p.y.toFixed(3)}</b>, speed ${p.speed.toFixed(2)} m/s`,
      src
        ? `${origin ? 'Pushed from sample' : 'Winning sample'} ${p.sample}: <span style="color:${gaitColor(src.gait)}">${src.gait}</span>, trial ${escapeHtml(src.file)}, CMU subject ${escapeHtml(src.subject)}${origin ? ` (its finer components; the winning rule is ${winner >= 0 ? `#${winner}` : 'none, Y = 0'})` : ''}`
        : "No winning sample (Y = 0): its finer components are the mean gait's.",
      `mu_j of the closest samples: ${closest.map((j) => `#${j} ${r.mu[j].toFixed(3)}`).join(', ') || 'none above 0'}`,
      `Weakest component: PC${lowest + 1} (M = ${(bars[lowest] ?? 0).toFixed(3)})`,
      `Scores: ${p.scores.map((s) => s.toFixed(2)).join(' ')}`,
    ];
    if (Math.abs(r.y - p.y) > 1e-3)
      rows.push(`(at the current alpha = ${alpha()} its Y would be ${r.y.toFixed(3)})`);
    info.innerHTML = rows.map((x) => `<div>${x}</div>`).join('');
  };
  return {
    root: v.root,
    draw,
    show(p: Picked | null) {
      current = p;
      draw();
    },
  };
}
