//! The paper's evaluation function (eqs. 6-9) in plain TypeScript, for the teaching views only:
//! the triangles of one dimension and one individual's memberships against each rule. The crowd
//! itself is judged by the core in WebAssembly; a test checks that both agree.

import type { ModelTables } from './tables';

/** M_ij(x): 1 at the sample's score a, falling linearly to 0 at a +- alpha * sigma (eq. 6). */
export function membership(x: number, a: number, alpha: number, sigma: number): number {
  const w = alpha * sigma;
  if (!(w > 0)) return x === a ? 1 : 0;
  return Math.max(0, 1 - Math.abs(x - a) / w);
}

export interface Inference {
  /** mu_j = min_i M_ij(x_i) per sample j (eq. 8). */
  mu: Float64Array;
  /** Y = max_j mu_j (eq. 9). */
  y: number;
  /** The sample with the largest mu_j, or -1 when Y is 0. */
  winner: number;
  /** M_i,winner(x_i) per dimension i (empty when there is no winner). */
  winnerMemberships: Float64Array;
}

/** Max-min inference of an individual's first `dims` scores against every sample's rule. */
export function infer(
  t: ModelTables,
  x: ArrayLike<number>,
  alpha: number,
  dims: number,
): Inference {
  const mu = new Float64Array(t.sampleCount);
  let y = 0;
  let winner = -1;
  for (let j = 0; j < t.sampleCount; j++) {
    let m = 1;
    for (let i = 0; i < dims && m > 0; i++)
      m = Math.min(m, membership(x[i], t.scores[j * t.componentCount + i], alpha, t.sigma[i]));
    mu[j] = m;
    if (m > y) {
      y = m;
      winner = j;
    }
  }
  const winnerMemberships = new Float64Array(winner < 0 ? 0 : dims);
  for (let i = 0; i < winnerMemberships.length; i++) {
    winnerMemberships[i] = membership(
      x[i],
      t.scores[winner * t.componentCount + i],
      alpha,
      t.sigma[i],
    );
  }
  return { mu, y, winner, winnerMemberships };
}
