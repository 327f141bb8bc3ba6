// The store rendered into the page: status, banner, progress, the model list and names, the
// current model's thumbnail, warnings, stats and links, the view toggles (into the viewer and
// the toolbar's pressed states). Runs after every update; each part only when its state changed.
import type { Downloads } from '../export/downloads';
import { showMissingTextures } from '../sidebar/missing';
import { showThumbnail } from '../sidebar/thumbnail';
import { showWarnings, watchWarningsToggle } from '../sidebar/warnings';
import type { AppState, Flavour, Model, Store } from '../state/store';
import { showError } from '../ui/banner';
import { ModelList } from '../ui/model-list';
import { showStats } from '../ui/stats';
import type { Viewer } from '../viewer/viewer';

export interface RenderParts {
  store: Store;
  viewer: Viewer;
  downloads: Downloads;
  element: <T extends HTMLElement>(selector: string) => T;
}

export function renderInto(parts: RenderParts): void {
  const { store, viewer, downloads, element } = parts;
  const progressBar = element<HTMLProgressElement>('#progress');
  const modelList = new ModelList(element<HTMLSelectElement>('#model-list'));
  watchWarningsToggle(element('#warnings-box'));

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

  /** What the file itself says, beside the view: its thumbnail, warnings and missing textures. */
  function showOpened(model: Model | null): void {
    if (!model) {
      // The last model was closed: nothing of it stays beside the empty view.
      void showThumbnail(element('#thumbnail'), null);
      showWarnings(element('#warnings-box'), []);
      showMissingTextures(element('#missing-textures'), []);
      element('#hint').hidden = false;
      return;
    }
    const result = model.result;
    if (!result) return;
    void showThumbnail(element('#thumbnail'), result.thumbnail);
    showWarnings(element('#warnings-box'), [...result.info.warnings, ...result.warnings]);
    showMissingTextures(element('#missing-textures'), result.stats?.missingTextures ?? []);
    element('#hint').hidden = true;
  }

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
    const model = store.model;
    if (state.models !== previous.models || state.current !== previous.current) {
      modelList.show(state.models, state.current);
      element<HTMLButtonElement>('#btn-close').disabled = !model;
      document.title = model ? `${model.name} — cobweb` : 'cobweb — trueSpace viewer';
      for (const label of document.querySelectorAll('[data-file-name]')) label.textContent = model?.name ?? 'cobweb';
      const before = previous.models.find((m) => m.key === previous.current);
      if (state.current !== previous.current || model?.result !== before?.result) showOpened(model);
    }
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
}
