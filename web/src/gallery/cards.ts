// The gallery's cards: one per scanned model file, made once and then only reordered, hidden by
// the filter or given their picture, so a gallery of hundreds stays cheap to update.
import type { ArchiveEntry, ArchiveState } from '../state/store';
import { folderOf, visibleEntries } from './order';

function text(tag: string, className: string, content: string): HTMLElement {
  const element = document.createElement(tag);
  element.className = className;
  element.textContent = content;
  return element;
}

export function formatSize(bytes: number): string {
  if (bytes < 1024) return `${bytes} B`;
  if (bytes < 1024 * 1024) return `${(bytes / 1024).toFixed(1)} KB`;
  return `${(bytes / 1024 / 1024).toFixed(1)} MB`;
}

function facts(entry: ArchiveEntry): string {
  const scan = entry.scan;
  if (!scan) return '';
  const parts = [formatSize(scan.size)];
  if (scan.flavour) parts.push(scan.flavour === 'ascii' ? 'ASCII' : 'binary');
  if (scan.flavour) parts.push(`${scan.objects} object${scan.objects === 1 ? '' : 's'}`);
  if (scan.triangles !== null) parts.push(`${scan.triangles.toLocaleString('en')} triangles`);
  return parts.join(' · ');
}

function makeCard(entry: ArchiveEntry, onOpen: (key: string) => void): HTMLLIElement {
  const card = document.createElement('li');
  card.className = 'card';
  card.dataset.testid = 'card';
  card.dataset.key = entry.key;
  card.dataset.name = entry.file.name;
  card.dataset.state = entry.state ?? 'ready';
  const open = document.createElement('button');
  open.type = 'button';
  open.className = 'card-open';
  open.title = `Open ${entry.path} in the viewer`;
  const picture = document.createElement('img');
  picture.className = 'card-picture';
  picture.alt = `Picture of ${entry.file.name}`;
  picture.width = 96;
  picture.height = 96;
  picture.hidden = true;
  open.append(picture, text('span', 'card-name', entry.file.name));
  card.append(open);
  const folder = folderOf(entry);
  if (folder) card.append(text('span', 'card-folder', folder));
  card.append(text('span', 'card-facts', facts(entry)));
  const problems = document.createElement('ul');
  problems.className = 'card-problems';
  const error = entry.scan?.error;
  if (error) problems.append(text('li', 'card-error', error.message));
  for (const warning of entry.scan?.warnings ?? []) problems.append(text('li', 'card-warning', warning.message));
  if (problems.childElementCount > 0) card.append(problems);
  // Anywhere on the card opens it; the button is its keyboard handle.
  card.addEventListener('click', (event) => {
    if ((event.target as HTMLElement).closest('.card-problems')) return;
    onOpen(entry.key);
  });
  return card;
}

export class Cards {
  private readonly made = new Map<string, HTMLLIElement>();
  private order = '';

  constructor(private readonly list: HTMLUListElement, private readonly onOpen: (key: string) => void) {}

  show(archive: ArchiveState | null): void {
    if (!archive) {
      this.made.clear();
      this.order = '';
      this.list.replaceChildren();
      return;
    }
    const visible = visibleEntries(archive);
    const keys = new Set(archive.entries.map((e) => e.key));
    for (const key of this.made.keys()) if (!keys.has(key)) this.made.delete(key);
    for (const entry of archive.entries) {
      if (entry.state === null) continue;
      let card = this.made.get(entry.key);
      if (!card) {
        card = makeCard(entry, this.onOpen);
        this.made.set(entry.key, card);
      }
      const picture = card.querySelector<HTMLImageElement>('.card-picture');
      if (picture && entry.picture && picture.getAttribute('src') !== entry.picture) {
        picture.src = entry.picture;
        picture.hidden = false;
      }
    }
    const order = visible.map((e) => e.key).join('\n');
    if (order !== this.order) {
      this.order = order;
      this.arrange(visible.map((e) => this.made.get(e.key)!));
    }
  }

  /** Puts `wanted` in the list in order, moving only the cards out of place (a card read while
   *  the others are shown is one insertion, not the whole list taken out and put back). */
  private arrange(wanted: HTMLLIElement[]): void {
    const keep = new Set<Element>(wanted);
    for (const child of [...this.list.children]) if (!keep.has(child)) child.remove();
    let at = this.list.firstElementChild;
    for (const card of wanted) {
      if (card === at) at = at.nextElementSibling;
      else this.list.insertBefore(card, at);
    }
  }

  focus(key: string): void {
    this.made.get(key)?.querySelector<HTMLButtonElement>('.card-open')?.focus({ preventScroll: true });
  }
}
