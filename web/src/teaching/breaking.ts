//! Teaching view: "breaking beyond 3 sigma". Two buttons set up the paper's observation (raw
//! sigma multiples, k = 4, coloured by measured joint-range excess) and the fix (the fuzzy GA
//! at the same settings).

import type { Params } from '../params';
import { titledSection } from './chart';

/** The paper's observation: raw sigma multiples at k = 4 on the first six components. */
export const PUSH_SIGMA: Partial<Params> = {
  method: 'sigma',
  k: 4,
  comps: [0, 1, 2, 3, 4, 5],
  from: 'samples',
  color: 'range',
};

export function createBreaking(
  parent: HTMLElement,
  apply: (change: Partial<Params>) => void,
): HTMLElement {
  const { root } = titledSection(
    parent,
    'Breaking beyond 3 sigma',
    "The obvious way to make new gaits is to push a real gait's scores by k standard deviations (sigma) along a few components, keeping everything else of that gait. The first button pushes every real sample 4 sigma along PC1-PC6; the second makes the fuzzy GA's crowd at the same settings. Both colour the crowd by a measured figure, joint-range excess (teal: inside what real people do), not by Y: the plot below shows why Y alone would mislead.",
    'teaching-breaking',
  );
  const row = document.createElement('div');
  row.className = 'row';
  const button = (text: string, id: string, change: Partial<Params>) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.id = id;
    b.textContent = text;
    b.addEventListener('click', () => apply(change));
    row.appendChild(b);
  };
  button('Push 4 sigma (breaks)', 'demo-sigma', PUSH_SIGMA);
  button('Same, with the fuzzy GA', 'demo-ga', { method: 'ga', color: 'range' });
  root.append(row);
  return root;
}
