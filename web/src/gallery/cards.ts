// The gallery's cards: one per scanned model file, made once and then only reordered, hidden by
// the filter or given their picture, so a gallery of hundreds stays cheap to update.
import type { ArchiveEntry, ArchiveState } from '../state/store';
import { capByCode } from '../ui/capped';
import { sentenceWithPlace } from '../ui/place';
import { entryOrder, folderOf, insertSorted, passes, visibleEntries } from './order';

/** Warnings of one code a card lists before it counts the rest. */
const CARD_WARNINGS_PER_CODE = 3;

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

/** A card's line for an error or warning, as the model's own lists show it: the sentence and
 *  its place (the card names the file, which a converter's message would repeat). */
function problem(className: string, item: Parameters<typeof sentenceWithPlace>[0]): HTMLElement {
  return text('li', className, sentenceWithPlace(item));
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
  if (error) problems.append(problem('card-error', error));
  // A card names a few of each kind; the model's own lists have them all.
  const { shown, hidden } = capByCode(entry.scan?.warnings ?? [], CARD_WARNINGS_PER_CODE);
  for (const warning of shown) problems.append(problem('card-warning', warning));
  for (const [code, count] of hidden) problems.append(text('li', 'card-warning more', `${count.toLocaleString('en')} more ${code} warning${count === 1 ? '' : 's'}`));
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
  /** Each card's entry as last shown: entries are replaced, never changed, when a scan or a
   *  picture arrives, so an entry seen before needs nothing done. */
  private readonly shownEntry = new Map<string, ArchiveEntry>();
  /** The first entry's key of the drop shown (keys are never reused). */
  private drop = '';
  /** The drop, sort and filter `visible` was sorted for. */
  private sortedFor = '';
  /** The cards shown, in order. */
  private visible: ArchiveEntry[] = [];
  /** How many cards the list shows (the ones the filter lets through). */
  shown = 0;

  constructor(private readonly list: HTMLUListElement, private readonly onOpen: (key: string) => void) {}

  /**
   * Shows `archive`'s scanned entries. Called once per file read (and per picture made), so
   * for a drop of n files it must not cost n log n each time: only entries that changed are
   * looked at, and a file just read is put in its place among the sorted ones. The whole list
   * is sorted again only when the sort or the filter changes.
   */
  show(archive: ArchiveState | null): void {
    const drop = archive?.entries[0]?.key ?? '';
    if (!archive || drop !== this.drop) {
      this.made.clear();
      this.shownEntry.clear();
      this.drop = drop;
      this.sortedFor = '';
      this.visible = [];
      this.shown = 0;
      if (!archive) {
        this.list.replaceChildren();
        return;
      }
    }
    const read: ArchiveEntry[] = [];
    for (const entry of archive.entries) {
      if (entry.state === null) continue;
      const before = this.shownEntry.get(entry.key);
      if (before === entry) continue;
      if (!before) read.push(entry);
      this.shownEntry.set(entry.key, entry);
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
    const sortedFor = `${drop}\n${archive.sort}\n${archive.filter}`;
    if (sortedFor !== this.sortedFor) {
      this.sortedFor = sortedFor;
      this.visible = visibleEntries(archive);
      this.shown = this.visible.length;
      this.arrange(this.visible.map((e) => this.made.get(e.key)!));
      return;
    }
    // The list holds exactly the cards of `visible`, in its order: a card read goes in before
    // the card after its place.
    const wanted = passes(archive.filter);
    const order = entryOrder(archive.sort);
    for (const entry of read) {
      if (!wanted(entry)) continue;
      const at = insertSorted(this.visible, entry, order);
      const next = this.visible[at + 1];
      this.list.insertBefore(this.made.get(entry.key)!, next ? this.made.get(next.key)! : null);
    }
    this.shown = this.visible.length;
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
