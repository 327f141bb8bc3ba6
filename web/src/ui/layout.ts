// Which layout the page is in. The compact one (a phone, or any short window) gives the 3D view
// the whole screen: the toolbar becomes a menu and the sidebar a drawer. Keep the query the
// same as the one in styles.css.
export const COMPACT_QUERY = '(max-width: 719.98px), (max-height: 479.98px)';

export const compactLayout: MediaQueryList = window.matchMedia(COMPACT_QUERY);

/** Calls `listener` whenever the page enters or leaves the compact layout. */
export function onLayoutChange(listener: (compact: boolean) => void): void {
  compactLayout.addEventListener('change', (event) => listener(event.matches));
}
