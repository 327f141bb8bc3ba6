// Archive mode: a drop with several models becomes a gallery. The cards are read one file at a
// time in the worker (so a card the user opens waits for one file at most), "convert all" runs
// there too and hands back one .zip. The viewer keeps working as before underneath.
import { CodecFailure, type CodecBridge } from '../codec/bridge';
import { ARCHIVE_FORMATS, type ArchiveFormat, type FilePayload, type ScanResult, type Thumbnail } from '../codec/protocol';
import type { ArchiveEntry, ArchiveSort, CardState, Conversion, Store } from '../state/store';
import { Cards } from './cards';
import { showConversion, type ConversionElements } from './conversion';
import { modelPicture, thumbnailPicture } from '../pictures/pictures';

export interface GalleryElements extends ConversionElements {
  root: HTMLElement;
  cards: HTMLUListElement;
  filter: HTMLInputElement;
  sort: HTMLSelectElement;
  back: HTMLButtonElement;
  download: HTMLAnchorElement;
  count: HTMLElement;
}

/** The gallery's parts of the page (index.html). */
export function galleryElements(element: <T extends HTMLElement>(selector: string) => T): GalleryElements {
  return {
    root: element('#gallery'), cards: element('#gallery-cards'), filter: element('#gallery-filter'),
    sort: element('#gallery-sort'), count: element('#gallery-count'), back: element('#btn-gallery'),
    start: element('#convert-all'), format: element('#convert-format'), cancel: element('#convert-cancel'),
    bar: element('#convert-progress'), status: element('#convert-status'), failures: element('#convert-failures'),
    download: element('#convert-download'),
  };
}

function stateOf(scan: ScanResult): CardState {
  if (scan.error) return 'error';
  return scan.warnings.length > 0 ? 'warning' : 'ready';
}

/** The zip's name: the dropped folder's or zip's, else cobweb's. */
function zipName(entries: ArchiveEntry[], format: ArchiveFormat): string {
  const roots = new Set(entries.map((e) => (e.path.includes('/') ? e.path.split('/')[0] : '')));
  const [root] = roots;
  return `${roots.size === 1 && root ? root : 'cobweb'}-${format}.zip`;
}

export class Gallery {
  private readonly cards: Cards;
  private generation = 0;
  private nextKey = 1;
  private scrollTop = 0;
  private opened: string | null = null;
  private downloadUrl: string | null = null;
  /** Called with a card the user opened: the page opens that model in the viewer. */
  onOpen: (file: FilePayload, textures: FilePayload[]) => void = () => undefined;

  constructor(private readonly elements: GalleryElements, private readonly store: Store, private readonly bridge: CodecBridge) {
    this.cards = new Cards(elements.cards, (key) => this.open(key));
    store.subscribe((state, previous) => {
      if (state.archive !== previous.archive) this.render();
    });
    elements.filter.addEventListener('input', () => store.updateArchive({ filter: elements.filter.value }));
    elements.sort.addEventListener('change', () => store.updateArchive({ sort: elements.sort.value as ArchiveSort }));
    elements.start.addEventListener('click', () => void this.convertAll(elements.format.value as ArchiveFormat));
    elements.cancel.addEventListener('click', () => this.bridge.restart());
    elements.back.addEventListener('click', () => {
      if ((history.state as { cobwebCard?: boolean } | null)?.cobwebCard) history.back();
      else this.show();
    });
    window.addEventListener('popstate', () => this.show());
    for (const option of elements.format.options) {
      if (!(ARCHIVE_FORMATS as readonly string[]).includes(option.value)) throw new Error(`unknown format ${option.value}`);
    }
  }

  /** A new drop with several models: a fresh gallery, its cards read one after another. */
  start(models: FilePayload[], textures: FilePayload[]): void {
    this.close();
    const entries: ArchiveEntry[] = models.map((file) => ({
      key: `a${this.nextKey++}`, file, path: file.path ?? file.name, scan: null, state: null, picture: null,
    }));
    this.store.update({ archive: { entries, textures, shown: true, sort: this.elements.sort.value as ArchiveSort, filter: '', conversion: null } });
    void this.scanAll(this.generation);
  }

  /** Leaves archive mode (a single model was dropped). */
  close(): void {
    this.generation++;
    for (const entry of this.store.state.archive?.entries ?? []) if (entry.picture) URL.revokeObjectURL(entry.picture);
    if (this.store.state.archive) this.store.update({ archive: null });
  }

  show(): void {
    if (!this.store.state.archive || this.store.state.archive.shown) return;
    this.store.updateArchive({ shown: true });
  }

  private open(key: string): void {
    const archive = this.store.state.archive;
    const entry = archive?.entries.find((e) => e.key === key);
    if (!archive || !entry) return;
    this.opened = key;
    this.scrollTop = this.elements.root.scrollTop;
    history.pushState({ cobwebCard: true }, '');
    this.store.updateArchive({ shown: false });
    this.onOpen(entry.file, archive.textures);
  }

