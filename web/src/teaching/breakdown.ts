//! Teaching view: where pushing a real gait breaks, measured. The real samples are pushed k
//! sigma along the chosen components (the core's sigma sampler, each keeping its own higher
//! components); for k = 0..5 the view plots Y and the measured naturalness figures (joint-range
//! excess, ground penetration, foot sliding) against the band of the real samples themselves,
//! and says in words what the numbers show. Y falls as 1 - k / alpha by construction; the
//! figures say when the motion itself leaves what real people do.

import type { Params } from '../params';
import {
  FIGURES,
  measureMany,
  type Band,
  type FigureName,
  type MetricsModel,
} from '../views/naturalness';
import { individualOf } from '../views/compare';
import { COLORS, frame, titledSection } from './chart';

export interface SigmaModel extends MetricsModel {
  /** A finished sigma run: scores (count x dims), base sample and Y per individual. */
  sigmaRun(p: Record<string, unknown>): {
    scores: Float64Array;
    sample: Int32Array;
    y: Float64Array;
  };
}

/** k values measured, sigma units. */
export const KS = [0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5];
/** Gaits measured at each k, spread through the run. */
const PER_K = 12;

export interface Curve {
  k: number;
  y: number;
  figures: Record<FigureName, number>;
}

const NAMES = Object.keys(FIGURES) as FigureName[];

/** Mean Y and mean figures of the sigma sampler at each k (null when superseded). */
export async function measureCurve(
  model: SigmaModel,
  p: Params,
  stale: () => boolean,
): Promise<Curve[] | null> {
  const out: Curve[] = [];
  for (const k of KS) {
    const run = model.sigmaRun({
      method: 'sigma',
      target: 100000,
      seed: p.seed,
      alpha: p.alpha,
      dims: p.dims,
      sigma_k: k,
      sigma_components: p.comps,
      sigma_from: 'samples',
    });
    const n = run.y.length;
    const pick = Array.from({ length: Math.min(PER_K, n) }, (_, c) =>
      Math.floor(((c + 0.5) * n) / Math.min(PER_K, n)),
    );
    const figs = await measureMany(
      model,
      pick.length,
      (c) => individualOf({ ...run, dims: p.dims }, pick[c]),
      stale,
    );
    if (!figs) return null;
    const mean = (f: (r: Record<string, number>) => number) =>
      figs.reduce((s, r) => s + f(r), 0) / Math.max(1, figs.length);
    out.push({
      k,
      y: run.y.reduce((s, v) => s + v, 0) / Math.max(1, n),
      figures: Object.fromEntries(
        NAMES.map((nm) => [nm, mean((r) => r[FIGURES[nm].key])]),
      ) as Record<FigureName, number>,
    });
  }
  return out;
}

/** The first k at which a figure's mean leaves the data's band, or null. */
export function leavesBand(curve: Curve[], name: FigureName, band: Band): number | null {
  return curve.find((c) => c.figures[name] > band[1])?.k ?? null;
}

/** Plain sentences of what the measured curve shows. */
export function describeBreakdown(
  curve: Curve[],
  bands: Record<FigureName, Band>,
  p: Params,
): string {
  const at = (k: number) => curve.find((c) => c.k === k);
  const range = FIGURES.range;
  const steps = [1, 2, 3, 4, 5]
    .map((k) => at(k))
    .filter((c): c is Curve => !!c)
    .map((c) => `${c.figures.range.toFixed(0)}`)
    .join(' / ');
  const yZero = curve.find((c) => c.y < 0.05)?.k;
  const out: string[] = [
    `Measured on ${PER_K} real gaits pushed along component${p.comps.length > 1 ? 's' : ''} ${p.comps.map((c) => c + 1).join(', ')} at each k: the ${range.label} grows smoothly, ${steps} ${range.unit} for k = 1..5 (the real samples: up to ${bands.range[1].toFixed(1)} ${range.unit}).`,
  ];
  // Where each figure's mean first leaves the band of the real samples (5th-95th percentile).
  const where = NAMES.map((n) => {
    const k = leavesBand(curve, n, bands[n]);
    return k === null
      ? `${FIGURES[n].label} stays inside it up to k = 5`
      : `${FIGURES[n].label} at k = ${k}`;
  });
  out.push(`Leaving the real samples' band: ${where.join('; ')}.`);
  out.push(
    yZero !== undefined
      ? `Y is near 0 from k = ${yZero}: at alpha = ${p.alpha} a rule's membership falls as 1 − k/alpha, so Y reports "unlike every sample", not where the motion breaks; colour by a measured figure to see that.`
      : `Y stays above 0 up to k = 5 at alpha = ${p.alpha}.`,
  );
  return out.join(' ');
}

