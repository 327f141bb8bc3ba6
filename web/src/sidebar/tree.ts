// The chunk tree: every chunk, nested by parent, as an ARIA tree (role=tree/treeitem/group,
// aria-expanded, roving tabindex, arrow keys, Home/End, Enter/Space). Names are text only.
import type { ChunkInfo } from '../codec/protocol';
import { nest, type TreeNode } from './nesting';

/** Nodes with more children than this start collapsed (a dwarf PolH has ~1500 channels). */
const COLLAPSE_ABOVE = 24;

export class ChunkTree {
  private items: HTMLLIElement[] = [];
  private focused: HTMLLIElement | null = null;
  onSelect: (index: number) => void = () => {};

  constructor(private readonly root: HTMLUListElement) {
    root.addEventListener('keydown', (event) => this.key(event));
    root.addEventListener('click', (event) => {
      const target = event.target as HTMLElement;
      const item = target.closest<HTMLLIElement>('li[role=treeitem]');
      if (!item) return;
      if (target.closest('.twisty')) this.toggle(item);
      this.focus(item);
      this.choose(item);
    });
  }

  show(chunks: readonly ChunkInfo[], objects: ReadonlySet<number>): void {
    const fragment = document.createDocumentFragment();
    this.items = [];
    for (const node of nest(chunks)) fragment.append(this.item(node, objects));
    this.root.replaceChildren(fragment);
    this.focused = null;
    const first = this.items[0];
    if (first) first.tabIndex = 0;
  }

  clear(): void {
    this.root.replaceChildren();
    this.items = [];
    this.focused = null;
  }

  /** Marks chunk `index` selected, opening its ancestors and scrolling it into view. */
  select(index: number | null): void {
    for (const item of this.root.querySelectorAll('[aria-selected=true]')) item.setAttribute('aria-selected', 'false');
    if (index === null) return;
    const item = this.items[index];
    if (!item) return;
    item.setAttribute('aria-selected', 'true');
    for (let p = item.parentElement?.closest<HTMLLIElement>('li[role=treeitem]'); p; p = p.parentElement?.closest<HTMLLIElement>('li[role=treeitem]')) {
      this.setExpanded(p, true);
    }
    this.focus(item, false);
    item.querySelector('.row')?.scrollIntoView({ block: 'nearest' });
  }

  private item(node: TreeNode, objects: ReadonlySet<number>): HTMLLIElement {
    const { chunk } = node;
    const li = document.createElement('li');
    li.setAttribute('role', 'treeitem');
    li.setAttribute('aria-level', String(node.depth + 1));
    li.setAttribute('aria-selected', 'false');
    li.tabIndex = -1;
    li.dataset.testid = 'chunk';
    li.dataset.type = chunk.type;
    li.dataset.id = String(chunk.id);
    li.dataset.index = String(node.index);
    if (objects.has(node.index)) li.dataset.object = 'true';
    this.items[node.index] = li;

    const row = document.createElement('div');
    row.className = 'row';
    row.style.setProperty('--depth', String(node.depth));
    const twisty = document.createElement('span');
    twisty.className = 'twisty';
    twisty.setAttribute('aria-hidden', 'true');
    const type = span('type', chunk.type);
    const version = span('version', `V${chunk.version}`);
    const id = span('id', `#${chunk.id}`);
    const name = span('name', chunk.name ?? '');
    const size = span('size', formatSize(chunk.size));
    row.append(twisty, type, version, name, id, size);
    row.title = `${chunk.type} V${chunk.version} id ${chunk.id} parent ${chunk.parent}, ${chunk.size} bytes at offset ${chunk.offset}`;
    li.append(row);

    if (node.children.length > 0) {
      const group = document.createElement('ul');
      group.setAttribute('role', 'group');
      for (const child of node.children) group.append(this.item(child, objects));
      li.append(group);
      this.setExpanded(li, node.children.length <= COLLAPSE_ABOVE);
    }
    return li;
  }

  private setExpanded(item: HTMLLIElement, open: boolean): void {
    if (!item.querySelector(':scope > ul')) return;
    item.setAttribute('aria-expanded', String(open));
  }

  private toggle(item: HTMLLIElement): void {
    if (item.hasAttribute('aria-expanded')) this.setExpanded(item, item.getAttribute('aria-expanded') !== 'true');
  }

  private visible(): HTMLLIElement[] {
    return this.items.filter((item) => !item.parentElement?.closest('li[aria-expanded=false]'));
  }

  private focus(item: HTMLLIElement, move = true): void {
    if (this.focused) this.focused.tabIndex = -1;
    else for (const i of this.items) i.tabIndex = -1;
    this.focused = item;
    item.tabIndex = 0;
    if (move) item.focus({ preventScroll: false });
  }

  private choose(item: HTMLLIElement): void {
    this.onSelect(Number(item.dataset.index));
  }

  private key(event: KeyboardEvent): void {
    const current = (event.target as HTMLElement).closest<HTMLLIElement>('li[role=treeitem]');
    if (!current) return;
    const visible = this.visible();
    const at = visible.indexOf(current);
    const parent = current.parentElement?.closest<HTMLLIElement>('li[role=treeitem]') ?? null;
    let next: HTMLLIElement | null | undefined = null;
    switch (event.key) {
      case 'ArrowDown': next = visible[at + 1]; break;
      case 'ArrowUp': next = visible[at - 1]; break;
      case 'Home': next = visible[0]; break;
      case 'End': next = visible[visible.length - 1]; break;
      case 'ArrowRight':
        if (current.getAttribute('aria-expanded') === 'false') this.setExpanded(current, true);
        else if (current.getAttribute('aria-expanded') === 'true') next = current.querySelector<HTMLLIElement>(':scope > ul > li');
        break;
      case 'ArrowLeft':
        if (current.getAttribute('aria-expanded') === 'true') this.setExpanded(current, false);
        else next = parent;
        break;
      case 'Enter':
      case ' ':
        this.choose(current);
        break;
      default:
        return;
    }
    event.preventDefault();
    event.stopPropagation();
    if (next) {
      this.focus(next);
      this.choose(next);
    }
  }
}

function span(className: string, text: string): HTMLSpanElement {
  const element = document.createElement('span');
  element.className = className;
  element.textContent = text;
  return element;
}

export function formatSize(bytes: number): string {
  if (bytes < 0) return '?';
  if (bytes < 1024) return `${bytes} B`;
  if (bytes < 1024 * 1024) return `${(bytes / 1024).toFixed(1)} KiB`;
  return `${(bytes / 1024 / 1024).toFixed(1)} MiB`;
}
