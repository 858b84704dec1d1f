//! The crowd-quality box over the scene: the core's naturalness figures (foot skating,
//! penetration, joint range...) averaged over a sample of the crowd, and the run's report.

import type { Result } from './protocol';
import type { Params } from './params';
import { escapeHtml } from './html';

function fmt(v: number): string {
  if (v === 0) return '0';
  const a = Math.abs(v);
  return a >= 1000 || a < 0.001 ? v.toExponential(2) : v.toPrecision(3);
}

/** "foot_skating.mean_m" -> "foot skating mean (m)": the core's unit suffixes made readable. */
export function figureLabel(key: string): string {
  const units: Record<string, string> = {
    m: 'm',
    cm: 'cm',
    mm: 'mm',
    deg: '°',
    rad: 'rad',
    s: 's',
    m_per_s: 'm/s',
    fraction: 'fraction',
    frac: 'fraction',
    pct: '%',
  };
  const parts = key.replace(/\./g, ' ').split('_');
  let unit = '';
  for (const [suffix, u] of Object.entries(units).sort((a, b) => b[0].length - a[0].length)) {
    const tail = suffix.split('_');
    if (parts.length > tail.length && parts.slice(-tail.length).join('_') === suffix) {
      unit = ` (${u})`;
      parts.splice(-tail.length);
      break;
    }
  }
  return parts.join(' ') + unit;
}

/** What ran and, for the GA, how many generations it took and why (plain words for the box). */
export function runSummary(count: number, report: Record<string, unknown>, p: Params): string {
  if (p.method === 'sigma') return `raw sigma multiples, k = ${p.k}: ${count} gaits`;
  if (p.method === 'direct')
    return `direct sampler: ${count} gaits (no generations: it draws inside the rules directly)`;
  const g = Number(report.generations);
  if (!Number.isFinite(g)) return `fuzzy GA: ${count} gaits`;
  if (g === 1)
    return `fuzzy GA: ${count} gaits, all from generation 0 (its N = ${p.population} draws were enough for the target)`;
  return `fuzzy GA: ${count} gaits over ${g} generations (N = ${p.population})`;
}

/** How far the new gaits are from the real gait each resembles most, when the core reports it. */
function closenessLine(report: Record<string, unknown>): string {
  const d = report.mean_distance_to_winner,
    c = report.copy_share;
  if (typeof d !== 'number' || typeof c !== 'number') return '';
  return `<div>from their winning real gait: ${d.toFixed(2)} σ on average, ${(100 * c).toFixed(1)}% of genes copied</div>`;
}

/** The quality box's title line, which stays in view when the box is folded (presentation). */
export function titleLine(report: Record<string, unknown>, p: Params): string {
  const g = Number(report.generations);
  if (p.method === 'sigma') return `Crowd quality · sigma k = ${p.k}`;
  if (p.method === 'direct') return 'Crowd quality · direct sampler';
  return Number.isFinite(g)
    ? `Crowd quality · GA, ${g} generation${g === 1 ? '' : 's'}`
    : 'Crowd quality';
}

export function showQuality(r: Result, p: Params): void {
  const title = document.querySelector('#quality summary');
  if (title) title.textContent = titleLine(r.report, p);
  const body = document.getElementById('quality-body') as HTMLElement;
  const rows = Object.entries(r.quality).map(
    ([k, v]) => `<tr><td>${figureLabel(k)}</td><td class="v">${fmt(v)}</td></tr>`,
  );
  const yMean = r.y.length ? r.y.reduce((s, v) => s + v, 0) / r.y.length : 0;
  const yMin = r.y.length ? r.y.reduce((s, v) => Math.min(s, v), 1) : 0;
  body.innerHTML =
    `<div>${escapeHtml(runSummary(r.y.length, r.report, p))}</div>` +
    closenessLine(r.report) +
    `<div>Y mean ${yMean.toFixed(2)}, lowest ${yMin.toFixed(2)} (0: unlike any real gait)</div>` +
    (p.color !== 'variety'
      ? '<div class="y-legend">red <span class="swatch"></span> teal</div>'
      : '') +
    (r.qualityError
      ? `<div class="bad">quality figures unavailable: ${escapeHtml(r.qualityError)}</div>`
      : `<table id="quality-table">${rows.join('')}</table><div class="muted">mean over ${r.qualityCount} gaits of the crowd</div>`);
}
