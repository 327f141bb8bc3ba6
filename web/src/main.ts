// Wiring: the app state, the codec worker, the 3D view, the sidebar and the downloads.
import './styles.css';
import { CodecBridge, CodecFailure } from './codec/bridge';
import type { CodecError, ExportFormat, FilePayload, ModelSource } from './codec/protocol';
import { Downloads, ON_DEMAND } from './export/downloads';
import { Gallery, galleryElements } from './gallery/archive';
import { classify, dropPath, filesFromDrop } from './input/collect';
import { ChunkDetails } from './sidebar/details';
import { InspectionPanels } from './sidebar/inspection';
import { showMissingTextures } from './sidebar/missing';
import { showThumbnail } from './sidebar/thumbnail';
import { ChunkTree } from './sidebar/tree';
import { showWarnings } from './sidebar/warnings';
import { initialState, Store, type Flavour, type Model } from './state/store';
import { showError } from './ui/banner';
import { ToolbarMenu } from './ui/menu';
import { SidebarPanel } from './ui/sidebar';
import { Tabs } from './ui/tabs';
import { Splitter } from './ui/splitter';
import { progressAt } from './ui/progress';
import { showStats } from './ui/stats';
import { backgroundsFor, Viewer } from './viewer/viewer';
import { STANDARD_VIEWS, viewForKey, type StandardView } from './viewer/views';

function element<T extends HTMLElement>(selector: string): T {
  const found = document.querySelector<T>(selector);
  if (!found) throw new Error(`the page has no ${selector}`);
  return found;
}

const params = new URLSearchParams(location.search);
const store = new Store(initialState);
const progressBar = element<HTMLProgressElement>('#progress');
const bridge = new CodecBridge({
  timeoutMs: Number(params.get('timeout')) || 120_000,
  idleMs: Number(params.get('idle')) || 60_000,
  testHooks: params.has('testhooks'),
  onProgress: (stage, fraction) => store.update({ progress: progressAt(stage, fraction) }),
});
const viewer = new Viewer(element('#viewport'), {
  lighting: params.get('lighting'),
  antialias: params.has('aa') ? params.get('aa') !== '0' : null,
  stagedUploads: params.get('upload') !== 'plain',
  bvh: params.get('picking') !== 'plain',
});
const tree = new ChunkTree(element('[data-testid=chunk-tree]'));
const details = new ChunkDetails(element('#details'));
const tabs = new Tabs(element('#about-tabs'));
const inspection = new InspectionPanels(store, bridge, element('[data-testid=validation]'), element('[data-testid=materials]'));
inspection.materials.onSelect = (chunk) => void select(chunk);
const downloads = new Downloads({
  cob: element('[data-testid=download-cob]'),
  glb: element('[data-testid=download-glb]'),
  gltf: element('[data-testid=download-gltf]'),
  obj: element('[data-testid=download-obj]'),
  stl: element('[data-testid=download-stl]'),
  imported: element('[data-testid=download-imported]'),
});
const menu = new ToolbarMenu(element('#btn-menu'), element('#toolbar'));
const sidebar = new SidebarPanel({
  sidebar: element('#sidebar'),
  main: element('.main'),
  toggle: element('#btn-sidebar'),
  close: element('#btn-sidebar-close'),
});
menu.onOpen = () => sidebar.closeDrawer(false);
sidebar.onOpen = () => menu.close(false);
const splitter = new Splitter(element('#splitter'), element('#sidebar'), element('.main'));
splitter.onToggle = () => {
  sidebar.toggle();
  // The splitter goes with the sidebar; the file button brings both back.
  if (!sidebar.shown) element('#btn-sidebar').focus();
};
// OBJ and STL are made on the first click; the click is replayed once the link has its URL.
for (const testid of ['download-obj', 'download-stl']) {
  const link = element<HTMLAnchorElement>(`[data-testid=${testid}]`);
  link.addEventListener('click', (event) => {
    const format = downloads.onDemand(link);
    const model = store.model;
    if (!format || link.hasAttribute('href') || !model?.result) return;
    event.preventDefault();
    if (link.getAttribute('aria-disabled') === 'true') return;
    link.setAttribute('aria-disabled', 'true');
    void ensureExports(model.key, [format]).then(() => {
      if (link.hasAttribute('href')) link.click();
    });
  });
}
const gallery = new Gallery(galleryElements(element), store, bridge);
gallery.onOpen = (file, textures) => {
  // The drop's models are in the list already (by the same payload); a card opens its own.
  const listed = store.state.models.find((m) => m.source.kind === 'file' && m.source.file === file);
  void (listed ? switchTo(listed.key) : open(blankModel(file.name, { kind: 'file', file }, textures), null));
};
const autoplay = params.get('autoplay') !== '0';
let nextKey = 1;

