// Opening and conversion: files, folders, zips, foreign models, URLs and the sample become models
// in the store; the current one goes on screen and its exports and inspection are fetched.
// Each opening has an AbortSignal: a newer one aborts it (and restarts a busy worker), and
// whatever the older one was still waiting for is dropped when it comes back.
import { CodecFailure, type CodecBridge } from '../codec/bridge';
import type { CodecError, ExportFormat, FilePayload, ModelSource } from '../codec/protocol';
import { Downloads, ON_DEMAND } from '../export/downloads';
import type { Gallery } from '../gallery/archive';
import { classify, dropPath } from '../input/collect';
import type { InspectionPanels } from '../sidebar/inspection';
import type { ChunkTree } from '../sidebar/tree';
import type { Model, Store } from '../state/store';
import { progressAt } from '../ui/progress';
import type { SceneCounts, Viewer } from '../viewer/viewer';

export interface OpeningParts {
  store: Store;
  bridge: CodecBridge;
  viewer: Viewer;
  tree: ChunkTree;
  gallery: Gallery;
  inspection: InspectionPanels;
  /** Play a model's animations as soon as it is on screen. */
  autoplay: boolean;
}

const NOTHING: CodecError = {
  code: 'no-model', message: 'Nothing to open: drop .cob or .scn files (and their textures), a folder or a .zip of them, or .glb, .gltf or .obj models to convert.',
  file: null, chunk: null, offset: null, line: null, column: null,
};

export function failure(thrown: unknown, file: string | null): CodecError {
  if (thrown instanceof CodecFailure) return thrown.error;
  const message = thrown instanceof Error ? thrown.message : String(thrown);
  return { code: 'internal', message: file ? `${file}: ${message}` : message, file, chunk: null, offset: null, line: null, column: null };
}

function payload(file: File): FilePayload {
  // The File itself goes to the worker (a reference, no copy); the worker reads it.
  const path = dropPath(file);
  return path ? { name: file.name, blob: file, path } : { name: file.name, blob: file };
}

export class OpeningController {
  private nextKey = 1;
  private opening: AbortController | null = null;

  constructor(private readonly parts: OpeningParts) {}

  private get store(): Store {
    return this.parts.store;
  }

  /** A new opening: the one before is aborted and a busy worker restarted (its job is stale),
   *  unless `restart` is false (a gallery card: the card being read is only one file). */
  private begin(restart = true): AbortSignal {
    this.opening?.abort();
    this.opening = new AbortController();
    if (restart && this.parts.bridge.busy) this.parts.bridge.restart();
    return this.opening.signal;
  }

  fail(error: CodecError, signal?: AbortSignal): void {
    if (error.code === 'cancelled' || signal?.aborted) return;
    this.store.update({ status: 'error', error, progress: null });
  }

  /** The page is reading a drop (walking a folder can take a while before any file is known). */
  reading(): void {
    this.store.update({ status: 'loading', error: null, progress: progressAt('reading the drop') });
  }

  /** Opens files the user dropped or picked: models go into the list, images are their textures,
   *  a .zip is read (in the worker) into both; several models open the gallery as well. */
  async openFiles(files: readonly File[]): Promise<void> {
    const dropped = classify(files.map(payload));
    if (dropped.models.length === 0 && dropped.images.length === 0 && dropped.zips.length === 0 && dropped.foreign.length === 0) {
      this.fail(NOTHING);
      return;
    }
    if (dropped.foreign.length > 0) {
      // glTF, GLB and OBJ models are converted into trueSpace files first.
      const raw = classify(files);
      await this.openForeign(raw.foreign, raw.companions, raw.models, raw.images);
      return;
    }
    const signal = this.begin();
    this.reading();
    try {
      const unzipped: FilePayload[] = [];
      for (const zip of dropped.zips) unzipped.push(...await this.parts.bridge.unzip(zip));
      if (signal.aborted) return;
      const { models, images: textures } = classify([...dropped.models, ...dropped.images, ...unzipped]);
      if (models.length === 0 && textures.length === 0) {
        this.fail(NOTHING);
        return;
      }
      const current = this.store.model;
      if (models.length === 0 && current) {
        // Only images: they are the textures of the model on screen.
        await this.open({ ...current, key: this.key(), textures: [...current.textures, ...textures], inspection: undefined }, current.key, [], signal);
        return;
      }
      const added = models.map((file) => this.blank(file.name, { kind: 'file', file }, textures));
      const first = added[0];
      if (!first) return;
      const opening = this.open(first, null, added.slice(1), signal);
      // After the first model's job is sent, so the view does not wait for the cards.
      if (models.length > 1) this.parts.gallery.start(models, textures);
      else this.parts.gallery.close();
      await opening;
    } catch (thrown) {
      this.fail(failure(thrown, null), signal);
    }
  }

