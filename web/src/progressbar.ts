//! The run's progress bar, its line of text and its cancel button (web/index.html's #status):
//! what the Runner shows while a run is going, kept apart from the worker's lifecycle.

import type { Progress } from './protocol';

/** What the Runner shows of a run: started, advanced, over (done, failed or cancelled). */
export interface RunStatus {
  started(): void;
  progress(p: Progress): void;
  ended(): void;
}

/** The page's progress bar; `onCancel` runs when its cancel button is pressed. */
export function createProgressBar(onCancel: () => void): RunStatus {
  const status = document.getElementById('status') as HTMLElement;
  const bar = document.getElementById('progress') as HTMLProgressElement;
  const text = document.getElementById('status-text') as HTMLElement;
  (document.getElementById('cancel') as HTMLButtonElement).addEventListener('click', onCancel);
  return {
    started() {
      bar.value = 0;
      text.textContent = 'generating…';
      status.hidden = false;
    },
    progress(p) {
      bar.value = p.target > 0 ? p.accepted / p.target : 0;
      text.textContent = `generating: ${p.accepted} of ${p.target} accepted, generation ${p.generations}`;
    },
    ended() {
      status.hidden = true;
    },
  };
}
