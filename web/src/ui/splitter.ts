// The splitter between the sidebar and the view (the window-splitter pattern): drag it, or
// focus it and use the arrow keys, Home and End, to set the sidebar's width; Enter or a double
// click hides the sidebar. The width lives in --sidebar-width on the grid (styles.css).
const STEP = 16;
const MIN_WIDTH = 180;
/** The view keeps at least this much of the width. */
const MIN_VIEW = 320;

export class Splitter {
  /** Called for Enter or a double click: hide (or show) the sidebar. */
  onToggle: () => void = () => {};

  constructor(private readonly handle: HTMLElement, private readonly sidebar: HTMLElement, private readonly grid: HTMLElement) {
    handle.addEventListener('pointerdown', (event) => this.drag(event));
    handle.addEventListener('dblclick', () => this.onToggle());
    handle.addEventListener('keydown', (event) => this.key(event));
    new ResizeObserver(() => this.describe()).observe(sidebar);
    // A width set in a wide window must still leave the view its share in a narrower one.
    window.addEventListener('resize', () => {
      if (grid.style.getPropertyValue('--sidebar-width') && this.width > 0) this.setWidth(this.width);
    });
  }

  private get limits(): { min: number; max: number } {
    const max = Math.max(MIN_WIDTH, this.grid.clientWidth - MIN_VIEW);
    return { min: MIN_WIDTH, max };
  }

  private get width(): number {
    return this.sidebar.getBoundingClientRect().width;
  }

  private setWidth(width: number): void {
    const { min, max } = this.limits;
    this.grid.style.setProperty('--sidebar-width', `${Math.round(Math.min(max, Math.max(min, width)))}px`);
    this.describe();
  }

  private describe(): void {
    const { min, max } = this.limits;
    this.handle.setAttribute('aria-valuemin', String(min));
    this.handle.setAttribute('aria-valuemax', String(Math.round(max)));
    this.handle.setAttribute('aria-valuenow', String(Math.round(this.width)));
  }

  private drag(start: PointerEvent): void {
    if (start.button !== 0) return;
    start.preventDefault();
    const from = this.width;
    this.handle.setPointerCapture(start.pointerId);
    this.handle.classList.add('dragging');
    const move = (event: PointerEvent) => this.setWidth(from + event.clientX - start.clientX);
    const end = () => {
      this.handle.classList.remove('dragging');
      this.handle.removeEventListener('pointermove', move);
      this.handle.removeEventListener('pointerup', end);
      this.handle.removeEventListener('pointercancel', end);
    };
    this.handle.addEventListener('pointermove', move);
    this.handle.addEventListener('pointerup', end);
    this.handle.addEventListener('pointercancel', end);
  }

  private key(event: KeyboardEvent): void {
    const { min, max } = this.limits;
    const step = event.shiftKey ? STEP * 4 : STEP;
    switch (event.key) {
      case 'ArrowLeft': this.setWidth(this.width - step); break;
      case 'ArrowRight': this.setWidth(this.width + step); break;
      case 'Home': this.setWidth(min); break;
      case 'End': this.setWidth(max); break;
      case 'Enter': this.onToggle(); break;
      default: return;
    }
    event.preventDefault();
  }
}
