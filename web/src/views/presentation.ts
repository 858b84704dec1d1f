//! Presentation mode: the scene takes the whole window (full screen where the browser allows),
//! the header, side panel and footer are hidden, the control panel folds, text grows. The
//! playback bar stays, so a teacher can still pause and step. `present=1` in the URL; P or
//! the bar's button toggles it, Escape leaves it.

export interface Presentation {
  set(on: boolean): void;
  readonly on: boolean;
}

export function createPresentation(
  button: HTMLButtonElement,
  fold: (folded: boolean) => void,
  onChange: (on: boolean) => void,
): Presentation {
  let on = false;
  const apply = (next: boolean, fromUser: boolean) => {
    if (next === on) return;
    on = next;
    document.body.classList.toggle('present', on);
    button.textContent = on ? 'Leave presentation' : 'Present';
    button.setAttribute('aria-pressed', String(on));
    fold(on);
    // Full screen needs a user's gesture; from the URL the page is only laid out full-window.
    if (fromUser && on && document.fullscreenElement === null)
      document.documentElement.requestFullscreen?.().catch(() => {});
    if (!on && document.fullscreenElement) document.exitFullscreen?.().catch(() => {});
    // The canvas and plots measure their size on resize.
    window.dispatchEvent(new Event('resize'));
    onChange(on);
  };
  button.addEventListener('click', () => apply(!on, true));
  window.addEventListener('keydown', (e) => {
    const t = e.target as HTMLElement | null;
    if (t?.closest('input, select, textarea')) return;
    if (e.key === 'p' || e.key === 'P') apply(!on, true);
    else if (e.key === 'Escape' && on) apply(false, true);
  });
  document.addEventListener('fullscreenchange', () => {
    // Leaving full screen with the browser's own key leaves presentation mode too.
    if (!document.fullscreenElement && on) apply(false, false);
  });
  button.textContent = 'Present';
  return {
    set: (v) => apply(v, false),
    get on() {
      return on;
    },
  };
}
