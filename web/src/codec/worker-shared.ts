// What every job of the codec worker needs: the WASM loaded once (or instantiated from the
// page's copy of it), replies posted, files read, the WASM face's buffers taken without a copy,
// and the BitM thumbnail as RGBA.
import init, { Document, Incoming } from '../wasm/pkg/cobweb_wasm.js';
import wasmUrl from '../wasm/pkg/cobweb_wasm_bg.wasm?url';
import type { CodecError, Reply, Thumbnail } from './protocol';

declare const self: DedicatedWorkerGlobalScope;

let ready: Promise<unknown> | null = null;
let memory: WebAssembly.Memory | null = null;
let given: WebAssembly.Module | null = null;

/** The codec as an earlier worker compiled it, handed on by the page. A worker started for a
 *  file dropped while the last one was busy (or after it idled out) instantiates it in a few ms
 *  instead of compiling it again (50-120 ms of both cores while the file is read). */
export function useCompiled(module: WebAssembly.Module): void {
  given ??= module;
}

async function compiled(): Promise<WebAssembly.Module> {
  if (given) return given;
  let module: WebAssembly.Module;
  try {
    module = await WebAssembly.compileStreaming(fetch(wasmUrl));
  } catch {
    // A server that does not say application/wasm: compile from the bytes. (A failed fetch
    // fails again here, and is reported as the codec not loading.)
    module = await WebAssembly.compile(await (await fetch(wasmUrl)).arrayBuffer());
  }
  post({ kind: 'codec', module });
  return module;
}

export function loadWasm(): Promise<unknown> {
  const loading = ready ?? compiled().then((module) => init({ module_or_path: module })).then((exports) => {
    memory = exports.memory;
    return exports;
  }, (cause: unknown) => {
    ready = null;
    throw new Error(JSON.stringify({ code: 'wasm-load', message: `the codec could not be loaded (${String(cause)})` }));
  });
  ready = loading;
  return loading;
}

export function post(reply: Reply, transfer: Transferable[] = []): void {
  self.postMessage(reply, transfer);
}

export async function bytesOf(blob: Blob): Promise<Uint8Array> {
  return new Uint8Array(await blob.arrayBuffer());
}

/** Bytes read per slice: big enough that the reads' own cost stays small (a slice is one
 *  request to the browser process), small enough that one is no big buffer of its own. */
const READ_SLICE = 8 << 20;

/** Slices asked for at once: with two, the browser reads the next while the last crosses over
 *  (the 71 MB sphere in a worker: 127-169 ms, against 160-240 ms one at a time; four or 2-16 MB
 *  slices were no quicker). */
const READS_AHEAD = 2;

/**
 * Reads `blob` (the file `name`) straight into the codec's memory, for `Document.open_incoming`:
 * a slice at a time, the next ones asked for while the last is copied in. The first are asked
 * for at once, while `codec` (the WASM loading) may still be on its way.
 */
export async function readIntoCodec(blob: Blob, name: string, codec: Promise<unknown>): Promise<Incoming> {
  const read = (at: number): Promise<ArrayBuffer> => {
    const slice = blob.slice(at, Math.min(blob.size, at + READ_SLICE)).arrayBuffer();
    slice.catch(() => undefined); // awaited below; this only keeps a failed read from counting as unhandled
    return slice;
  };
  const ahead: Promise<ArrayBuffer>[] = [];
  let asked = 0;
  const askAhead = (): void => {
    for (; ahead.length < READS_AHEAD && asked < blob.size; asked += READ_SLICE) ahead.push(read(asked));
  };
  askAhead();
  await codec;
  const incoming = new Incoming(name, blob.size);
  try {
    for (let at = 0; ahead.length > 0; at += READ_SLICE) {
      const bytes = new Uint8Array(await ahead.shift()!);
      askAhead();
      // A file that changed size under the read would leave bytes unwritten or overflow.
      if (bytes.length !== Math.min(READ_SLICE, blob.size - at)) {
        throw new Error(JSON.stringify({ code: 'unreadable', message: `${name}: the file changed while it was read`, file: name }));
      }
      incoming.view().set(bytes, at);
    }
    return incoming;
  } catch (e) {
    incoming.free();
    throw e;
  }
}

/** Opens the file `name` (its bytes in `blob`), read straight into the codec's memory. */
export async function openBlob(name: string, blob: Blob): Promise<Document> {
  return Document.open_incoming(name, await readIntoCodec(blob, name, loadWasm()), () => undefined);
}

export function folderOf(path: string): string {
  const cut = path.lastIndexOf('/');
  return cut < 0 ? '' : path.slice(0, cut);
}


export function owned(bytes: Uint8Array): ArrayBuffer {
  // wasm-bindgen hands out a fresh copy; take its buffer when it is exactly the view.
  if (bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength && bytes.buffer instanceof ArrayBuffer) return bytes.buffer;
  return bytes.slice().buffer as ArrayBuffer;
}

export function thumbnailOf(doc: Document): Thumbnail | null {
  const raw = doc.thumbnail_rgba();
  if (!raw || raw.length < 4) return null;
  const width = raw[0]! | (raw[1]! << 8);
  const height = raw[2]! | (raw[3]! << 8);
  if (raw.length < 4 + width * height * 4) return null;
  return { width, height, rgba: owned(raw.slice(4, 4 + width * height * 4)) };
}


const PAGE = 65536;

/** Whether `thrown` is the codec running out of memory: an ArrayBuffer the engine could not
 *  allocate, or a trap (Rust aborts on a failed allocation) while the WASM memory cannot grow by
 *  an eighth more. The instance is thrown away after a trap, so the test growth costs nothing. */
function exhausted(thrown: unknown): boolean {
  if (thrown instanceof RangeError) return /allocat|memory/i.test(thrown.message);
  if (!(thrown instanceof WebAssembly.RuntimeError) || !memory) return false;
  try {
    memory.grow(Math.max(256, Math.ceil(memory.buffer.byteLength / PAGE / 8)));
    return false;
  } catch {
    return true;
  }
}

/** The error a file that exhausted the codec's memory gets (the page restarts the worker). */
export function outOfMemory(thrown: unknown, file: string | null): CodecError | null {
  if (!exhausted(thrown)) return null;
  const used = memory ? ` at ${Math.round(memory.buffer.byteLength / 1024 / 1024)} MB` : '';
  const message = `${file ?? 'the file'}: too big for this browser: the codec ran out of memory${used} and was restarted`;
  return { code: 'out-of-memory', message, file, chunk: null, offset: null, line: null, column: null };
}
