// The one app state. Components read it and say what changed through `update`; listeners run
// after every update with the previous state so they can skip work that is already done.
import type { CodecError, ExportFormat, ExportResult, FilePayload, ModelSource, OpenResult } from '../codec/protocol';
import type { Background, SceneCounts } from '../viewer/viewer';
import type { Progress } from '../ui/progress';

export type Status = 'empty' | 'loading' | 'ready' | 'error';
export type Flavour = 'ascii' | 'binary';

export interface Model {
  key: string;
  name: string;
  source: ModelSource;
  textures: FilePayload[];
  result: OpenResult | null;
  counts: SceneCounts | null;
  exports: Partial<Record<ExportFormat, ExportResult>>;
  /** When the model was made from a dropped glTF/GLB/OBJ: the .cob and its textures, zipped. */
  imported?: { name: string; blob: Blob };
}

export interface AppState {
  status: Status;
  models: Model[];
  /** Key of the model on screen. */
  current: string | null;
  /** Index (into the chunk list) of the selected chunk. */
  selected: number | null;
  flavour: Flavour;
  error: CodecError | null;
  progress: Progress | null;
  wireframe: boolean;
  grid: boolean;
  background: Background;
  playing: boolean;
}

type Listener = (state: AppState, previous: AppState) => void;

export class Store {
  private value: AppState;
  private readonly listeners: Listener[] = [];

  constructor(initial: AppState) {
    this.value = initial;
  }

  get state(): AppState {
    return this.value;
  }

  get model(): Model | null {
    return this.value.models.find((m) => m.key === this.value.current) ?? null;
  }

  update(patch: Partial<AppState>): void {
    const previous = this.value;
    this.value = { ...previous, ...patch };
    for (const listener of this.listeners) listener(this.value, previous);
  }

  /** Replaces one model (by key) with a changed copy. */
  updateModel(key: string, patch: Partial<Model>): void {
    this.update({ models: this.value.models.map((m) => (m.key === key ? { ...m, ...patch } : m)) });
  }

  subscribe(listener: Listener): void {
    this.listeners.push(listener);
  }
}

export const initialState: AppState = {
  status: 'empty',
  models: [],
  current: null,
  selected: null,
  flavour: 'binary',
  error: null,
  progress: null,
  wireframe: false,
  grid: true,
  background: 'theme',
  playing: false,
};
