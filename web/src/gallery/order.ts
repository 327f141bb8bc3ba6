// Which cards the gallery shows and in what order: the filter matches the file name (any case),
// and every sort falls back to the path, so equal keys keep a stable order.
import type { ArchiveEntry, ArchiveSort, ArchiveState, CardState } from '../state/store';

const SEVERITY: Record<CardState, number> = { error: 0, warning: 1, ready: 2 };

function folder(entry: ArchiveEntry): string {
  const cut = entry.path.lastIndexOf('/');
  return cut < 0 ? '' : entry.path.slice(0, cut);
}

const KEYS: Record<ArchiveSort, (a: ArchiveEntry, b: ArchiveEntry) => number> = {
  name: (a, b) => a.file.name.localeCompare(b.file.name),
  folder: (a, b) => folder(a).localeCompare(folder(b)),
  size: (a, b) => b.file.blob.size - a.file.blob.size,
  triangles: (a, b) => (b.scan?.triangles ?? -1) - (a.scan?.triangles ?? -1),
  state: (a, b) => SEVERITY[a.state ?? 'ready'] - SEVERITY[b.state ?? 'ready'],
};

export function folderOf(entry: ArchiveEntry): string {
  return folder(entry);
}

/** The entries with a card (scanned), filtered and sorted as the gallery's controls say. */
export function visibleEntries(archive: ArchiveState): ArchiveEntry[] {
  const needle = archive.filter.trim().toLowerCase();
  const compare = KEYS[archive.sort];
  return archive.entries
    .filter((e) => e.state !== null && (!needle || e.file.name.toLowerCase().includes(needle)))
    .sort((a, b) => compare(a, b) || a.path.localeCompare(b.path));
}