// ---- state → page -------------------------------------------------------------------------

store.subscribe((state, previous) => {
  if (state.status !== previous.status) document.body.dataset.state = state.status;
  if (state.error !== previous.error) showError(element('[data-testid=error]'), state.error);
  if (state.progress !== previous.progress || state.status !== previous.status) {
    progressBar.hidden = state.status !== 'loading';
    if (state.progress) {
      progressBar.value = state.progress.value;
      progressBar.title = state.progress.stage;
      progressBar.dataset.stage = state.progress.stage;
    } else {
      progressBar.removeAttribute('value');
      delete progressBar.dataset.stage;
    }
  }
  if (state.models !== previous.models || state.current !== previous.current) {
    renderModelList();
    document.title = store.model ? `${store.model.name} — cobweb` : 'cobweb — trueSpace viewer';
    for (const label of document.querySelectorAll('[data-file-name]')) label.textContent = store.model?.name ?? 'cobweb';
  }
  const model = store.model;
  if (state.selected !== previous.selected || state.current !== previous.current) {
    // With the drawer closed, the file button says what a tap selected.
    const chunk = state.selected === null ? undefined : model?.result?.info.chunks[state.selected];
    element('#selection-label').textContent = chunk ? `${chunk.type}${chunk.name ? ` ${chunk.name}` : ''}` : '';
  }
  if (state.current !== previous.current || state.models !== previous.models || state.flavour !== previous.flavour) {
    downloads.show(model, state.flavour);
    showStats(element('[data-testid=stats]'), model);
    showFlavours(model, state.flavour);
  }
  if (state.wireframe !== previous.wireframe) viewer.setWireframe(state.wireframe);
  if (state.grid !== previous.grid) viewer.setGrid(state.grid);
  if (state.background !== previous.background) viewer.setBackground(state.background);
  if (state.playing !== previous.playing) viewer.setPlaying(state.playing);
  if (state.projection !== previous.projection) viewer.setProjection(state.projection);
  pressed('#btn-projection', state.projection === 'orthographic');
  pressed('#btn-wireframe', state.wireframe);
  pressed('#btn-grid', state.grid);
  pressed('#btn-play', state.playing);
  const play = element<HTMLButtonElement>('#btn-play');
  play.hidden = !viewer.hasAnimation;
  play.textContent = state.playing ? 'Pause' : 'Play';
  element('#btn-background').textContent = `Background: ${state.background}`;
});

function pressed(selector: string, on: boolean): void {
  element(selector).setAttribute('aria-pressed', String(on));
}

/** The export flavours: the other flavour is offered only when the codec says it can hold the
 * file (info.flavour_bound is its reason when not), so a download never fails. */
