// The chunk sidebar's two forms: beside the view it can be hidden (and resized, splitter.ts);
// on a phone it is a drawer over the view, closed until the file button opens it. The file
// button's aria-expanded says whether the sidebar is on screen in the current layout.
import { compactLayout, onLayoutChange } from './layout';
import { firstFocusable } from './menu';

export interface SidebarElements {
  sidebar: HTMLElement;
  /** The grid holding the sidebar and the view (its data-sidebar hides the sidebar). */
  main: HTMLElement;
  toggle: HTMLButtonElement;
  close: HTMLButtonElement;
}

export class SidebarPanel {
  private drawerOpen = false;
  private collapsed = false;
  /** Called when the drawer opens (the menu closes then: one panel at a time). */
  onOpen: () => void = () => {};

  constructor(private readonly elements: SidebarElements) {
    elements.toggle.addEventListener('click', (event) => this.toggle(event.detail === 0));
    elements.close.addEventListener('click', () => this.closeDrawer(true));
    document.addEventListener('keydown', (event) => {
      if (!this.drawerOpen || event.key !== 'Escape' || !compactLayout.matches) return;
      event.preventDefault();
      this.closeDrawer(true);
    });
    onLayoutChange(() => this.sync());
    this.sync();
  }

  /** Whether the sidebar is on screen in the current layout. */
  get shown(): boolean {
    return compactLayout.matches ? this.drawerOpen : !this.collapsed;
  }

  toggle(focusInside = false): void {
    if (compactLayout.matches) {
      if (this.drawerOpen) this.closeDrawer(false);
      else this.openDrawer(focusInside);
    } else {
      this.collapsed = !this.collapsed;
      this.sync();
    }
  }

  openDrawer(focusInside: boolean): void {
    this.drawerOpen = true;
    this.sync();
    this.onOpen();
    // What the view selected while the drawer was closed is brought into sight now.
    this.elements.sidebar.querySelector('[aria-selected=true] > .row')?.scrollIntoView({ block: 'nearest' });
    if (focusInside) {
      const item = this.elements.sidebar.querySelector<HTMLElement>('[role=treeitem][tabindex="0"]');
      (item ?? firstFocusable(this.elements.sidebar))?.focus();
    }
  }

  closeDrawer(returnFocus: boolean): void {
    if (!this.drawerOpen) return;
    this.drawerOpen = false;
    this.sync();
    if (returnFocus) this.elements.toggle.focus();
  }

  private sync(): void {
    document.body.dataset.drawer = this.drawerOpen ? 'open' : 'closed';
    this.elements.main.dataset.sidebar = this.collapsed ? 'collapsed' : 'open';
    this.elements.toggle.setAttribute('aria-expanded', String(this.shown));
  }
}
