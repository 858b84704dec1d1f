// What the inference view picks out of the core's inference (teaching-agreement.test.ts runs it
// on the real module).
import { describe, expect, it } from 'vitest';
import { inferenceFigures } from '../../web/src/teaching/inference';

describe("the inference view's figures", () => {
  it("takes the winner's row of memberships, its weakest, and the samples of largest mu", () => {
    // Two dimensions, three samples; sample 1 wins with Y = min(0.75, 0.5).
    const r = { memberships: [0, 0.2, 0.75, 0.5, 0.4, 0.1], mu: [0, 0.5, 0.1], y: 0.5, winner: 1 };
    expect(inferenceFigures(r, 2)).toEqual({ bars: [0.75, 0.5], lowest: 1, closest: [1, 2] });
    const none = { memberships: [0, 0, 0, 0], mu: [0, 0], y: 0, winner: null };
    expect(inferenceFigures(none, 2)).toEqual({ bars: [], lowest: 0, closest: [] });
  });
});
