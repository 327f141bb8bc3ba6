// Messages between the page and the codec worker. Shared by both realms, so only plain data
// types here: no DOM and no worker globals.

/** A codec error as the WASM face throws it (its message is this JSON), or one of the bridge's own. */
export interface CodecError {
  /** Stable code: the codec's own, or `worker-crash`, `worker-timeout`, `worker-panic`, `cancelled`, `wasm-load`, `fetch`. */
  code: string;
  message: string;
  /** The sentence alone, without file and place (codec errors): shown beside the place the UI builds from the fields. */
  text?: string;
  /** The group of a codec error: `format`, `limits`, `cannot-write` (`gltf` for the converter's own). */
  cause?: string;
  /** The cause's facts: `kind`, and `expected`/`found`, `count`/`available`, `field`... where it has them. */
  fields?: Record<string, unknown>;
  file: string | null;
  chunk: { type: string; id: number } | null;
  offset: number | null;
  line: number | null;
  column: number | null;
}

export interface CodecWarning {
  code: string;
  message: string;
  /** The sentence alone, when `message` also holds the file and the place. */
  text?: string;
  chunk: { type: string; id: number } | null;
  offset: number | null;
  line: number | null;
  column: number | null;
}

/** One chunk as `cobweb info --json` lists it. */
export interface ChunkInfo {
  type: string;
  version: string;
  id: number;
  parent: number;
  /** Index of the owning chunk in `chunks`, resolved by the codec; null at top level. */
  parent_index: number | null;
  offset: number;
  size: number;
  name?: string;
}

export interface FileInfo {
  file: string;
  flavour: 'ascii' | 'binary';
  version: string;
  chunks: ChunkInfo[];
  warnings: CodecWarning[];
  /** Why the other flavour cannot hold this file as it is; absent when it can. */
  flavour_bound?: string;
}

/** trueSpace's polygon objects (PolH chunks): what the gallery's cards and the viewer's stats
 *  count as a file's objects. Groups hold objects and are not counted; the glTF's node count
 *  is not used, as each mesh is two nodes there (its place, and its mesh under it). */
export function polygonObjects(info: FileInfo): number {
  return info.chunks.filter((c) => c.type === 'PolH').length;
}

export interface ConversionStats {
  nodes: number;
  meshes: number;
  vertices: number;
  triangles: number;
  materials: number;
  textures: number;
  /** Base names of textures the model names that were not among the dropped files. */
  missingTextures: string[];
}

export interface Thumbnail {
  width: number;
  height: number;
  rgba: ArrayBuffer;
}

/** A file by reference: a Blob crosses to the worker without a copy, and the worker reads it. */
export interface FilePayload {
  name: string;
  blob: Blob;
  /** Its path inside a dropped folder (`cd/models/TECH01.BMP`), when it came in one. */
  path?: string;
}

export type ModelSource = { kind: 'file'; file: FilePayload } | { kind: 'sample' };

export interface OpenResult {
  name: string;
  size: number;
  info: FileInfo;
  glb: ArrayBuffer | null;
  /** The same bytes as a Blob, made in the worker (a 30 MB copy there is no stall here), for the download link. */
  glbBlob: Blob | null;
  /** Why there is no GLB when the file itself was read. */
  glbError: CodecError | null;
  stats: ConversionStats | null;
  /** What the converter noticed (missing textures, dropped chunks). */
  warnings: CodecWarning[];
  thumbnail: Thumbnail | null;
  parseMs: number;
  convertMs: number;
}

/** `obj` is a zip of the .obj, its .mtl and the textures; `stl` one binary STL. */
export type ExportFormat = 'ascii' | 'binary' | 'gltf' | 'obj' | 'stl';

/** A glTF/GLB/OBJ model turned into a trueSpace file. */
export interface ImportResult {
  /** The .cob (or .scn) alone, to open in the viewer. */
  model: { name: string; blob: Blob };
  /** Its textures, as written beside it. */
  textures: { name: string; blob: Blob }[];
  /** The .cob and its textures in one zip. */
  zip: { name: string; blob: Blob };
  warnings: string[];
}

export interface ExportResult {
  /** The codec's bytes, as a Blob made in the worker (for a download link). */
  blob: Blob;
  warnings: CodecWarning[];
}

export interface ChunkResult {
  /** The decoded fields (`chunk_json`), or null when the codec kept the chunk as raw bytes. */
  details: unknown;
  /** The chunk's bytes as they are in the file. */
  source: ArrayBuffer;
  sourceSize: number;
}

