// The page's side of the codec worker: typed calls that resolve with the worker's reply. A job
// that crashes the worker or runs past its deadline becomes an error, the worker is replaced,
// and the next call works. `restart()` cancels whatever is running (a new drop does that). A
// worker idle for `idleMs` is stopped (its documents hold the parsed files, hundreds of MB for
// big ones); the next call goes to a new one, which reopens documents from the page's Blobs.
// That new worker is started ahead, with the codec loaded: a drop on a busy worker, or after it
// idled out, does not wait for a worker to start and load the codec (40-50 ms).
import type {
  ArchiveFormat, ArchiveItem, ChunkResult, CodecError, ConvertAllResult, DocumentRef, ExportFormat, ExportResult,
  FilePayload, ImportResult, Inspection, ModelSource, OpenResult, Reply, Request, ScanResult, WorkerStage,
} from './protocol';

export interface BridgeOptions {
  /** Milliseconds without any sign of life from the worker before the job counts as hung. */
  timeoutMs: number;
  /** Milliseconds without any job after which the worker is stopped. */
  idleMs: number;
  testHooks: boolean;
  onProgress?: (stage: WorkerStage, fraction: number) => void;
}

export class CodecFailure extends Error {
  constructor(readonly error: CodecError) {
    super(error.message);
    this.name = 'CodecFailure';
  }
}

interface Pending {
  /** Called with a convert-all job's steps. */
  onStep?: (done: number, total: number, path: string) => void;
  resolve: (reply: Reply) => void;
  reject: (failure: CodecFailure) => void;
  timer: ReturnType<typeof setTimeout> | null;
}

function bridgeError(code: string, message: string, file: string | null = null): CodecError {
  return { code, message, file, chunk: null, offset: null, line: null, column: null };
}

/** Quiet time before a spare worker is started. */
const SPARE_AFTER_MS = 1_000;

export class CodecBridge {
  private worker: Worker | null = null;
  private readonly pending = new Map<number, Pending>();
  /** Documents the current worker holds; a new worker holds none. */
  private readonly held = new Set<string>();
  private nextJob = 1;
  private idleTimer: ReturnType<typeof setTimeout> | null = null;
  /** The codec the first worker compiled, handed to each worker after it. */
  private compiled: WebAssembly.Module | null = null;
  private compilations = 0;
  /** A worker started ahead, holding no document, for the next call that needs a new one. */
  private spare: Worker | null = null;
  private spareTimer: ReturnType<typeof setTimeout> | null = null;
  private sparesTaken = 0;

  constructor(private readonly options: BridgeOptions) {}

  get busy(): boolean {
    return this.pending.size > 0;
  }

  /** For the browser tests: how many workers compiled the codec themselves (one), how many
   *  calls went to a worker started ahead, and which workers there are now. */
  get workerCounts(): { compiled: number; takenAhead: number; current: boolean; spare: boolean } {
    return { compiled: this.compilations, takenAhead: this.sparesTaken, current: this.worker !== null, spare: this.spare !== null };
  }

  open(key: string, model: ModelSource, textures: FilePayload[]): Promise<OpenResult> {
    const file = model.kind === 'file' ? model.file.name : 'sample.cob';
    // Files go as Blobs (references): the page keeps them to reopen after a restart.
    return this.call((job) => ({ kind: 'open', job, doc: { key, model, textures }, testHooks: this.options.testHooks }), file)
      .then((reply) => {
        if (reply.kind !== 'opened') throw new CodecFailure(bridgeError('internal', `unexpected reply ${reply.kind}`, file));
        this.held.add(key);
        return reply.result;
      });
  }

  export(doc: Required<DocumentRef>, format: ExportFormat): Promise<ExportResult> {
    return this.call((job) => ({ kind: 'export', job, doc: this.ref(doc), format }), null).then((reply) => {
      if (reply.kind !== 'exported') throw new CodecFailure(bridgeError('internal', `unexpected reply ${reply.kind}`));
      this.held.add(doc.key);
      return reply.result;
    });
  }

  /** A dropped glTF/GLB/OBJ (with its .bin, .mtl, images) → a trueSpace file. */
  importModel(source: FilePayload, companions: FilePayload[], flavour: 'ascii' | 'binary'): Promise<ImportResult> {
    return this.call((job) => ({ kind: 'import', job, source, companions, flavour }), null).then((reply) => {
      if (reply.kind !== 'imported') throw new CodecFailure(bridgeError('internal', `unexpected reply ${reply.kind}`));
      return reply.result;
    });
  }

