// Turns a drop or a file pick into files: folders are walked completely (Chromium hands out
// directory entries in batches: read until an empty batch), with the plain file list as the
// fallback when the browser gives no entries.

const MODEL = /\.(cob|scn)$/i;
const IMAGE = /\.(jpe?g|png|bmp|tga)$/i;
/** Models of other formats, converted into trueSpace files. */
const FOREIGN = /\.(glb|gltf|obj)$/i;
const ZIP = /\.zip$/i;

/** Where each file of a dropped folder was in it (`models/textures/TECH01.BMP`). */
const dropPaths = new WeakMap<File, string>();

export function dropPath(file: File): string | undefined {
  return dropPaths.get(file);
}

export interface Collected<T> {
  models: T[];
  images: T[];
  zips: T[];
  /** glTF/GLB/OBJ models to convert into .cob. */
  foreign: T[];
  /** What a foreign model may refer to: every other dropped file (.bin, .mtl, images). */
  companions: T[];
}

export function classify<T extends { name: string }>(files: readonly T[]): Collected<T> {
  const models = files.filter((f) => MODEL.test(f.name)).sort((a, b) => a.name.localeCompare(b.name));
  const images = files.filter((f) => IMAGE.test(f.name));
  const zips = files.filter((f) => ZIP.test(f.name));
  const foreign = files.filter((f) => FOREIGN.test(f.name)).sort((a, b) => a.name.localeCompare(b.name));
  const companions = files.filter((f) => !MODEL.test(f.name) && !FOREIGN.test(f.name) && !ZIP.test(f.name));
  return { models, images, zips, foreign, companions };
}

/** Must be called synchronously in the drop handler: the items die with the event. */
export function filesFromDrop(data: DataTransfer): Promise<File[]> {
  const entries: FileSystemEntry[] = [];
  for (const item of Array.from(data.items ?? [])) {
    if (item.kind !== 'file') continue;
    const entry = typeof item.webkitGetAsEntry === 'function' ? item.webkitGetAsEntry() : null;
    if (entry) entries.push(entry);
  }
  if (entries.length === 0) return Promise.resolve(Array.from(data.files ?? []));
  return Promise.all(entries.map(walk)).then((lists) => lists.flat());
}

async function walk(entry: FileSystemEntry): Promise<File[]> {
  if (entry.isFile) {
    const file = await new Promise<File>((resolve, reject) => (entry as FileSystemFileEntry).file(resolve, reject));
    if (entry.fullPath) dropPaths.set(file, entry.fullPath.replace(/^\//, ''));
    return [file];
  }
  if (!entry.isDirectory) return [];
  const reader = (entry as FileSystemDirectoryEntry).createReader();
  const children: FileSystemEntry[] = [];
  for (;;) {
    const batch = await new Promise<FileSystemEntry[]>((resolve, reject) => reader.readEntries(resolve, reject));
    if (batch.length === 0) break;
    children.push(...batch);
  }
  const lists = await Promise.all(children.map(walk));
  return lists.flat();
}
