// A tab list (WAI-ARIA tabs): one panel shown at a time; the arrow keys, Home and End move
// between the tabs, and the chosen tab is the one in the Tab order.

export class Tabs {
  private readonly tabs: HTMLButtonElement[];
  /** Called with the id of the panel that has just been shown. */
  onShow: (panel: string) => void = () => {};

  constructor(list: HTMLElement) {
    this.tabs = Array.from(list.querySelectorAll<HTMLButtonElement>('[role=tab]'));
    for (const tab of this.tabs) {
      tab.addEventListener('click', () => this.show(tab.getAttribute('aria-controls') ?? ''));
      tab.addEventListener('keydown', (event) => {
        const at = this.tabs.indexOf(tab);
        const to = { ArrowRight: at + 1, ArrowLeft: at - 1, Home: 0, End: this.tabs.length - 1 }[event.key];
        if (to === undefined) return;
        event.preventDefault();
        const next = this.tabs[(to + this.tabs.length) % this.tabs.length];
        if (!next) return;
        this.show(next.getAttribute('aria-controls') ?? '');
        next.focus();
      });
    }
  }

  /** The id of the panel on show. */
  get shown(): string {
    return this.tabs.find((t) => t.getAttribute('aria-selected') === 'true')?.getAttribute('aria-controls') ?? '';
  }

  show(panel: string): void {
    if (!this.tabs.some((t) => t.getAttribute('aria-controls') === panel)) return;
    for (const tab of this.tabs) {
      const id = tab.getAttribute('aria-controls') ?? '';
      const on = id === panel;
      tab.setAttribute('aria-selected', String(on));
      tab.tabIndex = on ? 0 : -1;
      const body = document.getElementById(id);
      if (body) body.hidden = !on;
    }
    this.onShow(panel);
  }
}