  chunk(doc: Required<DocumentRef>, index: number, maxBytes: number): Promise<ChunkResult> {
    return this.call((job) => ({ kind: 'chunk', job, doc: this.ref(doc), index, maxBytes }), null).then((reply) => {
      if (reply.kind !== 'chunk') throw new CodecFailure(bridgeError('internal', `unexpected reply ${reply.kind}`));
      this.held.add(doc.key);
      return reply.result;
    });
  }

  /** One gallery card's summary of a file (the worker opens, converts and frees it). */
  scan(file: FilePayload, textures: FilePayload[]): Promise<ScanResult> {
    return this.call((job) => ({ kind: 'scan', job, file, textures }), file.name).then((reply) => {
      if (reply.kind !== 'scanned') throw new CodecFailure(bridgeError('internal', `unexpected reply ${reply.kind}`, file.name));
      return reply.result;
    });
  }

  /** The models and images inside a dropped .zip, with their paths in it. */
  unzip(file: FilePayload): Promise<FilePayload[]> {
    return this.call((job) => ({ kind: 'unzip', job, file }), file.name).then((reply) => {
      if (reply.kind !== 'unzipped') throw new CodecFailure(bridgeError('internal', `unexpected reply ${reply.kind}`, file.name));
      return reply.files;
    });
  }

  /** Every item converted to `format` into one .zip; `restart()` cancels it. */
  convertAll(items: ArchiveItem[], textures: FilePayload[], format: ArchiveFormat,
    onStep: (done: number, total: number, path: string) => void): Promise<ConvertAllResult> {
    const request = (job: number): Request => ({ kind: 'convert-all', job, items, textures, format, testHooks: this.options.testHooks });
    return this.call(request, null, onStep).then((reply) => {
      if (reply.kind !== 'converted-all') throw new CodecFailure(bridgeError('internal', `unexpected reply ${reply.kind}`));
      return reply.result;
    });
  }

  /** The validation and materials panels' data; `validate` false leaves the validator out. */
  inspect(doc: Required<DocumentRef>, glb: Blob | null, validate: boolean): Promise<Inspection> {
    return this.call((job) => ({ kind: 'inspect', job, doc: this.ref(doc), glb, validate }), null).then((reply) => {
      if (reply.kind !== 'inspected') throw new CodecFailure(bridgeError('internal', `unexpected reply ${reply.kind}`));
      this.held.add(doc.key);
      return reply.result;
    });
  }

  forget(key: string): void {
    if (this.worker && this.held.delete(key)) this.send({ kind: 'forget', key });
  }

  /** Stops an idle worker now rather than after `idleMs` (a model was closed: its memory goes
   *  back); a busy one is left to its job. */
  release(): void {
    if (this.pending.size === 0) this.stop();
  }

  /** Stops the running job (if any) and starts afresh; pending calls fail with `cancelled`. */
  restart(): void {
    this.fail(bridgeError('cancelled', 'cancelled by a newer request'));
    this.stop();
  }

  private ref(doc: Required<DocumentRef>): DocumentRef {
    return this.held.has(doc.key) ? { key: doc.key } : doc;
  }

  private spawn(module = this.compiled): Worker {
    const worker = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module', name: 'cobweb-codec' });
    if (module) worker.postMessage({ kind: 'codec', module } satisfies Request);
    worker.addEventListener('message', (event: MessageEvent<Reply>) => this.receive(event.data));
    // A spare that fails is let go: nothing was asked of it, and the next call starts another.
    worker.addEventListener('error', (event) => {
      // Handled here: the banner reports it; it is not an unhandled page error.
      event.preventDefault();
      if (worker === this.worker) this.crash(bridgeError('worker-crash', `the codec worker crashed (${event.message || 'no message'}); try again`));
      else this.letSpareGo(worker);
    });
    worker.addEventListener('messageerror', () => {
      if (worker === this.worker) this.crash(bridgeError('worker-crash', 'the codec worker sent a message that could not be read'));
      else this.letSpareGo(worker);
    });
    return worker;
  }

