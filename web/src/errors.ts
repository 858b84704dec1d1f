//! Visible messages: refused or clamped parameters, worker and WebAssembly failures, and the
//! page-wide notice when the app cannot start (so the page is never blank).

export type Level = 'error' | 'warn' | 'info';

function box(): HTMLElement {
  let el = document.getElementById('messages');
  if (!el) {
    el = document.createElement('div');
    el.id = 'messages';
    document.body.appendChild(el);
  }
  return el;
}

/** Shows a message until dismissed; info messages go away by themselves after a while. */
export function notify(text: string, level: Level = 'warn'): HTMLElement {
  const item = document.createElement('div');
  item.className = `message ${level}`;
  item.setAttribute('role', level === 'error' ? 'alert' : 'status');
  const span = document.createElement('span');
  span.textContent = text;
  const close = document.createElement('button');
  close.type = 'button';
  close.textContent = '×';
  close.title = 'dismiss';
  close.addEventListener('click', () => item.remove());
  item.append(span, close);
  const parent = box();
  parent.appendChild(item);
  while (parent.children.length > 6) parent.firstElementChild?.remove();
  if (level === 'info') setTimeout(() => item.remove(), 8000);
  return item;
}

/** Replaces the scene with a plain explanation when the app cannot run at all. */
export function showFatal(what: string, detail: string): void {
  const stage = document.getElementById('stage') ?? document.body;
  const el = document.createElement('div');
  el.id = 'fatal';
  el.setAttribute('role', 'alert');
  const h = document.createElement('h2');
  h.textContent = what;
  const p = document.createElement('p');
  p.textContent = detail;
  el.append(h, p);
  stage.appendChild(el);
  document.body.classList.add('failed');
}

export function errorText(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}
