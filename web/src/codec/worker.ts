// The codec worker: holds the WASM Documents and answers the page's requests. Results go back
// as transferred ArrayBuffers, never copied. One job at a time (the WASM calls are synchronous).
import { zipSync } from 'fflate';
import { Document, import_to_cob, type Incoming } from '../wasm/pkg/cobweb_wasm.js';
import {
  TEST_CRASH_NAME, TEST_HANG_NAME, normalizeWarning, toCodecError,
  type ChunkResult, type CodecWarning, type ConversionStats, type DocumentRef, type ExportFormat,
  type ExportResult, type FileInfo, type ImportResult, type OpenResult, type Request, type WorkerStage,
} from './protocol';
import { bytesOf, folderOf, loadWasm, openBlob, outOfMemory, owned, post, readIntoCodec, thumbnailOf, useCompiled } from './worker-shared';
import { convertAll, scan, unzip } from './worker-archive';
import { inspect } from './worker-inspect';

declare const self: DedicatedWorkerGlobalScope;

/** Documents by key, most recently used last; a few are kept so switching models is instant. */
const documents = new Map<string, Document>();
const KEEP = 3;

function progress(job: number, stage: WorkerStage, fraction = 0): void {
  post({ kind: 'progress', job, stage, fraction });
}

/** Feeds the codec's `(done, total)` calls to the page, at most every 1 % or 50 ms (a message
 *  per call would cost more than the parse between two calls). */
function parseProgress(job: number): (done: number, total: number) => void {
  let posted = 0;
  let postedAt = performance.now();
  return (done, total) => {
    if (total <= 0 || done <= posted) return;
    const now = performance.now();
    if (done < total && done - posted < total / 100 && now - postedAt < 50) return;
    posted = done;
    postedAt = now;
    progress(job, 'parsing', done / total);
  };
}

function remember(key: string, doc: Document): void {
  documents.get(key)?.free();
  documents.delete(key);
  documents.set(key, doc);
  while (documents.size > KEEP) {
    const [oldest, old] = documents.entries().next().value as [string, Document];
    documents.delete(oldest);
    old.free();
  }
}

/** How to open a document that is not held: reporting progress to `job`, from bytes already
 *  being read. */
interface Opening {
  job: number;
  reading: Promise<Incoming> | null;
}

/** The document `ref` names: held, or opened now. */
async function documentFor(ref: DocumentRef, opening?: Opening): Promise<Document> {
  const held = documents.get(ref.key);
  if (held) {
    documents.delete(ref.key);
    documents.set(ref.key, held);
    return held;
  }
  if (!ref.model) throw new Error(JSON.stringify({ code: 'internal', message: `document ${ref.key} is not open` }));
  let doc: Document;
  if (ref.model.kind === 'sample') doc = Document.sample();
  else if (!opening) doc = await openBlob(ref.model.file.name, ref.model.file.blob);
  else {
    progress(opening.job, 'reading file');
    const incoming = await (opening.reading ?? readIntoCodec(ref.model.file.blob, ref.model.file.name, loadWasm()));
    progress(opening.job, 'parsing');
    doc = Document.open_incoming(ref.model.file.name, incoming, parseProgress(opening.job));
  }
  // Of two same-named images in a dropped folder, the one beside the model is its texture.
  if (ref.model.kind === 'file' && ref.model.file.path) doc.set_folder(folderOf(ref.model.file.path));
  for (const texture of ref.textures ?? []) doc.add_texture(texture.path ?? texture.name, await bytesOf(texture.blob));
  remember(ref.key, doc);
  return doc;
}

function runTestHook(name: string): void {
  if (name === TEST_HANG_NAME) {
    for (;;) {
      // Spins until the page's watchdog terminates the worker.
    }
  }
  if (name === TEST_CRASH_NAME) {
    // An exception nobody catches kills the job, like a crash inside the codec would.
    setTimeout(() => { throw new Error('test hook: the worker crashed'); });
    throw new Error('stop');
  }
}

async function open(request: Extract<Request, { kind: 'open' }>): Promise<void> {
  const { job, doc: ref } = request;
  const name = ref.model.kind === 'sample' ? 'sample.cob' : ref.model.file.name;
  const size = ref.model.kind === 'sample' ? 0 : ref.model.file.blob.size;
  if (request.testHooks) {
    try {
      runTestHook(name);
    } catch {
      return; // the crash is on its way
    }
  }
  progress(job, 'loading codec');
  // The file is read while the codec loads (a new worker compiles it first).
  const reading = ref.model.kind === 'file' ? readIntoCodec(ref.model.file.blob, name, loadWasm()) : null;
  reading?.catch(() => undefined); // awaited below; this only keeps a failed read from counting as unhandled
  await loadWasm();
  documents.get(ref.key)?.free();
  documents.delete(ref.key);
  const t0 = performance.now();
  const doc = await documentFor(ref, { job, reading });
  const info = JSON.parse(doc.info_json()) as FileInfo;
  info.warnings = info.warnings.map(normalizeWarning);
  const parseMs = performance.now() - t0;
  progress(job, 'converting');
  const t1 = performance.now();
  let glb: ArrayBuffer | null = null;
  let glbError = null;
  let stats: ConversionStats | null = null;
  let warnings: CodecWarning[] = [];
  try {
    glb = owned(doc.glb());
    stats = JSON.parse(doc.stats_json()) as ConversionStats;
    warnings = (JSON.parse(doc.last_warnings_json()) as unknown[]).map(normalizeWarning);
  } catch (thrown) {
    const { error, poisoned } = toCodecError(thrown, name);
    if (poisoned) throw thrown;
    glbError = error;
  }
  const convertMs = performance.now() - t1;
  progress(job, 'sending');
  const thumbnail = thumbnailOf(doc);
  const result: OpenResult = {
    name: ref.model.kind === 'sample' ? doc.name() : name,
    size: size || doc.source().length,
    info, glb, glbBlob: glb ? new Blob([glb], { type: 'model/gltf-binary' }) : null, glbError, stats, warnings, thumbnail, parseMs, convertMs,
  };
  const transfer: Transferable[] = [];
  if (glb) transfer.push(glb);
  if (thumbnail) transfer.push(thumbnail.rgba);
  post({ kind: 'opened', job, result }, transfer);
}