/** A document the worker may already hold (by key), and what it is made of if it does not. */
export interface DocumentRef {
  key: string;
  model?: ModelSource;
  textures?: FilePayload[];
}

/** What a gallery card shows of one file of an archive; the file is opened, converted and freed. */
export interface ScanResult {
  size: number;
  flavour: 'ascii' | 'binary' | null;
  /** PolH chunks: trueSpace's polygon objects. */
  objects: number;
  triangles: number | null;
  warnings: CodecWarning[];
  /** Why the file cannot be read or converted; null when it converts. */
  error: CodecError | null;
  /** trueSpace's own BitM picture, when the file has one. */
  thumbnail: Thumbnail | null;
  /** The model's GLB, only when it has no thumbnail: the page draws its picture from it. */
  glb: ArrayBuffer | null;
}

/** One message of the Khronos glTF validator's report. */
export interface ValidatorMessage {
  code: string;
  message: string;
  /** 0 error, 1 warning, 2 info, 3 hint (the validator's own numbering). */
  severity: number;
  /** JSON pointer into the glTF (`/meshes/0/primitives/0`), when the message has one. */
  pointer: string | null;
  /** Byte offset into the GLB, for messages about its binary layout. */
  offset: number | null;
}

/** The Khronos validator's report on the GLB we produced, counts and messages. */
export interface ValidatorReport {
  version: string;
  errors: number;
  warnings: number;
  infos: number;
  hints: number;
  messages: ValidatorMessage[];
  /** More messages than the cap: only the first are listed (the counts are all of them). */
  truncated: boolean;
}

/** One glTF material as the materials list shows it. */
export interface MaterialInfo {
  name: string;
  /** Its chunk (Mat1) in the file; null for the grey stand-in of a missing material. */
  chunk: number | null;
  /** Base colour as sRGB 0..1 (white when a texture gives the colour), and its opacity. */
  colour: [number, number, number];
  opacity: number;
  /** The colour texture and the bump map the material names, each found (with its picture) or not. */
  textures: MaterialTexture[];
  /** The objects whose faces use it: their names and chunks. */
  users: { name: string; chunk: number | null }[];
}

export interface MaterialTexture {
  role: 'colour' | 'bump';
  /** The path as the file names it. */
  path: string;
  found: boolean;
  /** The embedded image (found colour textures only), for a thumbnail. */
  image: Blob | null;
}

/** What the inspection panels show of an opened model. */
export interface Inspection {
  /** Null when the validator was not run (a big GLB is validated on request) or failed. */
  validator: ValidatorReport | null;
  /** Why the validator has no report (it could not run, or the GLB is big and waits for a click). */
  validatorNote: string | null;
  /** The codec's structure checks (`cobweb validate`), each with its place. */
  problems: CodecWarning[];
  materials: MaterialInfo[];
}

/** Convert-all targets, as the gallery's select names them. */
export const ARCHIVE_FORMATS = ['glb', 'gltf', 'obj', 'stl', 'cob-ascii', 'cob-binary'] as const;
export type ArchiveFormat = (typeof ARCHIVE_FORMATS)[number];

/** One model of a convert-all job, with the relative path its output keeps in the zip. */
export interface ArchiveItem {
  file: FilePayload;
  path: string;
}

export interface ConvertFailure {
  path: string;
  message: string;
}

export interface ConvertAllResult {
  zip: Blob;
  converted: number;
  failures: ConvertFailure[];
}

export type Request =
  | { kind: 'open'; job: number; doc: Required<DocumentRef>; testHooks: boolean }
  | { kind: 'scan'; job: number; file: FilePayload; textures: FilePayload[] }
  | { kind: 'unzip'; job: number; file: FilePayload }
  | { kind: 'convert-all'; job: number; items: ArchiveItem[]; textures: FilePayload[]; format: ArchiveFormat; testHooks: boolean }
  | { kind: 'export'; job: number; doc: DocumentRef; format: ExportFormat }
  | { kind: 'chunk'; job: number; doc: DocumentRef; index: number; maxBytes: number }
  | { kind: 'import'; job: number; source: FilePayload; companions: FilePayload[]; flavour: 'ascii' | 'binary' }
  | { kind: 'inspect'; job: number; doc: DocumentRef; glb: Blob | null; validate: boolean }
  | { kind: 'forget'; key: string }
  /** The codec compiled by an earlier worker: a new one instantiates it instead of compiling. */
  | { kind: 'codec'; module: WebAssembly.Module };

