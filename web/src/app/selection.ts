// The selection, one value in the store: the tree, the view and the materials list set it, and
// this follows it everywhere (the tree's row, the view's outline, the details of the chunk, which
// the worker decodes, shown in their tab).
import type { CodecBridge } from '../codec/bridge';
import type { ChunkDetails } from '../sidebar/details';
import type { ChunkTree } from '../sidebar/tree';
import type { Store } from '../state/store';
import type { Tabs } from '../ui/tabs';
import type { Viewer } from '../viewer/viewer';
import { failure } from './opening';

export interface SelectionParts {
  store: Store;
  bridge: CodecBridge;
  viewer: Viewer;
  tree: ChunkTree;
  details: ChunkDetails;
  tabs: Tabs;
}

/** Bytes of a chunk's source the hex view gets at most. */
const HEX_BYTES = 64 * 1024;

export function followSelection(parts: SelectionParts): (index: number | null) => void {
  const { store, bridge, viewer, tree, details, tabs } = parts;
  let job = 0;

  async function showDetails(index: number | null): Promise<void> {
    const model = store.model;
    const chunk = index === null ? undefined : model?.result?.info.chunks[index];
    const mine = ++job;
    if (!model || !chunk || index === null) {
      details.clear();
      return;
    }
    try {
      const result = await bridge.chunk({ key: model.key, model: model.source, textures: model.textures }, index, HEX_BYTES);
      if (mine === job) details.show(chunk, result);
    } catch (thrown) {
      if (mine === job) details.clear(failure(thrown, model.name).message);
    }
  }

  store.subscribe((state, previous) => {
    if (state.selected === previous.selected && state.current === previous.current) return;
    tree.select(state.selected);
    viewer.select(state.selected);
    if (state.selected !== null) tabs.show('details');
    void showDetails(state.selected);
  });

  return (index) => {
    if (index === store.state.selected) {
      // The same chunk again: its details once more (they may have failed the first time).
      tree.select(index);
      viewer.select(index);
      void showDetails(index);
      return;
    }
    store.update({ selected: index });
  };
}
