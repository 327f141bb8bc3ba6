// Archive mode in the worker: a dropped .zip read into files, one card's summary of a file, and
// "convert all" into one streamed .zip. Each file is opened, converted and freed before the next,
// so the worker holds one model at a time; the zip grows as a Blob (Chromium keeps big Blobs on
// disk), in slices, never as one growing buffer.
import { Zip, ZipDeflate, ZipPassThrough, unzipSync } from 'fflate';
import { Document, first_free_name } from '../wasm/pkg/cobweb_wasm.js';
import {
  TEST_CONVERT_HANG_NAME, normalizeWarning, polygonObjects, toCodecError,
  type ArchiveFormat, type CodecError, type ConvertFailure, type FileInfo, type FilePayload, type Request, type ScanResult,
} from './protocol';
import { bytesOf, folderOf, loadWasm, openBlob, owned, post, thumbnailOf } from './worker-shared';

/** What a dropped zip may hold that the viewer uses: models and their textures. */
const WANTED = /\.(cob|scn|jpe?g|png|bmp|tga)$/i;
/** Entries flushed into the zip Blob once this many bytes are waiting. */
const SLICE_BYTES = 8 * 1024 * 1024;

/**
 * What the entries used may unpack to together, more than one worker can hold beside a model.
 * fflate itself refuses an entry claiming more than deflate can make of its bytes (1032 per
 * byte), but a .zip of honest entries can still unpack to a thousand times its size.
 */
const MOST_IN_ALL = 2 * 1024 * 1024 * 1024;

/** A zip refused for its sizes, before anything is inflated. */
class TooBig extends Error {}

export async function unzip(request: Extract<Request, { kind: 'unzip' }>): Promise<void> {
  const { file } = request;
  const bytes = await bytesOf(file.blob);
  let entries: Record<string, Uint8Array>;
  let inAll = 0;
  try {
    // Only the entries the viewer can use are inflated; folders and macOS resource forks are passed over.
    entries = unzipSync(bytes, {
      filter: (entry) => {
        if (!WANTED.test(entry.name) || entry.name.startsWith('__MACOSX/')) return false;
        // Stored entries are copied at their stored size, whatever size they claim.
        if (entry.compression !== 0) inAll += entry.originalSize;
        if (inAll > MOST_IN_ALL) {
          throw new TooBig(`its models and images would unpack to more than 2 GiB (at ${entry.name}), more than the viewer can hold; unpack it and drop the files in parts`);
        }
        return true;
      },
    });
  } catch (thrown) {
    const reason = thrown instanceof Error ? thrown.message : String(thrown);
    const message = thrown instanceof TooBig ? `${file.name}: ${reason}` : `${file.name}: not a readable .zip (${reason})`;
    throw new Error(JSON.stringify({ code: 'zip', message, file: file.name }));
  }
  const inside = file.path ? folderOf(file.path) : '';
  const files: FilePayload[] = Object.entries(entries).map(([path, data]) => {
    const name = path.split('/').pop() ?? path;
    return { name, blob: new Blob([data as Uint8Array<ArrayBuffer>]), path: inside ? `${inside}/${path}` : path };
  });
  post({ kind: 'unzipped', job: request.job, files });
}

/** A 53-bit digest of `bytes` with their length (cyrb53, public domain: two multiply-xor lanes),
 *  so that convert-all remembers each texture it wrote without holding its bytes, which the zip's
 *  Blob already holds (on disk, where it is large). Called from the codec's synchronous callback,
 *  where SubtleCrypto's promise cannot be awaited. */
function digest(bytes: Uint8Array): string {
  let h1 = 0xdeadbeef;
  let h2 = 0x41c6ce57;
  for (let i = 0; i < bytes.length; i++) {
    const b = bytes[i]!;
    h1 = Math.imul(h1 ^ b, 2654435761);
    h2 = Math.imul(h2 ^ b, 1597334677);
  }
  h1 = Math.imul(h1 ^ (h1 >>> 16), 2246822507) ^ Math.imul(h2 ^ (h2 >>> 13), 3266489909);
  h2 = Math.imul(h2 ^ (h2 >>> 16), 2246822507) ^ Math.imul(h1 ^ (h1 >>> 13), 3266489909);
  return `${bytes.length}:${(4294967296 * (2097151 & h2) + (h1 >>> 0)).toString(36)}`;
}

