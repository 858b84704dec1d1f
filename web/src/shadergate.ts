//! The shader gate: a view draws nothing until the programs it draws with are linked, so that
//! its first frame does not stop the page's thread for the links. Where the browser has
//! KHR_parallel_shader_compile, its GPU process links them while this thread goes on, and the
//! gate polls them every POLL_MS; without it three.js counts them ready at once (the first draw
//! then waits for each link). Polling stops while the WebGL context is lost and, when it is
//! restored, starts again with the programs compiled anew.

import type * as THREE from 'three';

/** How often the programs' link status is asked for, ms. */
const POLL_MS = 10;

/** Three's program objects tell whether their link is done (not in its type declarations). */
type Linkable = { isReady?: () => boolean };

/**
 * Calls `compile` (which starts compiling with `renderer.compile` and the like), then `open` once
 * every program of `renderer` is linked, or after `waitMs` whatever they say (a driver that
 * never reports a link must not stop the view for good). Returns a function that stops it.
 */
export function openWhenLinked(
  renderer: THREE.WebGLRenderer,
  compile: () => void,
  open: () => void,
  waitMs: number,
): () => void {
  const canvas = renderer.domElement;
  let timer: ReturnType<typeof setTimeout> | undefined;
  let done = false;
  const linked = () =>
    (renderer.info.programs ?? []).every((p) => (p as Linkable).isReady?.() ?? true);
  const poll = () => {
    timer = undefined;
    if (done || renderer.getContext().isContextLost()) return;
    if (linked()) finish();
    else timer = setTimeout(poll, POLL_MS);
  };
  const begin = () => {
    compile();
    poll();
  };
  const lost = () => {
    clearTimeout(timer);
    timer = undefined;
  };
  // three.js's own listener (added when the renderer was made) has set its state up again by now.
  const restored = () => {
    if (!done) begin();
  };
  const stop = () => {
    done = true;
    clearTimeout(timer);
    clearTimeout(fallback);
    canvas.removeEventListener('webglcontextlost', lost);
    canvas.removeEventListener('webglcontextrestored', restored);
  };
  const finish = () => {
    if (done) return;
    stop();
    open();
  };
  const fallback = setTimeout(finish, waitMs);
  canvas.addEventListener('webglcontextlost', lost);
  canvas.addEventListener('webglcontextrestored', restored);
  begin();
  return stop;
}
