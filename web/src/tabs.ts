//! The side panel's tabs (how it works / picked character / curated set).

export function setupTabs(onShow: (tab: string) => void): (tab: string) => void {
  const buttons = [...document.querySelectorAll<HTMLButtonElement>('#tabs button')];
  const show = (tab: string) => {
    for (const b of buttons) {
      const on = b.dataset.tab === tab;
      b.setAttribute('aria-selected', String(on));
      (document.getElementById(`tab-${b.dataset.tab}`) as HTMLElement).hidden = !on;
    }
    // Canvases measure their size when drawn, so draw after the tab is visible.
    requestAnimationFrame(() => onShow(tab));
  };
  for (const b of buttons) b.addEventListener('click', () => show(b.dataset.tab as string));
  return show;
}
