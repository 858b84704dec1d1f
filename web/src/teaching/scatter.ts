//! Teaching view: the real samples and the generated individuals on the first two principal
//! components, filling in live while the generator runs, the GA's generation 0 told apart from
//! the individuals of later generations.

import type { ModelTables } from '../tables';
import type { Progress } from '../protocol';
import { COLORS, frame, gaitColor, legend, section } from './chart';

/** What the legend says about the generated dots, from the run's own counts (short: the view is narrow). */
export function generatedLegend(
  count: number,
  firstGeneration: number | null,
  generations: number,
): Array<[string, string]> {
  if (firstGeneration === null) return [[`generated (${count})`, COLORS.generated]];
  const later = count - firstGeneration;
  const items: Array<[string, string]> = [[`gen. 0 (${firstGeneration})`, COLORS.generated]];
  const last = generations - 1;
  if (later > 0 || last > 0)
    items.push([`gen. ${last <= 1 ? '1' : `1-${last}`} (${later})`, COLORS.bred]);
  return items;
}

export function createScatter(parent: HTMLElement, t: ModelTables) {
  const v = section(
    parent,
    'Real gaits and new ones',
    'Every dot is one whole gait cycle, placed by its scores on the first two principal components. Rings are the real CMU walks and runs; small dots are the new gaits, appearing as the generator accepts them (a run often takes under a second, so they may appear at once). With the GA, light green dots (gen. 0) are the random draws of generation 0; dark green ones come from later generations (gen. 1 on), bred by crossover and mutation. When the population N is at least the target, generation 0 alone is enough: lower N in the GA panel to see breeding. The fuzzy rules only accept points near a real sample in every direction, so the new gaits fill the space around the real ones instead of wandering off.',
    'teaching-scatter',
  );
  let points = new Float64Array(1024);
  let count = 0;
  let firstGeneration: number | null = null;
  let generations = 0;
  let picked: [number, number] | null = null;
  const sx = (j: number) => t.scores[j * t.componentCount];
  const sy = (j: number) => t.scores[j * t.componentCount + (t.componentCount > 1 ? 1 : 0)];

  const draw = () => {
    let x0 = Infinity,
      x1 = -Infinity,
      y0 = Infinity,
      y1 = -Infinity;
    const grow = (x: number, y: number) => {
      x0 = Math.min(x0, x);
      x1 = Math.max(x1, x);
      y0 = Math.min(y0, y);
      y1 = Math.max(y1, y);
    };
    for (let j = 0; j < t.sampleCount; j++) grow(sx(j), sy(j));
    for (let i = 0; i < count; i++) grow(points[2 * i], points[2 * i + 1]);
    const mx = (x1 - x0) * 0.08 || 1,
      my = (y1 - y0) * 0.08 || 1;
    const f = frame(v.canvas, x0 - mx, x1 + mx, y0 - my, y1 + my, 'PC1 score', 'PC2 score');
    const { ctx } = f;
    // Samples as rings, new gaits on top: many new gaits share a sample's first two scores.
    ctx.lineWidth = 2;
    for (let j = 0; j < t.sampleCount; j++) {
      ctx.strokeStyle = gaitColor(t.samples[j].gait);
      ctx.beginPath();
      ctx.arc(f.px(sx(j)), f.py(sy(j)), 5, 0, Math.PI * 2);
      ctx.stroke();
    }
    // Generation 0's individuals come first in the accepted order; the rest are later generations'.
    const split = firstGeneration ?? count;
    for (let i = 0; i < count; i++) {
      ctx.fillStyle = i < split ? COLORS.generated : COLORS.bred;
      ctx.fillRect(f.px(points[2 * i]) - 1.5, f.py(points[2 * i + 1]) - 1.5, 3, 3);
    }
    if (picked) {
      ctx.strokeStyle = COLORS.mark;
      ctx.lineWidth = 2.5;
      ctx.beginPath();
      ctx.arc(f.px(picked[0]), f.py(picked[1]), 8, 0, Math.PI * 2);
      ctx.stroke();
    }
    legend(f, [
      ['walk', COLORS.walk],
      ['run', COLORS.run],
      ...generatedLegend(count, firstGeneration, generations),
    ]);
  };

  let queued = false;
  const redrawSoon = () => {
    if (queued) return;
    queued = true;
    requestAnimationFrame(() => {
      queued = false;
      draw();
    });
  };

  return {
    root: v.root,
    draw,
    clear() {
      count = 0;
      firstGeneration = null;
      generations = 0;
      redrawSoon();
    },
    /** Appends a progress message's interleaved (PC1, PC2) pairs. */
    add(p: Pick<Progress, 'newPoints' | 'firstGeneration' | 'generations'>) {
      const newPoints = p.newPoints;
      firstGeneration = p.firstGeneration;
      generations = p.generations;
      const n = newPoints.length / 2;
      if ((count + n) * 2 > points.length) {
        const bigger = new Float64Array(Math.max(points.length * 2, (count + n) * 2));
        bigger.set(points.subarray(0, count * 2));
        points = bigger;
      }
      points.set(newPoints, count * 2);
      count += n;
      redrawSoon();
    },
    get count() {
      return count;
    },
    pick(p: [number, number] | null) {
      picked = p;
      redrawSoon();
    },
  };
}
