//! Teaching view: the scree plot, how much of the gaits' variation each principal component holds.

import { COLORS, frame, legend, section } from './chart';

export function createScree(parent: HTMLElement, explained: number[], dims: () => number) {
  const v = section(
    parent,
    'How many directions does walking need?',
    'Each real gait cycle is 64 frames of joint angles, thousands of numbers. Principal component analysis finds the few directions in which the real cycles differ most. Each bar is the share of all the variation one direction explains; the line adds them up. The generator varies the first "dims" of them (darker bars) and borrows the rest from a real sample.',
    'teaching-scree',
  );
  const draw = () => {
    // The tail of tiny components would squeeze the bars that matter; show a few past `dims`.
    const n = Math.min(explained.length, Math.max(30, dims() + 10));
    const f = frame(v.canvas, 0.5, n + 0.5, 0, 1, 'principal component', 'share of variance');
    const bw = Math.max(1, (f.px(1) - f.px(0)) * 0.7);
    let cum = 0;
    f.ctx.strokeStyle = COLORS.mark;
    f.ctx.lineWidth = 2;
    f.ctx.beginPath();
    explained.slice(0, n).forEach((e, i) => {
      f.ctx.fillStyle = i < dims() ? COLORS.walk : '#b9cbe3';
      f.ctx.fillRect(f.px(i + 1) - bw / 2, f.py(e), bw, f.py(0) - f.py(e));
      cum += e;
      if (i === 0) f.ctx.moveTo(f.px(i + 1), f.py(cum));
      else f.ctx.lineTo(f.px(i + 1), f.py(cum));
    });
    f.ctx.stroke();
    legend(f, [
      ['varied', COLORS.walk],
      ['from a sample', '#b9cbe3'],
      ['cumulative', COLORS.mark],
    ]);
  };
  return { draw, root: v.root };
}