function showFlavours(model: Model | null, flavour: Flavour): void {
  const info = model?.result?.info;
  const bound = info?.flavour_bound;
  if (bound && info && flavour !== info.flavour) {
    store.update({ flavour: info.flavour });
    return;
  }
  for (const radio of document.querySelectorAll<HTMLInputElement>('input[name=flavour]')) {
    const off = Boolean(bound) && radio.value !== info?.flavour;
    radio.disabled = off;
    radio.checked = radio.value === flavour;
    const label = radio.closest('label');
    if (label) label.title = off ? `Cannot write ${radio.value === 'ascii' ? 'ASCII' : 'binary'}: ${bound}` : '';
    if (off) radio.dataset.reason = bound; else delete radio.dataset.reason;
  }
}

function renderModelList(): void {
  const list = element<HTMLSelectElement>('#model-list');
  const opened = store.state.models;
  list.hidden = opened.length < 2;
  list.replaceChildren(...opened.map((model) => {
    const option = document.createElement('option');
    option.value = model.key;
    option.textContent = model.name;
    option.selected = model.key === store.state.current;
    return option;
  }));
}

// ---- opening ------------------------------------------------------------------------------

function fail(error: CodecError): void {
  if (error.code === 'cancelled') return;
  store.update({ status: 'error', error, progress: null });
}

function failure(thrown: unknown, file: string | null): CodecError {
  if (thrown instanceof CodecFailure) return thrown.error;
  const message = thrown instanceof Error ? thrown.message : String(thrown);
  return { code: 'internal', message: file ? `${file}: ${message}` : message, file, chunk: null, offset: null, line: null, column: null };
}

function payload(file: File): FilePayload {
  // The File itself goes to the worker (a reference, no copy); the worker reads it.
  const path = dropPath(file);
  return path ? { name: file.name, blob: file, path } : { name: file.name, blob: file };
}

const NOTHING: CodecError = {
  code: 'no-model', message: 'Nothing to open: drop .cob or .scn files (and their textures), a folder or a .zip of them, or .glb, .gltf or .obj models to convert.',
  file: null, chunk: null, offset: null, line: null, column: null,
};

/** Opens files the user dropped or picked: models go into the list, images are their textures,
 *  a .zip is read (in the worker) into both; several models open the gallery as well. */
async function openFiles(files: readonly File[]): Promise<void> {
  const dropped = classify(files.map(payload));
  if (dropped.models.length === 0 && dropped.images.length === 0 && dropped.zips.length === 0 && dropped.foreign.length === 0) {
    fail(NOTHING);
    return;
  }
  if (dropped.foreign.length > 0) {
    // glTF, GLB and OBJ models are converted into trueSpace files first.
    const raw = classify(files);
    await openForeign(raw.foreign, raw.companions, raw.models, raw.images);
    return;
  }
  if (bridge.busy) bridge.restart();
  store.update({ status: 'loading', error: null, progress: progressAt('reading the drop') });
  try {
    const unzipped: FilePayload[] = [];
    for (const zip of dropped.zips) unzipped.push(...await bridge.unzip(zip));
    const { models, images: textures } = classify([...dropped.models, ...dropped.images, ...unzipped]);
    if (models.length === 0 && textures.length === 0) {
      fail(NOTHING);
      return;
    }
    const current = store.model;
    if (models.length === 0 && current) {
      // Only images: they are the textures of the model on screen.
      await open({ ...current, key: `m${nextKey++}`, textures: [...current.textures, ...textures] }, current.key);
      return;
    }
    const added = models.map((file) => blankModel(file.name, { kind: 'file', file }, textures));
    const first = added[0];
    if (!first) return;
    const opening = open(first, null, added.slice(1));
    // After the first model's job is sent, so the view does not wait for the cards.
    if (models.length > 1) gallery.start(models, textures);
    else gallery.close();
    await opening;
  } catch (thrown) {
    fail(failure(thrown, null));
  }
}

/** Converts dropped glTF/GLB/OBJ models into trueSpace files (in the chosen flavour) and opens
 *  those, with the .cob files dropped beside them. */