  /** Converts dropped glTF/GLB/OBJ models into trueSpace files (in the chosen flavour) and opens
   *  those, with the .cob files dropped beside them. */
  private async openForeign(foreign: File[], companions: File[], models: File[], images: File[]): Promise<void> {
    const signal = this.begin();
    this.reading();
    try {
      const added: Model[] = [];
      for (const file of foreign) {
        const made = await this.parts.bridge.importModel(payload(file), companions.map(payload), this.store.state.flavour);
        if (signal.aborted) return;
        const cob = new File([made.model.blob], made.model.name);
        const textures = made.textures.map((t) => payload(new File([t.blob], t.name)));
        added.push({ ...this.blank(made.model.name, { kind: 'file', file: payload(cob) }, textures), imported: made.zip });
      }
      const textures = images.map(payload);
      for (const file of models) added.push(this.blank(file.name, { kind: 'file', file: payload(file) }, textures));
      const first = added[0];
      if (first) await this.open(first, null, added.slice(1), signal);
    } catch (thrown) {
      this.fail(failure(thrown, null), signal);
    }
  }

  private key(): string {
    return `m${this.nextKey++}`;
  }

  blank(name: string, source: ModelSource, textures: FilePayload[]): Model {
    return { key: this.key(), name, source, textures, result: null, counts: null, exports: {} };
  }

  /** Opens `model`; on success it replaces `replacing` (or joins the list, with `others` after it). */
  private async open(model: Model, replacing: string | null, others: Model[], signal: AbortSignal): Promise<void> {
    const { store, bridge, viewer } = this.parts;
    store.update({ status: 'loading', error: null });
    try {
      const result = await bridge.open(model.key, model.source, model.textures);
      if (signal.aborted) return;
      performance.mark('cobweb:opened');
      // The model goes to the GPU before the page around it changes (the list, the file's
      // name, the links, even the progress bar): the GPU process would draw their repaint
      // first, and with a software GPU that held the upload back (71 MB sphere: 70-85 ms before
      // its first slice could go, against 4-35; from the reply to the first frame 137-165 ms
      // against 62-134). present() reports what this showing brings, success or error.
      const shown = result.glb ? viewer.show(result.glb, signal) : null;
      await shown?.catch(() => undefined);
      if (signal.aborted) return;
      store.update({ progress: progressAt('showing') });
      const opened: Model = { ...model, name: result.name || model.name, result };
      const kept = store.state.models.filter((m) => m.key !== replacing && m.name !== opened.name && !others.some((o) => o.name === m.name));
      for (const old of store.state.models) if (!kept.includes(old)) bridge.forget(old.key);
      store.update({ models: [...kept, opened, ...others], current: opened.key, selected: null });
      await this.present(opened, signal, shown);
    } catch (thrown) {
      this.fail(failure(thrown, model.name), signal);
    }
  }

  /** Puts an opened model on screen: the tree, the 3D view (or what `shown`, its showing
   *  begun already, brings), then its exports and inspection. */
  private async present(model: Model, signal: AbortSignal, shown: Promise<SceneCounts | null> | null = null): Promise<void> {
    const result = model.result;
    if (!result) return;
    const { store, viewer, tree } = this.parts;
    if (!result.glb) {
      viewer.clear();
      tree.show(result.info.chunks, new Set());
      this.fail(result.glbError ?? failure(new Error('no glTF'), model.name), signal);
      // The file itself was read: it can still be written again in either flavour.
      void this.ensureExports(model.key, ['ascii', 'binary']).then(() => this.parts.inspection.inspect(model));
      return;
    }
    try {
      const counts = await (shown ?? viewer.show(result.glb, signal));
      if (!counts) return;
      tree.show(result.info.chunks, viewer.taggedChunks());
      store.updateModel(model.key, { counts });
      const playing = this.parts.autoplay && viewer.hasAnimation;
      viewer.setPlaying(playing); // the new model's mixer, even if the state already says playing
      store.update({ status: 'ready', progress: null, playing });
    } catch (thrown) {
      if (signal.aborted) return;
      tree.show(result.info.chunks, new Set());
      this.fail(failure(thrown, model.name), signal);
      return;
    }
    // After the exports the links need: the validator is the slowest of the worker's jobs.
    void this.ensureExports(model.key).then(() => this.parts.inspection.inspect(model));
  }

