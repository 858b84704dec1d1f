//! A small 2D-canvas plot frame shared by the teaching views: sharp on high-DPI projectors, with
//! labelled axes and data-to-pixel mappings. (Plain canvas rather than uPlot: the views are a bar
//! chart, a scatter and a set of triangles, which uPlot's line-series model does not fit well.)

export const COLORS = {
  walk: '#2f7fd8',
  run: '#e8772e',
  other: '#8a8f98',
  generated: 'rgba(30, 150, 80, 0.75)',
  bred: 'rgba(10, 80, 40, 0.85)',
  mark: '#d62f4b',
  axis: '#444',
  grid: '#e4e6ea',
  text: '#222',
};

export function gaitColor(gait: string): string {
  return gait === 'walk' ? COLORS.walk : gait === 'run' ? COLORS.run : COLORS.other;
}

export interface Frame {
  ctx: CanvasRenderingContext2D;
  /** Data x to pixel x, data y to pixel y (y up). */
  px(x: number): number;
  py(y: number): number;
  left: number;
  right: number;
  top: number;
  bottom: number;
}

/** Resizes the canvas to its CSS box at the device's pixel ratio and returns a cleared context. */
export function prepare(canvas: HTMLCanvasElement): {
  ctx: CanvasRenderingContext2D;
  w: number;
  h: number;
} {
  const ratio = Math.min(3, window.devicePixelRatio || 1);
  const w = Math.max(200, canvas.clientWidth || 360);
  const h = Math.max(140, canvas.clientHeight || 220);
  if (canvas.width !== Math.round(w * ratio)) canvas.width = Math.round(w * ratio);
  if (canvas.height !== Math.round(h * ratio)) canvas.height = Math.round(h * ratio);
  const ctx = canvas.getContext('2d') as CanvasRenderingContext2D;
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  ctx.clearRect(0, 0, w, h);
  ctx.font = '13px system-ui, sans-serif';
  return { ctx, w, h };
}

function ticks(lo: number, hi: number, n: number): number[] {
  const raw = (hi - lo) / n;
  const mag = 10 ** Math.floor(Math.log10(raw || 1));
  const step = [1, 2, 5, 10].map((s) => s * mag).find((s) => s >= raw) ?? mag * 10;
  const out: number[] = [];
  for (let t = Math.ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step)
    out.push(+t.toPrecision(12));
  return out;
}

/** Draws grid, axes, tick labels and axis titles for data ranges [x0, x1] x [y0, y1]. */
export function frame(
  canvas: HTMLCanvasElement,
  x0: number,
  x1: number,
  y0: number,
  y1: number,
  xTitle: string,
  yTitle: string,
): Frame {
  const { ctx, w, h } = prepare(canvas);
  const left = 48,
    right = w - 10,
    top = 10,
    bottom = h - 36;
  const px = (x: number) => left + ((x - x0) / (x1 - x0 || 1)) * (right - left);
  const py = (y: number) => bottom - ((y - y0) / (y1 - y0 || 1)) * (bottom - top);
  ctx.strokeStyle = COLORS.grid;
  ctx.fillStyle = COLORS.text;
  ctx.lineWidth = 1;
  ctx.textAlign = 'center';
  for (const t of ticks(x0, x1, 6)) {
    ctx.beginPath();
    ctx.moveTo(px(t), top);
    ctx.lineTo(px(t), bottom);
    ctx.stroke();
    ctx.fillText(String(t), px(t), bottom + 14);
  }
  ctx.textAlign = 'right';
  for (const t of ticks(y0, y1, 4)) {
    ctx.beginPath();
    ctx.moveTo(left, py(t));
    ctx.lineTo(right, py(t));
    ctx.stroke();
    ctx.fillText(String(t), left - 4, py(t) + 4);
  }
  ctx.strokeStyle = COLORS.axis;
  ctx.strokeRect(left, top, right - left, bottom - top);
  ctx.textAlign = 'center';
  ctx.fillText(xTitle, (left + right) / 2, h - 6);
  ctx.save();
  ctx.translate(12, (top + bottom) / 2);
  ctx.rotate(-Math.PI / 2);
  ctx.fillText(yTitle, 0, 0);
  ctx.restore();
  return { ctx, px, py, left, right, top, bottom };
}

/** A legend row of coloured swatches at the top right of a frame. */
export function legend(f: Frame, items: Array<[string, string]>): void {
  const { ctx } = f;
  ctx.textAlign = 'left';
  let x = f.right - 8 - items.reduce((s, [label]) => s + ctx.measureText(label).width + 26, 0);
  for (const [label, color] of items) {
    ctx.fillStyle = color;
    ctx.fillRect(x, f.top + 6, 10, 10);
    ctx.fillStyle = COLORS.text;
    ctx.fillText(label, x + 14, f.top + 15);
    x += ctx.measureText(label).width + 26;
  }
}

/** Creates a teaching view's titled section with its explanatory text, appended to `parent`;
 * the caller appends what the view shows. */
export function titledSection(
  parent: HTMLElement,
  title: string,
  text: string,
  id: string,
): { root: HTMLElement; text: HTMLParagraphElement } {
  const root = document.createElement('section');
  root.className = 'view';
  root.id = id;
  const h = document.createElement('h3');
  h.textContent = title;
  const p = document.createElement('p');
  p.textContent = text;
  root.append(h, p);
  parent.appendChild(root);
  return { root, text: p };
}

/** Creates a titled section with its explanatory text and a canvas, appended to `parent`. */
export function section(
  parent: HTMLElement,
  title: string,
  text: string,
  id: string,
): { root: HTMLElement; canvas: HTMLCanvasElement; controls: HTMLElement } {
  const { root } = titledSection(parent, title, text, id);
  const controls = document.createElement('div');
  controls.className = 'view-controls';
  const canvas = document.createElement('canvas');
  canvas.className = 'plot';
  root.append(controls, canvas);
  return { root, canvas, controls };
}

/** A labelled <select> in a view's control row ("component [PC1 v]"); options are the caller's. */
export function labelledSelect(controls: HTMLElement, text: string, id: string): HTMLSelectElement {
  const label = document.createElement('label');
  label.textContent = `${text} `;
  const select = document.createElement('select');
  select.id = id;
  label.appendChild(select);
  controls.appendChild(label);
  return select;
}