async function openForeign(foreign: File[], companions: File[], models: File[], images: File[]): Promise<void> {
  if (bridge.busy) bridge.restart();
  store.update({ status: 'loading', error: null, progress: progressAt('reading the drop') });
  try {
    const added: Model[] = [];
    for (const file of foreign) {
      const made = await bridge.importModel(payload(file), companions.map(payload), store.state.flavour);
      const cob = new File([made.model.blob], made.model.name);
      const textures = made.textures.map((t) => payload(new File([t.blob], t.name)));
      added.push({ ...blankModel(made.model.name, { kind: 'file', file: payload(cob) }, textures), imported: made.zip });
    }
    const textures = images.map(payload);
    for (const file of models) added.push(blankModel(file.name, { kind: 'file', file: payload(file) }, textures));
    const first = added[0];
    if (first) await open(first, null, added.slice(1));
  } catch (thrown) {
    fail(failure(thrown, null));
  }
}

function blankModel(name: string, source: ModelSource, textures: FilePayload[]): Model {
  return { key: `m${nextKey++}`, name, source, textures, result: null, counts: null, exports: {} };
}

/** Opens `model`; on success it replaces `replacing` (or joins the list, with `others` after it). */
async function open(model: Model, replacing: string | null, others: Model[] = []): Promise<void> {
  store.update({ status: 'loading', error: null });
  try {
    const result = await bridge.open(model.key, model.source, model.textures);
    performance.mark('cobweb:opened');
    store.update({ progress: progressAt('showing') });
    const opened: Model = { ...model, name: result.name || model.name, result };
    const kept = store.state.models.filter((m) => m.key !== replacing && m.name !== opened.name && !others.some((o) => o.name === m.name));
    for (const old of store.state.models) if (!kept.includes(old)) bridge.forget(old.key);
    store.update({ models: [...kept, opened, ...others], current: opened.key, selected: null });
    await present(opened);
  } catch (thrown) {
    fail(failure(thrown, model.name));
  }
}

/** Puts an opened model on screen: the tree, the 3D view, the thumbnail, warnings and links. */
async function present(model: Model): Promise<void> {
  const result = model.result;
  if (!result) return;
  details.clear();
  void showThumbnail(element('#thumbnail'), result.thumbnail);
  showWarnings(element('#warnings'), [...result.info.warnings, ...result.warnings]);
  showMissingTextures(element('#missing-textures'), result.stats?.missingTextures ?? []);
  element('#hint').hidden = true;
  if (!result.glb) {
    viewer.clear();
    tree.show(result.info.chunks, new Set());
    fail(result.glbError ?? failure(new Error('no glTF'), model.name));
    // The file itself was read: it can still be written again in either flavour.
    void ensureExports(model.key, ['ascii', 'binary']).then(() => inspection.inspect(model));
    return;
  }
  try {
    const counts = await viewer.show(result.glb);
    if (store.state.current !== model.key) return;
    tree.show(result.info.chunks, viewer.taggedChunks());
    store.updateModel(model.key, { counts });
    const playing = autoplay && viewer.hasAnimation;
    viewer.setPlaying(playing); // the new model's mixer, even if the state already says playing
    store.update({ status: 'ready', progress: null, playing });
  } catch (thrown) {
    if (thrown instanceof Error && thrown.message === 'superseded') return;
    tree.show(result.info.chunks, new Set());
    fail(failure(thrown, model.name));
    return;
  }
  // After the exports the links need: the validator is the slowest of the worker's jobs.
  void ensureExports(model.key).then(() => inspection.inspect(model));
}