async function openDocument(file: FilePayload, textures: FilePayload[]): Promise<Document> {
  const doc = await openBlob(file.name, file.blob);
  try {
    if (file.path) doc.set_folder(folderOf(file.path));
    for (const texture of textures) doc.add_texture(texture.path ?? texture.name, await bytesOf(texture.blob));
    return doc;
  } catch (thrown) {
    doc.free();
    throw thrown;
  }
}

function failed(thrown: unknown, file: string): CodecError {
  const { error, poisoned } = toCodecError(thrown, file);
  // A panic leaves the WASM instance unusable: the job stops and the page replaces the worker.
  if (poisoned) throw thrown;
  return error;
}

export async function scan(request: Extract<Request, { kind: 'scan' }>): Promise<void> {
  const { file } = request;
  await loadWasm();
  const result: ScanResult = { size: file.blob.size, flavour: null, objects: 0, triangles: null, warnings: [], error: null, thumbnail: null, glb: null };
  let doc: Document;
  try {
    doc = await openDocument(file, request.textures);
  } catch (thrown) {
    result.error = failed(thrown, file.name);
    post({ kind: 'scanned', job: request.job, result });
    return;
  }
  try {
    const info = JSON.parse(doc.info_json()) as FileInfo;
    result.flavour = info.flavour;
    result.objects = polygonObjects(info);
    result.warnings = info.warnings.map(normalizeWarning);
    result.thumbnail = thumbnailOf(doc);
    try {
      const glb = doc.glb();
      if (!result.thumbnail) result.glb = owned(glb);
      result.triangles = (JSON.parse(doc.stats_json()) as { triangles: number }).triangles;
      // concat, not push(...): a spread of 130,000 warnings into one call overflows the stack.
      result.warnings = result.warnings.concat((JSON.parse(doc.last_warnings_json()) as unknown[]).map(normalizeWarning));
    } catch (thrown) {
      result.error = failed(thrown, file.name);
    }
  } finally {
    doc.free();
  }
  const transfer: Transferable[] = [];
  if (result.thumbnail) transfer.push(result.thumbnail.rgba);
  if (result.glb) transfer.push(result.glb);
  post({ kind: 'scanned', job: request.job, result }, transfer);
}

/** The relative path of `path` converted to `format`: the same folders, the new extension. */
export function convertedPath(path: string, format: ArchiveFormat): string {
  if (format === 'cob-ascii' || format === 'cob-binary') return path;
  const dot = path.lastIndexOf('.');
  const stem = dot > path.lastIndexOf('/') + 1 ? path.slice(0, dot) : path;
  return `${stem}.${format}`;
}

function convert(doc: Document, format: ArchiveFormat): Uint8Array {
  switch (format) {
    case 'glb': return doc.glb();
    case 'gltf': return doc.gltf();
    case 'cob-ascii': return doc.export('ascii');
    case 'cob-binary': return doc.export('binary');
    case 'stl': return doc.stl();
    default:
      throw new Error(JSON.stringify({ code: 'usage', message: `${doc.name()}: the codec has no ${format} writer` }));
  }
}

/** A zip written as it goes: finished bytes are folded into a Blob every few megabytes. */
class ZipBlob {
  private readonly zip: Zip;
  private blob = new Blob([]);
  private waiting: Uint8Array[] = [];
  private waitingBytes = 0;
  private error: Error | null = null;
  private done = false;

  constructor() {
    this.zip = new Zip((error, chunk, final) => {
      if (error) {
        this.error = error;
        return;
      }
      this.waiting.push(chunk);
      this.waitingBytes += chunk.length;
      if (this.waitingBytes >= SLICE_BYTES || final) this.fold();
      if (final) this.done = true;
    });
  }