/** The worker's steps in opening a file, in order; the page gives each a share of its progress bar. */
export const WORKER_STAGES = ['loading codec', 'reading file', 'parsing', 'converting', 'sending'] as const;
export type WorkerStage = (typeof WORKER_STAGES)[number];

export type Reply =
  /** `fraction` is how far the worker is within `stage` (0..1); parsing reports it as it goes. */
  | { kind: 'progress'; job: number; stage: WorkerStage; fraction: number }
  | { kind: 'opened'; job: number; result: OpenResult }
  | { kind: 'exported'; job: number; result: ExportResult }
  | { kind: 'chunk'; job: number; result: ChunkResult }
  | { kind: 'imported'; job: number; result: ImportResult }
  | { kind: 'scanned'; job: number; result: ScanResult }
  | { kind: 'inspected'; job: number; result: Inspection }
  | { kind: 'unzipped'; job: number; files: FilePayload[] }
  /** A convert-all job has finished `done` of `total` files (`path` the last one). */
  | { kind: 'convert-step'; job: number; done: number; total: number; path: string }
  | { kind: 'converted-all'; job: number; result: ConvertAllResult }
  | { kind: 'failed'; job: number; error: CodecError; /** the WASM instance is unusable (a panic) */ poisoned: boolean }
  /** The worker's compiled codec, for the workers after it. */
  | { kind: 'codec'; module: WebAssembly.Module };

/** File names that trigger the worker's test-only failure modes (only with `?testhooks`). */
export const TEST_CRASH_NAME = '__cobweb_test_crash__.cob';
export const TEST_HANG_NAME = '__cobweb_test_hang__.cob';
/** Opens and reads like any file; only "convert all" hangs on it (to test cancelling). */
export const TEST_CONVERT_HANG_NAME = '__cobweb_test_convert_hang__.cob';

/** Reads a thrown WASM error: its message is JSON; anything else is a panic or a bug. */
export function toCodecError(thrown: unknown, file: string | null): { error: CodecError; poisoned: boolean } {
  const text = thrown instanceof Error ? thrown.message : String(thrown);
  try {
    const parsed: unknown = JSON.parse(text);
    if (parsed && typeof parsed === 'object' && 'code' in parsed && 'message' in parsed) {
      const p = parsed as Partial<CodecError>;
      return {
        error: {
          code: String(p.code),
          message: String(p.message),
          ...(typeof p.text === 'string' ? { text: p.text } : {}),
          ...(typeof p.cause === 'string' ? { cause: p.cause } : {}),
          ...(p.fields && typeof p.fields === 'object' ? { fields: p.fields } : {}),
          file: p.file ?? file,
          chunk: p.chunk ?? null,
          offset: p.offset ?? null,
          line: p.line ?? null,
          column: p.column ?? null,
        },
        poisoned: false,
      };
    }
  } catch {
    // Not JSON: fall through.
  }
  // A Rust panic surfaces as a RuntimeError (unreachable) and leaves the instance unusable.
  const poisoned = thrown instanceof WebAssembly.RuntimeError || /unreachable|panicked/i.test(text);
  return {
    error: {
      code: poisoned ? 'worker-panic' : 'internal',
      message: `${file ?? 'codec'}: ${poisoned ? 'the codec crashed' : 'unexpected error'} (${text})`,
      file,
      chunk: null,
      offset: null,
      line: null,
      column: null,
    },
    poisoned,
  };
}

/** `info_json` warnings name their chunk as top-level `type`/`id`; the rest as `chunk`. One shape for the UI. */
export function normalizeWarning(raw: unknown): CodecWarning {
  const w = (raw ?? {}) as Record<string, unknown>;
  const chunk = (w.chunk as CodecWarning['chunk'] | undefined)
    ?? (typeof w.type === 'string' ? { type: w.type, id: Number(w.id ?? 0) } : null);
  const number = (v: unknown): number | null => (typeof v === 'number' ? v : null);
  return {
    code: String(w.code ?? 'warning'),
    message: String(w.message ?? ''),
    ...(typeof w.text === 'string' ? { text: w.text } : {}),
    chunk,
    offset: number(w.offset),
    line: number(w.line),
    column: number(w.column),
  };
}
