// The toolbar as a menu on a phone: the same element, shown by CSS as a panel under the menu
// button, so every control the toolbar has (now or added later) is in the menu. A disclosure:
// the button says whether it is open; Escape, a tap outside or a chosen action closes it.
import { compactLayout, onLayoutChange } from './layout';

export class ToolbarMenu {
  private isOpen = false;
  /** Called when the menu opens (the drawer closes then: one panel at a time). */
  onOpen: () => void = () => {};

  constructor(private readonly button: HTMLButtonElement, private readonly panel: HTMLElement) {
    button.addEventListener('click', (event) => {
      if (this.isOpen) this.close(false);
      // A keyboard "click" has no pointer position (detail 0): the focus goes into the menu.
      else this.open(event.detail === 0);
    });
    panel.addEventListener('click', (event) => {
      // An action closes the menu; choices that are not actions (the flavour, the model list,
      // the file picker's label) leave it open until the user is done.
      if (this.isOpen && (event.target as HTMLElement).closest('button, a')) this.close(event.detail === 0);
    });
    panel.addEventListener('change', (event) => {
      if (this.isOpen && (event.target as HTMLInputElement).type === 'file') this.close(false);
    });
    panel.addEventListener('focusout', (event) => {
      const next = event.relatedTarget as Node | null;
      if (this.isOpen && next && !panel.contains(next) && next !== button) this.close(false);
    });
    document.addEventListener('pointerdown', (event) => {
      const target = event.target as Node;
      if (this.isOpen && !panel.contains(target) && !button.contains(target)) this.close(false);
    });
    document.addEventListener('keydown', (event) => {
      if (!this.isOpen || event.key !== 'Escape') return;
      event.preventDefault();
      this.close(true);
    });
    onLayoutChange((compact) => {
      if (!compact) this.close(false);
    });
  }

  get opened(): boolean {
    return this.isOpen;
  }

  open(focusInside: boolean): void {
    if (!compactLayout.matches) return;
    this.isOpen = true;
    this.sync();
    this.onOpen();
    if (focusInside) firstFocusable(this.panel)?.focus();
  }

  close(returnFocus: boolean): void {
    if (!this.isOpen) return;
    this.isOpen = false;
    this.sync();
    if (returnFocus) this.button.focus();
  }

  private sync(): void {
    // Just under the button, wherever an error banner has pushed it down.
    const top = Math.round(this.button.getBoundingClientRect().bottom + 6);
    this.panel.style.top = this.isOpen ? `${top}px` : '';
    this.panel.style.maxHeight = this.isOpen ? `calc(100dvh - ${top + 8}px)` : '';
    this.button.setAttribute('aria-expanded', String(this.isOpen));
    document.body.dataset.menu = this.isOpen ? 'open' : 'closed';
  }
}

export function firstFocusable(root: HTMLElement): HTMLElement | null {
  const candidates = root.querySelectorAll<HTMLElement>('button, [href], input, select, textarea, [tabindex]:not([tabindex="-1"])');
  for (const candidate of candidates) {
    if (candidate.matches(':disabled, [aria-disabled=true]') || candidate.closest('[hidden]')) continue;
    if (candidate.getClientRects().length === 0) continue;
    return candidate;
  }
  return null;
}