/** Fetches the exports the download links need (in the background, after the first frame). */
async function ensureExports(key: string, only?: ExportFormat[]): Promise<void> {
  const model = store.state.models.find((m) => m.key === key);
  if (!model?.result) return;
  // The links' usual exports, or of `only` those and the on-demand ones (OBJ, STL) asked for.
  const usual = Downloads.missing(model, store.state.flavour);
  const wanted = only ? only.filter((f) => usual.includes(f) || (ON_DEMAND.includes(f) && !model.exports[f])) : usual;
  for (const format of wanted) {
    try {
      const result = await bridge.export({ key, model: model.source, textures: model.textures }, format as ExportFormat);
      const latest = store.state.models.find((m) => m.key === key);
      if (latest) store.updateModel(key, { exports: { ...latest.exports, [format]: result } });
    } catch (thrown) {
      // An export that fails is named in the banner, unless the banner already says why.
      if (store.state.current === key && !store.state.error) fail(failure(thrown, model.name));
      return;
    }
  }
}

async function switchTo(key: string): Promise<void> {
  const model = store.state.models.find((m) => m.key === key);
  if (!model || key === store.state.current) return;
  if (bridge.busy) bridge.restart();
  if (!model.result) {
    await open(model, key);
    return;
  }
  store.update({ current: key, selected: null, status: 'loading', error: null });
  await present(model);
}

async function openSample(): Promise<void> {
  await open(blankModel('sample.cob', { kind: 'sample' }, []), null);
}

async function openUrl(url: string): Promise<void> {
  if (bridge.busy) bridge.restart();
  store.update({ status: 'loading', error: null, progress: progressAt('fetching') });
  const name = decodeURIComponent(new URL(url, location.href).pathname.split('/').pop() || 'model.cob');
  try {
    const response = await fetch(url);
    if (!response.ok) throw new Error(`HTTP ${response.status}`);
    const blob = await response.blob();
    await open(blankModel(name, { kind: 'file', file: { name, blob } }, []), null);
  } catch (thrown) {
    fail({ code: 'fetch', message: `${name}: could not be fetched from ${url} (${thrown instanceof Error ? thrown.message : String(thrown)})`, file: name, chunk: null, offset: null, line: null, column: null });
  }
}

function modelFromHash(): string | null {
  const match = /^#model=(.+)$/.exec(location.hash);
  return match?.[1] ? decodeURIComponent(match[1]) : null;
}

// ---- selection ----------------------------------------------------------------------------

let detailsJob = 0;
async function select(index: number | null): Promise<void> {
  store.update({ selected: index });
  if (index !== null) tabs.show('details');
  tree.select(index);
  viewer.select(index);
  const model = store.model;
  const chunk = index === null ? undefined : model?.result?.info.chunks[index];
  if (!model || !chunk || index === null) {
    details.clear();
    return;
  }
  const job = ++detailsJob;
  try {
    const result = await bridge.chunk({ key: model.key, model: model.source, textures: model.textures }, index, 64 * 1024);
    if (job === detailsJob) details.show(chunk, result);
  } catch (thrown) {
    if (job === detailsJob) details.clear(failure(thrown, model.name).message);
  }
}

tree.onSelect = (index) => void select(index);
viewer.onPick = (index) => void select(index);

// ---- page → actions -----------------------------------------------------------------------

element<HTMLInputElement>('#file-input').addEventListener('change', (event) => {
  const input = event.target as HTMLInputElement;
  const files = Array.from(input.files ?? []);
  input.value = '';
  void openFiles(files);
});

document.addEventListener('dragover', (event) => {
  event.preventDefault();
  if (event.dataTransfer) event.dataTransfer.dropEffect = 'copy';
  document.body.classList.add('dragging');
});
document.addEventListener('dragleave', (event) => {
  if (event.relatedTarget === null) document.body.classList.remove('dragging');
});
document.addEventListener('drop', (event) => {
  event.preventDefault();
  document.body.classList.remove('dragging');
  if (!event.dataTransfer) return;
  // Loading starts now: walking a folder can take a while before any file is known.
  store.update({ status: 'loading', error: null, progress: progressAt('reading the drop') });
  filesFromDrop(event.dataTransfer).then(openFiles, (thrown: unknown) => fail(failure(thrown, null)));
});

