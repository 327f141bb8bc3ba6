// The one app state. Components read it and say what changed through `update`; listeners run
// after every update with the previous state so they can skip work that is already done.
import type {
  ArchiveFormat, CodecError, ConvertFailure, ExportFormat, ExportResult, FilePayload, Inspection, ModelSource, OpenResult, ScanResult,
} from '../codec/protocol';
import type { Background, SceneCounts } from '../viewer/viewer';
import type { Projection } from '../viewer/views';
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
  /** The validation and materials panels' data, once the worker has inspected the model. */
  inspection?: Inspection;
  /** When the model was made from a dropped glTF/GLB/OBJ: the .cob and its textures, zipped. */
  imported?: { name: string; blob: Blob };
}

export type CardState = 'ready' | 'warning' | 'error';

/** One model file of an archive; its card appears once `scan` is in. */
export interface ArchiveEntry {
  key: string;
  file: FilePayload;
  /** Where it is in the drop (`models/cars/bus.cob`), its name when dropped alone. */
  path: string;
  scan: ScanResult | null;
  state: CardState | null;
  /** An object URL of its picture (BitM, or our render), once drawn. */
  picture: string | null;
}

export type ArchiveSort = 'name' | 'folder' | 'size' | 'triangles' | 'state';

export interface Conversion {
  format: ArchiveFormat;
  status: 'running' | 'done' | 'cancelled' | 'failed';
  done: number;
  total: number;
  startedAt: number;
  /** Milliseconds left, estimated from the pace so far; null before the first file. */
  left: number | null;
  failures: ConvertFailure[];
  /** Why the whole job stopped (status failed). */
  message: string | null;
}

/** Archive mode: the gallery of a drop with several models. */
export interface ArchiveState {
  entries: ArchiveEntry[];
  textures: FilePayload[];
  /** The gallery is on screen (not the viewer). */
  shown: boolean;
  sort: ArchiveSort;
  filter: string;
  conversion: Conversion | null;
}

export interface AppState {
  /** The gallery of the last drop with several models; null otherwise. */
  archive: ArchiveState | null;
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
  projection: Projection;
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

  /** Changes the archive (if there is one). */
  updateArchive(patch: Partial<ArchiveState>): void {
    if (this.value.archive) this.update({ archive: { ...this.value.archive, ...patch } });
  }

  subscribe(listener: Listener): void {
    this.listeners.push(listener);
  }
}

export const initialState: AppState = {
  archive: null,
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
  projection: 'perspective',
};