  /** Fetches the exports the download links need (in the background, after the first frame). */
  async ensureExports(key: string, only?: ExportFormat[]): Promise<void> {
    const { store, bridge } = this.parts;
    const model = store.state.models.find((m) => m.key === key);
    if (!model?.result) return;
    // The links' usual exports, or of `only` those and the on-demand ones (OBJ, STL) asked for.
    const usual = Downloads.missing(model, store.state.flavour);
    const wanted = only ? only.filter((f) => usual.includes(f) || (ON_DEMAND.includes(f) && !model.exports[f])) : usual;
    for (const format of wanted) {
      try {
        const result = await bridge.export({ key, model: model.source, textures: model.textures }, format);
        const latest = store.state.models.find((m) => m.key === key);
        if (latest) store.updateModel(key, { exports: { ...latest.exports, [format]: result } });
      } catch (thrown) {
        // An export that fails is named in the banner, unless the banner already says why.
        if (store.state.current === key && !store.state.error) this.fail(failure(thrown, model.name));
        return;
      }
    }
  }

  async switchTo(key: string): Promise<void> {
    const model = this.store.state.models.find((m) => m.key === key);
    if (!model || key === this.store.state.current) return;
    const signal = this.begin();
    if (!model.result) {
      await this.open(model, key, [], signal);
      return;
    }
    this.store.update({ current: key, selected: null, status: 'loading', error: null });
    await this.present(model, signal);
  }

  /** Closes a model: the worker lets its document go, the store its GLB, exports and inspection,
   *  the view its scene. The next model in the list goes on screen, or the page is empty again. */
  async close(key: string | null = this.store.state.current): Promise<void> {
    const { store, bridge, viewer, tree } = this.parts;
    const model = store.state.models.find((m) => m.key === key);
    if (!model) return;
    const at = store.state.models.indexOf(model);
    const models = store.state.models.filter((m) => m !== model);
    bridge.forget(model.key);
    if (store.state.current !== model.key) {
      store.update({ models });
      return;
    }
    const signal = this.begin();
    viewer.clear();
    tree.clear();
    // A worker whose memory grew for a big file keeps it until it stops: stopped now, it gives it
    // back at once (the models still listed are reopened from their Blobs when next asked for).
    bridge.release();
    const next = models[Math.min(at, models.length - 1)];
    store.update({ models, current: null, selected: null, error: null, progress: null, status: next ? 'loading' : 'empty', playing: false });
    if (next && !signal.aborted) await this.switchTo(next.key);
  }

  /** A gallery card: the drop's models are in the list already (by the same payload); a card opens its own. */
  async openCard(file: FilePayload, textures: FilePayload[]): Promise<void> {
    const listed = this.store.state.models.find((m) => m.source.kind === 'file' && m.source.file === file);
    if (listed) await this.switchTo(listed.key);
    else await this.open(this.blank(file.name, { kind: 'file', file }, textures), null, [], this.begin(false));
  }

  async openSample(): Promise<void> {
    await this.open(this.blank('sample.cob', { kind: 'sample' }, []), null, [], this.begin());
  }

  async openUrl(url: string): Promise<void> {
    const signal = this.begin();
    this.store.update({ status: 'loading', error: null, progress: progressAt('fetching') });
    const name = decodeURIComponent(new URL(url, location.href).pathname.split('/').pop() || 'model.cob');
    try {
      const response = await fetch(url, { signal });
      if (!response.ok) throw new Error(`HTTP ${response.status}`);
      const blob = await response.blob();
      await this.open(this.blank(name, { kind: 'file', file: { name, blob } }, []), null, [], signal);
    } catch (thrown) {
      if (signal.aborted) return;
      this.fail({ code: 'fetch', message: `${name}: could not be fetched from ${url} (${thrown instanceof Error ? thrown.message : String(thrown)})`, file: name, chunk: null, offset: null, line: null, column: null });
    }
  }
}
