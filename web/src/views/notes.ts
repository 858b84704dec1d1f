//! Standing notes over the scene: a crowd larger than the generated set (gaits repeat), and a
//! first run that failed (there is no crowd to keep, so the scene says so instead of staying empty).

import { notify } from '../errors';

let lastRepeat = '';

/** Says, in the quality box and once as a message, when characters outnumber the gaits. */
export function crowdNote(characters: number, gaits: number): void {
  let el = document.getElementById('crowd-note');
  if (!el) {
    el = document.createElement('div');
    el.id = 'crowd-note';
    document.getElementById('quality')?.appendChild(el);
  }
  const repeat = characters > gaits && gaits > 0;
  const text = repeat
    ? `${characters} characters from ${gaits} generated gaits: each gait walks about ${Math.round(characters / gaits)} times. Raise the target count for more distinct gaits.`
    : '';
  el.textContent = text;
  el.hidden = !repeat;
  if (repeat && text !== lastRepeat) notify(text, 'info');
  lastRepeat = text;
}

/** Shows why the first crowd is missing (null: a crowd came, the note goes). */
export function firstCrowdFailed(message: string | null): void {
  let el = document.getElementById('no-crowd');
  if (message === null) {
    el?.remove();
    return;
  }
  if (!el) {
    el = document.createElement('div');
    el.id = 'no-crowd';
    el.setAttribute('role', 'alert');
    document.getElementById('stage')?.appendChild(el);
  }
  el.replaceChildren();
  const h = document.createElement('h2');
  h.textContent = 'No crowd yet';
  const p = document.createElement('p');
  p.textContent = `${message}. Change a parameter in the panel (or the address) and a new run starts.`;
  el.append(h, p);
}