async function exportAs(request: Extract<Request, { kind: 'export' }>): Promise<void> {
  await loadWasm();
  const doc = await documentFor(request.doc);
  const format: ExportFormat = request.format;
  let blob: Blob;
  if (format === 'obj') {
    const files = doc.obj(stemOf(doc.name())) as NamedBytes[];
    blob = zipOf(files);
  } else {
    const bytes = format === 'gltf' ? doc.gltf() : format === 'stl' ? doc.stl() : doc.export(format);
    const type = format === 'gltf' ? 'model/gltf+json' : format === 'stl' ? 'model/stl' : 'application/octet-stream';
    blob = new Blob([bytes as Uint8Array<ArrayBuffer>], { type });
  }
  const result: ExportResult = { blob, warnings: (JSON.parse(doc.last_warnings_json()) as unknown[]).map(normalizeWarning) };
  post({ kind: 'exported', job: request.job, result });
}

interface NamedBytes {
  name: string;
  bytes: Uint8Array;
}

function stemOf(name: string): string {
  const file = name.split(/[\\/]/).pop() ?? name;
  const dot = file.lastIndexOf('.');
  return dot > 0 ? file.slice(0, dot) : file;
}

/** Stored, not deflated, when the entry is already compressed (JPEG, PNG). */
function zipOf(files: NamedBytes[]): Blob {
  const entries: Record<string, [Uint8Array, { level: 0 | 6 }]> = {};
  for (const f of files) entries[f.name] = [f.bytes, { level: /\.(jpe?g|png)$/i.test(f.name) ? 0 : 6 }];
  const zipped = zipSync(entries);
  return new Blob([zipped as Uint8Array<ArrayBuffer>], { type: 'application/zip' });
}

async function importModel(request: Extract<Request, { kind: 'import' }>): Promise<void> {
  await loadWasm();
  const source = new Uint8Array(await request.source.blob.arrayBuffer());
  const names = request.companions.map((f) => f.name);
  const files = await Promise.all(request.companions.map(async (f) => new Uint8Array(await f.blob.arrayBuffer())));
  const out = import_to_cob(request.source.name, source, names, files, request.flavour) as { files: NamedBytes[]; warnings: string[] };
  const [model, ...textures] = out.files;
  if (!model) throw new Error(JSON.stringify({ code: 'internal', message: `${request.source.name}: the converter wrote no file` }));
  const blob = (f: NamedBytes) => new Blob([f.bytes as Uint8Array<ArrayBuffer>], { type: 'application/octet-stream' });
  const result: ImportResult = {
    model: { name: model.name, blob: blob(model) },
    textures: textures.map((t) => ({ name: t.name, blob: blob(t) })),
    zip: { name: `${stemOf(model.name)}.zip`, blob: zipOf(out.files) },
    warnings: out.warnings,
  };
  post({ kind: 'imported', job: request.job, result });
}

async function chunk(request: Extract<Request, { kind: 'chunk' }>): Promise<void> {
  await loadWasm();
  const doc = await documentFor(request.doc);
  const details: unknown = JSON.parse(doc.chunk_json(request.index));
  const all = doc.chunk_source(request.index);
  const source = owned(all.length > request.maxBytes ? all.slice(0, request.maxBytes) : all);
  const result: ChunkResult = { details, source, sourceSize: all.length };
  post({ kind: 'chunk', job: request.job, result }, [source]);
}

async function handle(request: Request): Promise<void> {
  switch (request.kind) {
    case 'open': return open(request);
    case 'export': return exportAs(request);
    case 'chunk': return chunk(request);
    case 'import': return importModel(request);
    case 'scan': return scan(request);
    case 'unzip': return unzip(request);
    case 'convert-all': return convertAll(request);
    case 'inspect':
      await loadWasm();
      return inspect(request, await documentFor(request.doc));
    case 'forget':
      documents.get(request.key)?.free();
      documents.delete(request.key);
      return;
  }
}

// Jobs run strictly one after another, in arrival order. The compiled codec is no job: it comes
// first, and is instantiated at once (a worker started ahead is ready when its first job comes;
// one that fails to load tries again then, and reports it).
let queue: Promise<void> = Promise.resolve();
self.addEventListener('message', (event: MessageEvent<Request>) => {
  const request = event.data;
  if (request.kind === 'codec') {
    useCompiled(request.module);
    loadWasm().catch(() => undefined);
    return;
  }
  queue = queue.then(async () => {
    try {
      await handle(request);
    } catch (thrown) {
      if (request.kind === 'forget') return;
      const file = request.kind === 'import' ? request.source.name
        : 'doc' in request && request.doc.model?.kind === 'file' ? request.doc.model.file.name
          : 'file' in request ? request.file.name : null;
      const { error, poisoned } = toCodecError(thrown, file);
      const oom = outOfMemory(thrown, file);
      // A memory that cannot grow stays so: the page replaces the worker either way.
      post({ kind: 'failed', job: request.job, error: oom ?? error, poisoned: poisoned || oom !== null });
    }
  });
});
