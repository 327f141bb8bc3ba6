// The chunk tree: every chunk, nested by parent, as an ARIA tree (role=tree/treeitem/group,
// aria-expanded, roving tabindex, arrow keys, Home/End, Enter/Space). Names are text only.
import type { ChunkInfo } from '../codec/protocol';
import { nest, type TreeNode } from './nesting';

/** Nodes with more children than this start collapsed (a dwarf PolH has ~1500 channels). */
const COLLAPSE_ABOVE = 24;
/** Levels of nested groups at most. Chromium's renderer crashes laying out elements some 3,000
 *  deep, and a 750 KB file can nest 5,000 chunks: rows deeper than this are listed after their
 *  ancestor at this level, in file order, with their own level in aria-level and their title. */
const MAX_NESTING = 48;

/** Rows made in the call that shows a tree; the rest follow in slices between other tasks. */
const FIRST_ROWS = 1500;
/** How long one slice of rows may take before it gives the main thread back. */
const SLICE_MS = 8;

export class ChunkTree {
  private items: HTMLLIElement[] = [];
  private focused: HTMLLIElement | null = null;
  /** What is left to make: nodes with the element their row goes in, next last. */
  private pending: Array<[TreeNode, HTMLElement]> = [];
  private objects: ReadonlySet<number> = new Set();
  private building = 0;
  private readonly template = rowTemplate();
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

  /** Lists `chunks`. A file of tens of thousands of chunks (a scene of many animated objects)
   *  would take seconds of the main thread in one task: the first rows are made at once and
   *  the rest in short slices, with `aria-busy` on the tree until the last is in. */
  show(chunks: readonly ChunkInfo[], objects: ReadonlySet<number>): void {
    this.clear();
    this.objects = objects;
    this.pending = nest(chunks).reverse().map((node) => [node, this.root]);
    this.build(FIRST_ROWS, Infinity);
    const first = this.items[0];
    if (first) first.tabIndex = 0;
    if (this.pending.length > 0) {
      this.root.setAttribute('aria-busy', 'true');
      const generation = this.building;
      const slice = () => {
        if (generation !== this.building) return;
        this.build(Infinity, performance.now() + SLICE_MS);
        if (this.pending.length > 0) setTimeout(slice, 0);
        else this.root.removeAttribute('aria-busy');
      };
      setTimeout(slice, 0);
    }
  }

  clear(): void {
    this.building++;
    this.pending = [];
    this.root.removeAttribute('aria-busy');
    this.root.replaceChildren();
    this.items = [];
    this.focused = null;
  }

  /** Makes rows, in document order, until `rows` are made or the clock passes `until`. */
  private build(rows: number, until: number): void {
    const pending = this.pending;
    for (let made = 0; pending.length > 0 && made < rows; made++) {
      if ((made & 63) === 0 && made > 0 && performance.now() > until) return;
      const [node, into] = pending.pop()!;
      const item = this.item(node);
      into.append(item);
      const group = item.lastElementChild;
      const childrenGo = group instanceof HTMLUListElement ? group : into;
      for (let i = node.children.length - 1; i >= 0; i--) pending.push([node.children[i]!, childrenGo]);
    }
  }

  /** Makes every row still to come (a row cannot be selected or reached before it exists). */
  private finish(): void {
    if (this.pending.length === 0) return;
    this.build(Infinity, Infinity);
    this.root.removeAttribute('aria-busy');
  }

  /** Marks chunk `index` selected, opening its ancestors and scrolling it into view. */
  select(index: number | null): void {
    for (const item of this.root.querySelectorAll('[aria-selected=true]')) item.setAttribute('aria-selected', 'false');
    if (index === null) return;
    if (!this.items[index]) this.finish();
    const item = this.items[index];
    if (!item) return;
    item.setAttribute('aria-selected', 'true');
    for (let p = item.parentElement?.closest<HTMLLIElement>('li[role=treeitem]'); p; p = p.parentElement?.closest<HTMLLIElement>('li[role=treeitem]')) {
      this.setExpanded(p, true);
    }
    this.focus(item, false);
    item.querySelector('.row')?.scrollIntoView({ block: 'nearest' });
  }

  /** One row, with an empty group for its children when it has any (they come after it). */
  private item(node: TreeNode): HTMLLIElement {
    const { chunk } = node;
    // One clone of a made row, rather than its seven elements made and set up one by one.
    const li = this.template.cloneNode(true) as HTMLLIElement;
    li.setAttribute('aria-level', String(node.depth + 1));
    li.dataset.type = chunk.type;
    li.dataset.id = String(chunk.id);
    li.dataset.index = String(node.index);
    if (this.objects.has(node.index)) li.dataset.object = 'true';
    this.items[node.index] = li;

    const row = li.firstElementChild as HTMLDivElement;
    row.style.setProperty('--depth', String(Math.min(node.depth, MAX_NESTING)));
    const [, type, version, name, id, size] = row.children as unknown as HTMLSpanElement[];
    type!.textContent = chunk.type;
    version!.textContent = `V${chunk.version}`;
    name!.textContent = chunk.name ?? '';
    id!.textContent = `#${chunk.id}`;
    size!.textContent = formatSize(chunk.size);
    row.title = `${chunk.type} V${chunk.version} id ${chunk.id} parent ${chunk.parent}, ${chunk.size} bytes at offset ${chunk.offset}`;
    if (node.depth >= MAX_NESTING) {
      li.dataset.flattened = 'true';
      row.title += `, level ${node.depth + 1}`;
    }

    if (node.children.length > 0 && node.depth + 1 < MAX_NESTING) {
      const group = document.createElement('ul');
      group.setAttribute('role', 'group');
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

/** A row's elements, the same for every chunk; `item` fills in a clone. */
function rowTemplate(): HTMLLIElement {
  const li = document.createElement('li');
  li.setAttribute('role', 'treeitem');
  li.setAttribute('aria-selected', 'false');
  li.tabIndex = -1;
  li.dataset.testid = 'chunk';
  const row = document.createElement('div');
  row.className = 'row';
  const twisty = document.createElement('span');
  twisty.className = 'twisty';
  twisty.setAttribute('aria-hidden', 'true');
  row.append(twisty, ...['type', 'version', 'name', 'id', 'size'].map((className) => {
    const element = document.createElement('span');
    element.className = className;
    return element;
  }));
  li.append(row);
  return li;
}

export function formatSize(bytes: number): string {
  if (bytes < 0) return '?';
  if (bytes < 1024) return `${bytes} B`;
  if (bytes < 1024 * 1024) return `${(bytes / 1024).toFixed(1)} KiB`;
  return `${(bytes / 1024 / 1024).toFixed(1)} MiB`;
}
