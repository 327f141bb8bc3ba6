// Which cards the gallery shows and in what order: the filter matches the file name (any case),
// and every sort falls back to the path, so equal keys keep a stable order.
import type { ArchiveEntry, ArchiveSort, ArchiveState, CardState } from '../state/store';

const SEVERITY: Record<CardState, number> = { error: 0, warning: 1, ready: 2 };

/** `localeCompare` with its defaults, without looking the collator up on every call. */
const text = new Intl.Collator().compare;

function folder(entry: ArchiveEntry): string {
  const cut = entry.path.lastIndexOf('/');
  return cut < 0 ? '' : entry.path.slice(0, cut);
}

const KEYS: Record<ArchiveSort, (a: ArchiveEntry, b: ArchiveEntry) => number> = {
  name: (a, b) => text(a.file.name, b.file.name),
  folder: (a, b) => text(folder(a), folder(b)),
  size: (a, b) => b.file.blob.size - a.file.blob.size,
  triangles: (a, b) => (b.scan?.triangles ?? -1) - (a.scan?.triangles ?? -1),
  state: (a, b) => SEVERITY[a.state ?? 'ready'] - SEVERITY[b.state ?? 'ready'],
};

export function folderOf(entry: ArchiveEntry): string {
  return folder(entry);
}

/** The gallery's order for `sort`. */
export function entryOrder(sort: ArchiveSort): (a: ArchiveEntry, b: ArchiveEntry) => number {
  const compare = KEYS[sort];
  return (a, b) => compare(a, b) || text(a.path, b.path);
}

/** Whether the filter `filter` lets a scanned entry through. */
export function passes(filter: string): (entry: ArchiveEntry) => boolean {
  const needle = filter.trim().toLowerCase();
  return (entry) => !needle || entry.file.name.toLowerCase().includes(needle);
}

/** The entries with a card (scanned), filtered and sorted as the gallery's controls say. */
export function visibleEntries(archive: ArchiveState): ArchiveEntry[] {
  const wanted = passes(archive.filter);
  return archive.entries.filter((e) => e.state !== null && wanted(e)).sort(entryOrder(archive.sort));
}

/** Puts `entry` into `sorted` (in `order`) after the entries equal to it, where a stable sort
 *  of the entries in reading order would put it; returns its index. */
export function insertSorted(sorted: ArchiveEntry[], entry: ArchiveEntry, order: (a: ArchiveEntry, b: ArchiveEntry) => number): number {
  let low = 0;
  let high = sorted.length;
  while (low < high) {
    const mid = (low + high) >>> 1;
    if (order(sorted[mid]!, entry) <= 0) low = mid + 1;
    else high = mid;
  }
  sorted.splice(low, 0, entry);
  return low;
}