element<HTMLSelectElement>('#model-list').addEventListener('change', (event) => {
  void switchTo((event.target as HTMLSelectElement).value);
});
for (const radio of document.querySelectorAll<HTMLInputElement>('input[name=flavour]')) {
  radio.addEventListener('change', () => {
    if (!radio.checked) return;
    store.update({ flavour: radio.value === 'ascii' ? 'ascii' : 'binary' });
    const key = store.state.current;
    if (key) void ensureExports(key);
  });
}

const actions = {
  frame: () => viewer.frame(),
  wireframe: () => store.update({ wireframe: !store.state.wireframe }),
  grid: () => store.update({ grid: !store.state.grid }),
  background: () => {
    const choices = backgroundsFor(viewer.lighting);
    const at = choices.indexOf(store.state.background);
    store.update({ background: choices[(at + 1) % choices.length] ?? 'theme' });
  },
  play: () => store.update({ playing: !store.state.playing }),
  projection: () => store.update({ projection: store.state.projection === 'orthographic' ? 'perspective' : 'orthographic' }),
  view: (view: StandardView) => viewer.setView(view),
  screenshot: async () => {
    const blob = await viewer.screenshot();
    const link = document.createElement('a');
    link.href = URL.createObjectURL(blob);
    link.download = `${(store.model?.name ?? 'cobweb').replace(/\.[^.]+$/, '')}.png`;
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 10_000);
  },
};
element('#btn-frame').addEventListener('click', actions.frame);
element('#btn-wireframe').addEventListener('click', actions.wireframe);
element('#btn-grid').addEventListener('click', actions.grid);
element('#btn-background').addEventListener('click', actions.background);
element('#btn-play').addEventListener('click', actions.play);
element('#btn-projection').addEventListener('click', actions.projection);
element<HTMLSelectElement>('#view-select').addEventListener('change', (event) => {
  const select = event.target as HTMLSelectElement;
  const view = STANDARD_VIEWS.find((v) => v === select.value);
  // Back to the prompt: choosing the same view again after orbiting works.
  select.value = '';
  if (view) actions.view(view);
});
element('#btn-screenshot').addEventListener('click', () => void actions.screenshot());

window.addEventListener('keydown', (event) => {
  const target = event.target as HTMLElement;
  if (target.closest('input, select, textarea, [contenteditable]')) return;
  // The number keys (row or numpad) by where they are, so Shift+1 is not '!'.
  const view = event.metaKey || event.altKey ? null : viewForKey(event.code, event.shiftKey || event.ctrlKey);
  if (view) {
    event.preventDefault();
    if (view === 'toggle') actions.projection();
    else actions.view(view);
    return;
  }
  if (event.ctrlKey || event.metaKey || event.altKey) return;
  const action = ({ f: actions.frame, w: actions.wireframe, g: actions.grid } as Record<string, () => void>)[event.key.toLowerCase()];
  if (!action) return;
  event.preventDefault();
  action();
});

window.addEventListener('hashchange', () => {
  const url = modelFromHash();
  if (url) void openUrl(url);
});

// Phones and tablets do not know .cob and .scn: with only those and image types their pickers
// would offer images alone. Any file may be picked there; opening sorts models from textures.
if (window.matchMedia('(pointer: coarse)').matches) {
  const input = element<HTMLInputElement>('#file-input');
  input.accept = `${input.accept},application/octet-stream,image/*`;
}

// A read-only look at the camera for the browser tests (pinch-zoom must change its distance).
if (params.has('testhooks')) Object.defineProperty(window, 'cobwebOrbit', { get: () => viewer.orbit });

// ---- start --------------------------------------------------------------------------------

details.clear();
const first = modelFromHash();
void (first ? openUrl(first) : openSample());

if ('serviceWorker' in navigator && import.meta.env.PROD && !params.has('nosw')) {
  window.addEventListener('load', () => {
    navigator.serviceWorker.register('./sw.js').catch(() => {
      // Offline use is a bonus: the viewer works without it.
    });
  });
}
