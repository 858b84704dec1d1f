//! Playback: one clock for every view, with pause, speed 0.1-2x (0 = paused, as `speed=` in the
//! URL), frame steps and a scrub bar over one gait cycle; keys as in video players (space plays
//! and pauses, left/right step a frame, up/down change the speed).

import { el } from '../dom';

/** Speeds offered by the menu and the up/down keys, times real time. */
export const SPEEDS = [0.1, 0.25, 0.5, 1, 1.5, 2] as const;
/** Frames per gait cycle (the model's F): a frame step in solo and compare is 1/64 of a cycle. */
export const CYCLE_FRAMES = 64;
/** A frame step in the crowd, seconds (its characters have many cycle lengths). */
export const CROWD_FRAME_S = 1 / 30;

export interface Playback {
  /** Current speed; 0 while paused. */
  readonly speed: number;
  /** Seconds of animation to play for `dt` real seconds, and frame steps asked for since. */
  consume(dt: number): { dt: number; frames: number };
  setSpeed(s: number): void;
  toggle(): void;
  step(frames: number): void;
  /** Shows a scrub position (phase 0..1 of one cycle), or hides the scrub bar (null). */
  showPhase(phase: number | null): void;
  /** Called when the scrub bar is dragged (phase 0..1); playback pauses. */
  onScrub(f: (phase: number) => void): void;
  readonly root: HTMLElement;
}

/** `onSpeed` hears every change of speed (for the URL); `initial` is the URL's speed. */
export function createPlayback(
  parent: HTMLElement,
  initial: number,
  onSpeed: (s: number) => void,
): Playback {
  let speed = initial;
  // The speed to resume at after a pause.
  let playing = initial > 0 ? initial : 1;
  let pending = 0;
  let scrubbed: (phase: number) => void = () => {};
  const root = el('div', { id: 'playback', className: 'playback' });
  root.setAttribute('role', 'toolbar');
  root.setAttribute('aria-label', 'playback');
  const play = el('button', { type: 'button', id: 'play', title: 'play / pause (space)' });
  const back = el('button', {
    type: 'button',
    id: 'frame-back',
    textContent: '◀|',
    title: 'one frame back (left arrow)',
  });
  const fwd = el('button', {
    type: 'button',
    id: 'frame-forward',
    textContent: '|▶',
    title: 'one frame on (right arrow)',
  });
  const menu = el('select', { id: 'speed', title: 'speed (up / down arrows)' });
  for (const s of SPEEDS) menu.append(el('option', { value: String(s), textContent: `${s}×` }));
  const scrub = el('input', {
    type: 'range',
    id: 'scrub',
    min: '0',
    max: String(CYCLE_FRAMES),
    step: '0.25',
    title: 'one gait cycle, frame by frame',
  });
  const frameText = el('span', { id: 'frame-text', className: 'frame-text' });
  const scrubBox = el('label', { className: 'scrub' });
  scrubBox.append(scrub, frameText);
  root.append(play, back, fwd, menu, scrubBox);
  parent.appendChild(root);

  const show = () => {
    play.textContent = speed === 0 ? '▶' : '❚❚';
    play.setAttribute('aria-label', speed === 0 ? 'play' : 'pause');
    play.setAttribute('aria-pressed', String(speed === 0));
    // A URL speed that is not on the menu (0.3, say) is offered as it is.
    const value = String(speed === 0 ? playing : speed);
    if (![...menu.options].some((o) => o.value === value))
      menu.append(el('option', { value, textContent: `${value}×` }));
    menu.value = value;
  };
  const set = (s: number) => {
    speed = s;
    if (s > 0) playing = s;
    show();
    onSpeed(speed);
  };
  play.addEventListener('click', () => pb.toggle());
  back.addEventListener('click', () => pb.step(-1));
  fwd.addEventListener('click', () => pb.step(1));
  menu.addEventListener('change', () => set(Number(menu.value)));
  scrub.addEventListener('input', () => {
    if (speed !== 0) set(0);
    scrubbed(Number(scrub.value) / CYCLE_FRAMES);
  });
  window.addEventListener('keydown', (e) => {
    const t = e.target as HTMLElement | null;
    // Keys typed into the panel's boxes and menus are theirs.
    if (t && (t.closest('input, select, textarea, [contenteditable]') || e.ctrlKey || e.metaKey))
      return;
    if (e.key === ' ') pb.toggle();
    else if (e.key === 'ArrowLeft') pb.step(-1);
    else if (e.key === 'ArrowRight') pb.step(1);
    else if (e.key === 'ArrowUp' || e.key === 'ArrowDown') {
      const at = SPEEDS.findIndex((s) => s >= (speed || playing) - 1e-9);
      const i = Math.max(
        0,
        Math.min(
          SPEEDS.length - 1,
          (at < 0 ? SPEEDS.length - 1 : at) + (e.key === 'ArrowUp' ? 1 : -1),
        ),
      );
      set(SPEEDS[i]);
    } else return;
    e.preventDefault();
  });

  const pb: Playback = {
    get speed() {
      return speed;
    },
    root,
    consume(dt) {
      const out = { dt: dt * speed, frames: pending };
      pending = 0;
      return out;
    },
    setSpeed(s) {
      if (s !== speed) set(s);
    },
    toggle() {
      set(speed === 0 ? playing : 0);
    },
    step(frames) {
      // Stepping is for looking closely: it pauses, as in a video player.
      if (speed !== 0) set(0);
      pending += frames;
    },
    showPhase(phase) {
      scrubBox.hidden = phase === null;
      if (phase === null) return;
      const f = phase * CYCLE_FRAMES;
      if (document.activeElement !== scrub) scrub.value = String(f);
      frameText.textContent = `frame ${Math.floor(f + 1e-6) % CYCLE_FRAMES}/${CYCLE_FRAMES}`;
    },
    onScrub(f) {
      scrubbed = f;
    },
  };
  show();
  pb.showPhase(null);
  return pb;
}