  private send(request: Request): void {
    if (!this.worker) {
      if (this.spare) this.sparesTaken++;
      this.worker = this.spare ?? this.spawn();
      this.spare = null;
    }
    this.worker.postMessage(request);
    this.idleAgain();
  }

  /** Starts a spare a second after the last call was sent or answered: not while the page puts
   *  a result on screen (starting one costs ~45 ms of a core), but beside a long background job
   *  (a drop then replaces the busy worker). Only with the compiled codec at hand: a spare that
   *  compiled it itself would cost what it saves. */
  private spareLater(): void {
    if (this.spareTimer !== null) clearTimeout(this.spareTimer);
    this.spareTimer = null;
    if (this.spare || !this.compiled) return;
    this.spareTimer = setTimeout(() => {
      this.spareTimer = null;
      if (!this.spare && this.compiled) this.spare = this.spawn();
    }, SPARE_AFTER_MS);
  }

  private letSpareGo(worker: Worker): void {
    worker.terminate();
    if (this.spare === worker) this.spare = null;
  }

  /** (Re)starts the idle countdown, which only runs while no job is pending. */
  private idleAgain(): void {
    this.spareLater();
    if (this.idleTimer !== null) clearTimeout(this.idleTimer);
    this.idleTimer = null;
    if (this.pending.size > 0 || !this.worker) return;
    this.idleTimer = setTimeout(() => {
      this.idleTimer = null;
      if (this.pending.size === 0) this.stop();
    }, this.options.idleMs);
  }

  private call(make: (job: number) => Request, file: string | null, onStep?: Pending['onStep']): Promise<Reply> {
    const job = this.nextJob++;
    return new Promise<Reply>((resolve, reject) => {
      const pending: Pending = { resolve, reject, timer: null, onStep };
      this.pending.set(job, pending);
      this.arm(job, pending, file);
      this.send(make(job));
    });
  }

  /** (Re)starts the watchdog of a job; every message from the worker counts as a sign of life. */
  private arm(job: number, pending: Pending, file: string | null = null): void {
    if (pending.timer !== null) clearTimeout(pending.timer);
    pending.timer = setTimeout(() => {
      const seconds = Math.round(this.options.timeoutMs / 100) / 10;
      this.crash(bridgeError('worker-timeout', `${file ?? 'the file'}: the codec did not answer within ${seconds} s and was stopped; try again`, file));
    }, this.options.timeoutMs);
  }

  private receive(reply: Reply): void {
    if (reply.kind === 'codec') {
      this.compilations++;
      // The first spare at once: the page is loading anyway, and a file dropped as soon as
      // the page shows (on the sample's exports, still running) needs it.
      if (!this.compiled) this.spare ??= this.spawn(reply.module);
      this.compiled ??= reply.module;
      return;
    }
    const pending = this.pending.get(reply.job);
    if (!pending) return;
    if (reply.kind === 'progress') {
      this.arm(reply.job, pending);
      this.options.onProgress?.(reply.stage, reply.fraction);
      return;
    }
    if (reply.kind === 'convert-step') {
      // A long conversion is alive; jobs queued behind it are only waiting.
      for (const [job, other] of this.pending) this.arm(job, other);
      pending.onStep?.(reply.done, reply.total, reply.path);
      return;
    }
    if (pending.timer !== null) clearTimeout(pending.timer);
    this.pending.delete(reply.job);
    // Any finished job re-arms the others: the worker is alive and they were only queued.
    for (const [job, other] of this.pending) this.arm(job, other);
    this.idleAgain();
    if (reply.kind === 'failed') {
      if (reply.poisoned) this.stop();
      pending.reject(new CodecFailure(reply.error));
      return;
    }
    pending.resolve(reply);
  }

  private crash(error: CodecError): void {
    this.fail(error);
    this.stop();
  }

  private fail(error: CodecError): void {
    for (const pending of this.pending.values()) {
      if (pending.timer !== null) clearTimeout(pending.timer);
      pending.reject(new CodecFailure(error));
    }
    this.pending.clear();
  }

  private stop(): void {
    if (this.idleTimer !== null) clearTimeout(this.idleTimer);
    this.idleTimer = null;
    this.worker?.terminate();
    this.worker = null;
    this.held.clear();
    this.spareLater();
  }
}