export function createBreakdown(
  parent: HTMLElement,
  model: SigmaModel,
  bands: () => Promise<Record<FigureName, Band>>,
  params: () => Params,
  /** Measuring waits for this (the page's first crowd on screen): its sigma runs and gaits run
   *  on the page's thread and would otherwise delay the worker's start and the first frame. */
  after: Promise<unknown> = Promise.resolve(),
) {
  const { root, text } = titledSection(
    parent,
    'Where the motion breaks, measured',
    'Measuring the pushed gaits…',
    'teaching-breakdown',
  );
  text.id = 'breakdown-text';
  // Four small plots side by side in two rows: Y, then each measured figure.
  const grid = document.createElement('div');
  grid.className = 'breakdown-grid';
  const canvases = [0, 1, 2, 3].map(() => {
    const c = document.createElement('canvas');
    c.className = 'plot small';
    grid.appendChild(c);
    return c;
  });
  const caption = document.createElement('p');
  caption.className = 'muted';
  caption.textContent =
    "Red: the pushed gaits' mean at each k. Shaded: the real samples' own band (5th to 95th percentile). Dashed: the k set in the panel.";
  root.append(grid, caption);
  let curve: Curve[] | null = null;
  let bandValues: Record<FigureName, Band> | null = null;
  let key = '';
  let serial = 0;

  const draw = () => {
    if (!curve || !bandValues || grid.clientWidth === 0) return;
    const c0 = curve;
    const panels: Array<{ title: string; v: (c: Curve) => number; band: Band; unit: string }> = [
      { title: 'Y', v: (c) => c.y, band: [1, 1], unit: '' },
      ...NAMES.map((n) => ({
        title: FIGURES[n].short,
        v: (c: Curve) => c.figures[n],
        band: (bandValues as Record<FigureName, Band>)[n],
        unit: FIGURES[n].unit,
      })),
    ];
    panels.forEach((panel, i) => {
      const top = Math.max(...c0.map(panel.v), panel.band[1]) * 1.1 || 1;
      const f = frame(
        canvases[i],
        0,
        5,
        0,
        top,
        'k (sigmas)',
        `${panel.title}${panel.unit ? ` (${panel.unit})` : ''}`,
      );
      // The real samples' own band (5th to 95th percentile), at least a line thick.
      f.ctx.fillStyle = 'rgba(26, 153, 140, 0.25)';
      const y1 = f.py(panel.band[1]);
      f.ctx.fillRect(f.left, y1 - 1, f.right - f.left, Math.max(3, f.py(panel.band[0]) - y1));
      f.ctx.strokeStyle = COLORS.mark;
      f.ctx.lineWidth = 2;
      f.ctx.beginPath();
      c0.forEach((c, j) => {
        if (j === 0) f.ctx.moveTo(f.px(c.k), f.py(panel.v(c)));
        else f.ctx.lineTo(f.px(c.k), f.py(panel.v(c)));
      });
      f.ctx.stroke();
      const k = params().k;
      f.ctx.strokeStyle = COLORS.walk;
      f.ctx.setLineDash([4, 3]);
      f.ctx.beginPath();
      f.ctx.moveTo(f.px(k), f.top);
      f.ctx.lineTo(f.px(k), f.bottom);
      f.ctx.stroke();
      f.ctx.setLineDash([]);
    });
  };

  const refresh = () => {
    const p = params();
    const next = JSON.stringify([p.alpha, p.dims, p.comps, p.seed]);
    if (next === key) {
      draw();
      return;
    }
    key = next;
    const mine = ++serial;
    text.textContent = 'Measuring the pushed gaits…';
    void (async () => {
      await after;
      if (mine !== serial) return;
      bandValues = await bands();
      const c = await measureCurve(model, p, () => mine !== serial);
      if (!c || mine !== serial) return;
      curve = c;
      text.textContent = describeBreakdown(c, bandValues, p);
      draw();
    })().catch((e: unknown) => {
      text.textContent = `The breakdown could not be measured: ${e instanceof Error ? e.message : String(e)}`;
    });
  };
  return { draw: refresh, curve: () => curve, root };
}
