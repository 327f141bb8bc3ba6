// Wiring: the app state, the codec worker, the 3D view, the sidebar, the downloads and the
// page's controls. What happens lives elsewhere: opening and conversion in app/opening.ts, the
// state rendered into the page in app/render.ts, the selection in app/selection.ts.
import './styles.css';
import { failure, OpeningController } from './app/opening';
import { renderInto } from './app/render';
import { followSelection } from './app/selection';
import { CodecBridge } from './codec/bridge';
import { Downloads } from './export/downloads';
import { Gallery, galleryElements } from './gallery/archive';
import { filesFromDrop } from './input/collect';
import { ChunkDetails } from './sidebar/details';
import { InspectionPanels } from './sidebar/inspection';
import { ChunkTree } from './sidebar/tree';
import { initialState, Store } from './state/store';
import { ToolbarMenu } from './ui/menu';
import { SidebarPanel } from './ui/sidebar';
import { watchCoverage } from './ui/covered';
import { Splitter } from './ui/splitter';
import { Tabs } from './ui/tabs';
import { progressAt } from './ui/progress';
import { backgroundsFor, Viewer } from './viewer/viewer';
import { STANDARD_VIEWS, viewForKey, type StandardView } from './viewer/views';

function element<T extends HTMLElement>(selector: string): T {
  const found = document.querySelector<T>(selector);
  if (!found) throw new Error(`the page has no ${selector}`);
  return found;
}

const params = new URLSearchParams(location.search);
const store = new Store(initialState);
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
const inspection = new InspectionPanels(store, bridge, element('[data-testid=validation]'), element('[data-testid=materials]'),
  Number(params.get('validatelimit')) || undefined);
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
// On a phone the drawer lies over the view: the model is drawn in what it leaves in sight.
watchCoverage(element('#viewport'), element('#sidebar'), (area) => viewer.setUncovered(area));
menu.onOpen = () => sidebar.closeDrawer(false);
sidebar.onOpen = () => menu.close(false);
const splitter = new Splitter(element('#splitter'), element('#sidebar'), element('.main'));
splitter.onToggle = () => {
  sidebar.toggle();
  // The splitter goes with the sidebar; the file button brings both back.
  if (!sidebar.shown) element('#btn-sidebar').focus();
};
const gallery = new Gallery(galleryElements(element), store, bridge);
const opening = new OpeningController({ store, bridge, viewer, tree, gallery, inspection, autoplay: params.get('autoplay') !== '0' });
gallery.onOpen = (file, textures) => void opening.openCard(file, textures);
renderInto({ store, viewer, downloads, element });
const select = followSelection({ store, bridge, viewer, tree, details, tabs });
tree.onSelect = select;
viewer.onPick = select;
inspection.materials.onSelect = select;
tabs.onShow = (panel) => inspection.panelShown(panel);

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
    void opening.ensureExports(model.key, [format]).then(() => {
      if (link.hasAttribute('href')) link.click();
    });
  });
}

function modelFromHash(): string | null {
  const match = /^#model=(.+)$/.exec(location.hash);
  return match?.[1] ? decodeURIComponent(match[1]) : null;
}

// ---- page → actions -----------------------------------------------------------------------

element<HTMLInputElement>('#file-input').addEventListener('change', (event) => {
  const input = event.target as HTMLInputElement;
  const files = Array.from(input.files ?? []);
  input.value = '';
  void opening.openFiles(files);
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
  opening.reading();
  filesFromDrop(event.dataTransfer).then((files) => opening.openFiles(files), (thrown: unknown) => opening.fail(failure(thrown, null)));
});

element('#btn-close').addEventListener('click', () => void opening.close());
element<HTMLSelectElement>('#model-list').addEventListener('change', (event) => {
  void opening.switchTo((event.target as HTMLSelectElement).value);
});
for (const radio of document.querySelectorAll<HTMLInputElement>('input[name=flavour]')) {
  radio.addEventListener('change', () => {
    if (!radio.checked) return;
    store.update({ flavour: radio.value === 'ascii' ? 'ascii' : 'binary' });
    const key = store.state.current;
    if (key) void opening.ensureExports(key);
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
  if (url) void opening.openUrl(url);
});

// Phones and tablets do not know .cob and .scn: with only those and image types their pickers
// would offer images alone. Any file may be picked there; opening sorts models from textures.
if (window.matchMedia('(pointer: coarse)').matches) {
  const input = element<HTMLInputElement>('#file-input');
  input.accept = `${input.accept},application/octet-stream,image/*`;
}

// Read-only looks for the browser tests: the camera (pinch-zoom must change its distance), and
// the codec workers (how many compiled the codec, how many calls a worker started ahead took).
if (params.has('testhooks')) {
  Object.defineProperty(window, 'cobwebOrbit', { get: () => viewer.orbit });
  Object.defineProperty(window, 'cobwebCodecWorkers', { get: () => bridge.workerCounts });
}

// ---- start --------------------------------------------------------------------------------

details.clear();
const first = modelFromHash();
void (first ? opening.openUrl(first) : opening.openSample());

if ('serviceWorker' in navigator && import.meta.env.PROD && !params.has('nosw')) {
  window.addEventListener('load', () => {
    navigator.serviceWorker.register('./sw.js').catch(() => {
      // Offline use is a bonus: the viewer works without it.
    });
  });
}
