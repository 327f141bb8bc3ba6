// What part of the 3D view a panel over it leaves in sight. A phone's drawer covers the lower
// two thirds of the view (on its side, the left half), where a model framed for the whole view
// sits: the view is told the largest free rectangle beside the panel, and draws there.
import type { ViewArea } from '../viewer/viewer';

/** A free strip narrower or lower than this shows no model worth seeing: the panel then just covers the view. */
const SMALLEST = 96;

/** Calls `apply` with the part of `view` that `panel` leaves free (null: all of it) whenever
 *  either changes size: the drawer opening or closing, a turn of the phone. */
export function watchCoverage(view: HTMLElement, panel: HTMLElement, apply: (area: ViewArea | null) => void): void {
  let last = '';
  const observer = new ResizeObserver(() => {
    const area = freeArea(view.getBoundingClientRect(), panel.getBoundingClientRect());
    const key = JSON.stringify(area);
    if (key === last) return;
    last = key;
    apply(area);
  });
  observer.observe(view);
  observer.observe(panel);
}

type Box = Pick<DOMRect, 'left' | 'top' | 'right' | 'bottom' | 'width' | 'height'>;

/** The largest rectangle of `view` above, below, left or right of `panel`, in the view's own
 *  pixels; null when the panel is not over the view (beside it, or not shown) or leaves no
 *  useful strip. */
export function freeArea(view: Box, panel: Box): ViewArea | null {
  const over = panel.width > 0 && panel.height > 0 && panel.right > view.left && panel.left < view.right && panel.bottom > view.top && panel.top < view.bottom;
  if (!over) return null;
  const sides: ViewArea[] = [
    { left: 0, top: 0, width: view.width, height: panel.top - view.top },
    { left: 0, top: panel.bottom - view.top, width: view.width, height: view.bottom - panel.bottom },
    { left: 0, top: 0, width: panel.left - view.left, height: view.height },
    { left: panel.right - view.left, top: 0, width: view.right - panel.right, height: view.height },
  ];
  let best: ViewArea | null = null;
  for (const side of sides) {
    if (side.width >= SMALLEST && side.height >= SMALLEST && (!best || side.width * side.height > best.width * best.height)) best = side;
  }
  return best;
}