  private async scanAll(generation: number): Promise<void> {
    const archive = this.store.state.archive;
    if (!archive) return;
    for (const entry of archive.entries) {
      let scan: ScanResult | null = null;
      while (!scan) {
        if (generation !== this.generation) return;
        try {
          scan = await this.bridge.scan(entry.file, archive.textures);
        } catch (thrown) {
          if (!(thrown instanceof CodecFailure)) throw thrown;
          // Another job restarted the worker (switching models does): read this file again.
          if (thrown.error.code === 'cancelled') continue;
          scan = { size: entry.file.blob.size, flavour: null, objects: 0, triangles: null, warnings: [], error: thrown.error, thumbnail: null, glb: null };
        }
      }
      if (generation !== this.generation) return;
      // The pixels and the GLB are only for drawing the picture: the store keeps the summary.
      const { thumbnail, glb } = scan;
      this.patch(entry.key, { scan: { ...scan, thumbnail: null, glb: null }, state: stateOf(scan) });
      void this.picture(entry, thumbnail, glb, generation);
    }
  }

  private async picture(entry: ArchiveEntry, thumbnail: Thumbnail | null, glb: ArrayBuffer | null, generation: number): Promise<void> {
    const png = thumbnail ? await thumbnailPicture(thumbnail) : glb ? await modelPicture(glb) : null;
    if (!png || generation !== this.generation) return;
    this.patch(entry.key, { picture: URL.createObjectURL(png) });
  }

  private patch(key: string, patch: Partial<ArchiveEntry>): void {
    const archive = this.store.state.archive;
    if (archive) this.store.updateArchive({ entries: archive.entries.map((e) => (e.key === key ? { ...e, ...patch } : e)) });
  }

  private setConversion(conversion: Conversion, generation: number): void {
    if (generation === this.generation) this.store.updateArchive({ conversion });
  }

  private async convertAll(format: ArchiveFormat): Promise<void> {
    const archive = this.store.state.archive;
    if (!archive || archive.conversion?.status === 'running') return;
    const generation = this.generation;
    const items = archive.entries.map((e) => ({ file: e.file, path: e.path }));
    let conversion: Conversion = { format, status: 'running', done: 0, total: items.length, startedAt: performance.now(), left: null, failures: [], message: null };
    this.setConversion(conversion, generation);
    try {
      const result = await this.bridge.convertAll(items, archive.textures, format, (done, total) => {
        const pace = (performance.now() - conversion.startedAt) / done;
        conversion = { ...conversion, done, total, left: pace * (total - done) };
        this.setConversion(conversion, generation);
      });
      conversion = { ...conversion, status: 'done', done: conversion.total, left: 0, failures: result.failures };
      this.setConversion(conversion, generation);
      if (generation === this.generation) this.offer(result.zip, zipName(archive.entries, format));
    } catch (thrown) {
      const error = thrown instanceof CodecFailure ? thrown.error : null;
      const status = error?.code === 'cancelled' ? 'cancelled' : 'failed';
      const message = error?.message ?? (thrown instanceof Error ? thrown.message : String(thrown));
      this.setConversion({ ...conversion, status, left: null, message }, generation);
    }
  }

  /** Starts the zip's download and keeps a link to it for another try. */
  private offer(zip: Blob, name: string): void {
    if (this.downloadUrl) URL.revokeObjectURL(this.downloadUrl);
    this.downloadUrl = URL.createObjectURL(zip);
    const link = this.elements.download;
    link.href = this.downloadUrl;
    link.download = name;
    link.textContent = `Download ${name} again`;
    link.hidden = false;
    link.click();
  }

  private render(): void {
    const archive = this.store.state.archive;
    const { root, back, filter, sort, count, download } = this.elements;
    const wasShown = !root.hidden;
    root.hidden = !archive?.shown;
    back.hidden = !archive || archive.shown;
    if (!archive) {
      download.hidden = true;
      this.cards.show(null);
      showConversion(this.elements, null, false);
      return;
    }
    if (filter.value !== archive.filter) filter.value = archive.filter;
    if (sort.value !== archive.sort) sort.value = archive.sort;
    if (archive.conversion?.status === 'running') download.hidden = true;
    this.cards.show(archive);
    const read = archive.entries.filter((e) => e.state !== null).length;
    const shown = this.cards.shown;
    count.textContent = read < archive.entries.length
      ? `Reading ${read + 1} of ${archive.entries.length} files…`
      : `${archive.entries.length} files${shown < read ? `, ${shown} match the filter` : ''}`;
    count.dataset.reading = String(read < archive.entries.length);
    showConversion(this.elements, archive.conversion, read < archive.entries.length);
    if (archive.shown && !wasShown) {
      // Back from the viewer: where the gallery was, with the card that was opened in focus.
      root.scrollTop = this.scrollTop;
      if (this.opened) this.cards.focus(this.opened);
    }
  }
}
