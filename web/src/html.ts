//! Text placed into HTML that the page builds as strings (trial names, error messages).

/** The text with the characters HTML gives meaning to written as character references. */
export function escapeHtml(s: string): string {
  return s.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}