  /** Adds one entry; text compresses well, GLB and images hardly do and are stored as they are. */
  add(path: string, bytes: Uint8Array, compress: boolean): void {
    const entry = compress ? new ZipDeflate(path, { level: 6 }) : new ZipPassThrough(path);
    this.zip.add(entry);
    entry.push(bytes, true);
    if (this.error) throw this.error;
  }

  finish(): Blob {
    this.zip.end();
    if (this.error) throw this.error;
    if (!this.done) throw new Error('the zip did not finish');
    return this.blob;
  }

  private fold(): void {
    this.blob = new Blob([this.blob, ...(this.waiting as Uint8Array<ArrayBuffer>[])], { type: 'application/zip' });
    this.waiting = [];
    this.waitingBytes = 0;
  }
}

/** A second entry of one path (`a.cob` and `A.scn` both make `a.glb`, one file once unpacked on
 *  Windows or macOS) gets `a~2.glb`, numbered by the codec's rule (the CLI's batch and a texture
 *  beside another are numbered by it too), so no entry hides another. */
function uniquePath(path: string, taken: Set<string>): string {
  const folder = path.slice(0, path.lastIndexOf('/') + 1);
  const chosen = folder + first_free_name(path.slice(folder.length), (name: string) => taken.has((folder + name).toLowerCase()));
  taken.add(chosen.toLowerCase());
  return chosen;
}

export async function convertAll(request: Extract<Request, { kind: 'convert-all' }>): Promise<void> {
  const { job, items, format } = request;
  await loadWasm();
  const zip = new ZipBlob();
  const taken = new Set<string>();
  // What the OBJs' textures put in the zip, by lower-cased path, as their digests: a model's
  // texture of the same name and bytes is written once; one of other bytes gets a numbered name,
  // which its .mtl names.
  const images = new Map<string, string>();
  const failures: ConvertFailure[] = [];
  // GLB and glTF carry their textures inside, and an OBJ's go beside it (converted where no
  // browser shows them, with masks); the trueSpace files name theirs, which go beside them.
  const carriesTextures = format === 'glb' || format === 'gltf' || format === 'obj';
  let converted = 0;
  for (const [done, item] of items.entries()) {
    if (request.testHooks && item.file.name === TEST_CONVERT_HANG_NAME) {
      for (;;) {
        // Spins like a conversion that never ends: only cancelling (or the watchdog) stops it.
      }
    }
    const out = uniquePath(convertedPath(item.path, format), taken);
    try {
      const doc = await openDocument(item.file, carriesTextures ? request.textures : []);
      try {
        if (format === 'obj') {
          // The .obj, its .mtl and its textures, side by side.
          const folder = out.slice(0, out.lastIndexOf('/') + 1);
          const stem = out.slice(folder.length).replace(/\.obj$/, '');
          const takenHere = (name: string, bytes: Uint8Array): boolean => {
            const key = (folder + name).toLowerCase();
            const there = images.get(key);
            return there ? there !== digest(bytes) : taken.has(key);
          };
          const [main, mtl, ...beside] = doc.obj_beside(stem, takenHere) as { name: string; bytes: Uint8Array }[];
          if (main) zip.add(out, main.bytes, true);
          if (mtl) zip.add(uniquePath(folder + mtl.name, taken), mtl.bytes, true);
          for (const f of beside) {
            const key = (folder + f.name).toLowerCase();
            if (images.has(key)) continue;
            images.set(key, digest(f.bytes));
            taken.add(key);
            zip.add(folder + f.name, f.bytes, false);
          }
        } else {
          zip.add(out, convert(doc, format), format === 'gltf' || format === 'cob-ascii');
        }
        converted++;
      } finally {
        doc.free();
      }
    } catch (thrown) {
      failures.push({ path: item.path, message: failed(thrown, item.file.name).message });
    }
    post({ kind: 'convert-step', job, done: done + 1, total: items.length, path: item.path });
  }
  if (!carriesTextures) {
    for (const texture of request.textures) zip.add(uniquePath(texture.path ?? texture.name, taken), await bytesOf(texture.blob), false);
  }
  post({ kind: 'converted-all', job, result: { zip: zip.finish(), converted, failures } });
}
