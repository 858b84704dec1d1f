//! Teaching view: the membership functions of one chosen dimension at the current alpha, one
//! triangle per real sample, with the picked individual's score marked.

import type { ModelTables } from '../tables';
import { COLORS, frame, gaitColor, labelledSelect, legend, section } from './chart';
import type { Infer } from './inference';

export function createMembership(
  parent: HTMLElement,
  t: ModelTables,
  alpha: () => number,
  dims: () => number,
  infer: Infer,
) {
  const v = section(
    parent,
    'How natural is a score? The fuzzy rules',
    'Each real sample becomes a rule: "a new gait is like this sample if every score is close to the sample\'s". On one component, "close" is a triangle centred on the sample\'s score, alpha standard deviations wide on each side. A new gait\'s fitness to a sample is its smallest membership over all components, and its Y is its best fitness over all samples. Raising alpha widens the triangles and lets more unusual gaits in.',
    'teaching-membership',
  );
  const select = labelledSelect(v.controls, 'component', 'membership-dim');
  let marked: number[] | null = null;
  let winner = -1;

  const fillOptions = () => {
    const n = Math.min(dims(), t.componentCount);
    const keep = Math.min(Number(select.value) || 0, n - 1);
    select.replaceChildren(
      ...Array.from({ length: n }, (_, i) => new Option(`PC${i + 1}`, String(i))),
    );
    select.value = String(keep);
  };

  const draw = () => {
    if (select.options.length !== Math.min(dims(), t.componentCount)) fillOptions();
    const i = Number(select.value) || 0;
    const w = alpha() * t.sigma[i];
    let lo = Infinity,
      hi = -Infinity;
    for (let j = 0; j < t.sampleCount; j++) {
      const a = t.scores[j * t.componentCount + i];
      lo = Math.min(lo, a - w);
      hi = Math.max(hi, a + w);
    }
    if (marked) {
      lo = Math.min(lo, marked[i] - w * 0.1);
      hi = Math.max(hi, marked[i] + w * 0.1);
    }
    const f = frame(
      v.canvas,
      lo,
      hi,
      0,
      1.08,
      `PC${i + 1} score (sigma = ${t.sigma[i].toPrecision(3)})`,
      'membership M',
    );
    const { ctx } = f;
    for (let j = 0; j < t.sampleCount; j++) {
      const a = t.scores[j * t.componentCount + i];
      ctx.strokeStyle = gaitColor(t.samples[j].gait);
      ctx.globalAlpha = j === winner ? 1 : 0.45;
      ctx.lineWidth = j === winner ? 3 : 1.2;
      ctx.beginPath();
      ctx.moveTo(f.px(a - w), f.py(0));
      ctx.lineTo(f.px(a), f.py(1));
      ctx.lineTo(f.px(a + w), f.py(0));
      ctx.stroke();
    }
    ctx.globalAlpha = 1;
    if (marked) {
      const x = marked[i];
      ctx.strokeStyle = COLORS.mark;
      ctx.lineWidth = 2;
      ctx.setLineDash([5, 4]);
      ctx.beginPath();
      ctx.moveTo(f.px(x), f.py(0));
      ctx.lineTo(f.px(x), f.py(1.08));
      ctx.stroke();
      ctx.setLineDash([]);
      if (winner >= 0 && i < marked.length) {
        // The core's M against the winning sample at the current alpha (the triangle drawn).
        const mv = infer(marked, alpha(), marked.length).memberships[winner * marked.length + i];
        ctx.fillStyle = COLORS.mark;
        ctx.beginPath();
        ctx.arc(f.px(x), f.py(mv), 5, 0, Math.PI * 2);
        ctx.fill();
      }
    }
    legend(f, [
      ['walk sample', COLORS.walk],
      ['run sample', COLORS.run],
      ['picked', COLORS.mark],
    ]);
  };
  select.addEventListener('change', draw);
  return {
    root: v.root,
    draw,
    /** Marks an individual's scores (and its winning sample's triangle), or clears the mark. */
    mark(scores: number[] | null, winningSample: number) {
      marked = scores;
      winner = winningSample;
      draw();
    },
  };
}
