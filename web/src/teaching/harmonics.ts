//! Teaching view: one joint's trajectory over the gait cycle beside its first harmonics, and
//! how many harmonics the loaded model keeps (a Fourier model keeps H, the time model all 32).
//! The numbers come from the core (GaitModel.spectrumJson); this file only draws them.

import { COLORS, frame, labelledSelect, legend, section } from './chart';

/** Harmonics drawn as separate curves (0 is the mean level). */
const FIRST = 4;
/** Bars in the amplitude chart (harmonics 0..BARS-1); walking has little above 12. */
const BARS = 17;
const CURVE_COLORS = ['#8a8f98', '#2f7fd8', '#1e9650', '#e8772e'];

interface Spectrum {
  values: number[];
  amplitudes: number[];
  harmonics: number[][];
  kind: string;
  kept: number | null;
}

/** Per-frame channel names: the root's position and rotation, then each joint's rotation. */
function channelNames(joints: string[]): string[] {
  const out = ['x', 'y', 'z'].map((a) => `${joints[0]} position ${a} (m)`);
  joints.forEach((j) => {
    for (const a of ['x', 'y', 'z']) out.push(`${j} rotation ${a} (rad)`);
  });
  return out;
}

/** `spectrum(channel, first, individual)`: the core's JSON for the mean gait (individual null)
 *  or a picked individual's cycle (its scores and winning sample, -1 for none). */
export type SpectrumOf = (
  channel: number,
  first: number,
  individual: { scores: number[]; sample: number } | null,
) => string;

export function createHarmonics(parent: HTMLElement, joints: string[], spectrum: SpectrumOf) {
  const v = section(
    parent,
    'A gait cycle as a sum of waves',
    'A gait cycle repeats, so each joint angle over the cycle is a periodic curve, and any periodic curve is a sum of sine waves: a mean level, one wave per cycle (harmonic 1), two per cycle (harmonic 2), and so on. The top plot shows one channel of the mean gait, or of the picked character (black), and its first harmonics; the bars show how big each harmonic is. A Fourier model keeps only the first H harmonics of every channel and runs the PCA on their coefficients: fewer numbers, loops that close by construction, and a cycle that can be sampled at any frame rate.',
    'teaching-harmonics',
  );
  const select = labelledSelect(v.controls, 'channel', 'harmonics-channel');
  const names = channelNames(joints);
  select.replaceChildren(...names.map((n, i) => new Option(n, String(i))));
  // The left knee's flexion: a large, clearly two-humped curve.
  const knee = names.indexOf('LeftLeg rotation x (rad)');
  select.value = String(Math.max(knee, 0));
  const kept = document.createElement('p');
  kept.id = 'harmonics-kept';
  v.controls.append(kept);
  const bars = document.createElement('canvas');
  bars.className = 'plot';
  v.root.appendChild(bars);

  let picked: { scores: number[]; sample: number } | null = null;
  const draw = () => {
    const s = JSON.parse(spectrum(Number(select.value), FIRST, picked)) as Spectrum;
    v.root.dataset.showing = picked ? 'picked' : 'mean';
    kept.textContent =
      s.kept === null
        ? `Loaded model: ${s.kind}. It keeps wavelet levels, not harmonics: each level halves the time scale it can hold.`
        : `Loaded model: ${s.kind}. It keeps harmonics 1-${s.kept}${s.kept === 32 ? ', every one 64 frames can hold.' : '; the grey bars are what it drops.'}`;
    const all = [...s.values, ...s.harmonics.flat()];
    const lo = Math.min(...all),
      hi = Math.max(...all);
    const pad = (hi - lo) * 0.08 || 0.01;
    const f = frame(v.canvas, 0, 63, lo - pad, hi + pad, 'frame of the cycle', 'value');
    const curve = (ys: number[], color: string, width: number) => {
      f.ctx.strokeStyle = color;
      f.ctx.lineWidth = width;
      f.ctx.beginPath();
      ys.forEach((y, i) => {
        if (i === 0) f.ctx.moveTo(f.px(i), f.py(y));
        else f.ctx.lineTo(f.px(i), f.py(y));
      });
      f.ctx.stroke();
    };
    s.harmonics.forEach((h, i) => {
      curve(h, CURVE_COLORS[i % CURVE_COLORS.length], 1.5);
    });
    curve(s.values, COLORS.text, 2.5);
    legend(f, [
      [picked ? 'picked' : 'mean gait', COLORS.text],
      ...s.harmonics.map((_, i): [string, string] => [
        i === 0 ? 'level' : `h${i}`,
        CURVE_COLORS[i % CURVE_COLORS.length],
      ]),
    ]);
    const amp = s.amplitudes.slice(0, BARS);
    const top = Math.max(...amp.slice(1), 1e-9);
    const g = frame(bars, -0.5, BARS - 0.5, 0, top * 1.1, 'harmonic', 'amplitude');
    const bw = (g.px(1) - g.px(0)) * 0.7;
    amp.forEach((a, h) => {
      const inModel = s.kept === null || h <= s.kept;
      g.ctx.fillStyle = inModel ? COLORS.walk : '#c9ced6';
      // The mean level is usually far larger than the waves; clip its bar at the top.
      const y = Math.min(a, top * 1.1);
      g.ctx.fillRect(g.px(h) - bw / 2, g.py(y), bw, g.py(0) - g.py(y));
    });
    if (s.kept !== null && s.kept < BARS - 1) {
      g.ctx.strokeStyle = COLORS.mark;
      g.ctx.lineWidth = 2;
      g.ctx.beginPath();
      g.ctx.moveTo(g.px(s.kept + 0.5), g.top);
      g.ctx.lineTo(g.px(s.kept + 0.5), g.bottom);
      g.ctx.stroke();
    }
    legend(g, [
      ['kept by the model', COLORS.walk],
      ['dropped', '#c9ced6'],
    ]);
  };
  select.addEventListener('change', draw);
  /** Follows a picked character (its scores and winning sample), or the mean gait for null. */
  const mark = (scores: number[] | null, sample: number) => {
    picked = scores ? { scores, sample } : null;
    draw();
  };
  return { draw, mark, root: v.root };
}
