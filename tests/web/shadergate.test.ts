// The shader gate: opens once every program reports its link done, stops asking while the
// WebGL context is lost and compiles again when it is restored, and opens after its wait anyway.
import type * as THREE from 'three';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { openWhenLinked } from '../../web/src/shadergate';

/** A renderer with one program whose link is done when `linked` says, on a canvas that can
 *  lose its context; counts the questions asked. */
function fakeRenderer() {
  const canvas = new EventTarget();
  const state = { linked: false, lost: false, asked: 0 };
  const program = {
    isReady: () => {
      state.asked++;
      return state.linked;
    },
  };
  const renderer = {
    domElement: canvas,
    info: { programs: [program] },
    getContext: () => ({ isContextLost: () => state.lost }),
  } as unknown as THREE.WebGLRenderer;
  return { renderer, canvas, state };
}

describe('openWhenLinked', () => {
  beforeEach(() => {
    vi.useFakeTimers();
  });
  afterEach(() => {
    vi.useRealTimers();
  });

  it('opens when the programs are linked, not before', () => {
    const { renderer, state } = fakeRenderer();
    const open = vi.fn();
    const compile = vi.fn();
    openWhenLinked(renderer, compile, open, 3000);
    expect(compile).toHaveBeenCalledTimes(1);
    vi.advanceTimersByTime(100);
    expect(open).not.toHaveBeenCalled();
    state.linked = true;
    vi.advanceTimersByTime(10);
    expect(open).toHaveBeenCalledTimes(1);
    vi.advanceTimersByTime(5000);
    expect(open).toHaveBeenCalledTimes(1);
  });

  it('stops polling while the context is lost and compiles again when it is restored', () => {
    const { renderer, canvas, state } = fakeRenderer();
    const open = vi.fn();
    const compile = vi.fn();
    openWhenLinked(renderer, compile, open, 3000);
    vi.advanceTimersByTime(50);
    state.lost = true;
    canvas.dispatchEvent(new Event('webglcontextlost'));
    const asked = state.asked;
    vi.advanceTimersByTime(1000);
    expect(state.asked).toBe(asked);
    state.lost = false;
    state.linked = true;
    canvas.dispatchEvent(new Event('webglcontextrestored'));
    expect(compile).toHaveBeenCalledTimes(2);
    expect(open).toHaveBeenCalledTimes(1);
  });

  it('opens after its wait when a program never reports, and then stops asking', () => {
    const { renderer, state } = fakeRenderer();
    const open = vi.fn();
    openWhenLinked(renderer, () => {}, open, 3000);
    vi.advanceTimersByTime(2990);
    expect(open).not.toHaveBeenCalled();
    vi.advanceTimersByTime(20);
    expect(open).toHaveBeenCalledTimes(1);
    const asked = state.asked;
    vi.advanceTimersByTime(1000);
    expect(state.asked).toBe(asked);
  });
});
