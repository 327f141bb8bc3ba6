// The same WASM codec the page runs, loaded in Node: what the page shows and downloads is
// compared with what the codec itself says and writes for the same input.
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { Document, import_to_cob, initSync } from '../../web/src/wasm/pkg/cobweb_wasm.js';

const here = dirname(fileURLToPath(import.meta.url));
export const corpus = resolve(here, '../../../shared/corpus/assimp');

initSync({ module: readFileSync(resolve(here, '../../web/src/wasm/pkg/cobweb_wasm_bg.wasm')) });

export const DAMAGED = 'history/dwarf.broken-pre-a50b94d.cob';
/** Every corpus model the viewer must open (all but the damaged one). */
export const MODELS = [
  'dwarf.cob', 'dwarf_ascii.cob', 'molecule.cob', 'molecule_ascii.cob', 'spider_4_3.cob', 'spider_4_3_ascii.cob',
  'spider_6_6.cob', 'spider_6_6_ascii.cob', 'history/molecule_ascii.pre-5819.cob',
];
export const TEXTURES = ['textures/axe.jpg', 'textures/dwarf.jpg', 'textures/dwarf2.jpg'];

export function corpusFile(name: string): string {
  return resolve(corpus, name);
}

export function withDocument<T>(name: string, bytes: Uint8Array, use: (doc: Document) => T): T {
  const doc = Document.open(name, bytes);
  try {
    return use(doc);
  } finally {
    doc.free();
  }
}

export interface Info {
  flavour: 'ascii' | 'binary';
  chunks: { type: string; id: number; offset: number; name?: string }[];
}

export function infoOf(name: string, bytes: Uint8Array): Info {
  return withDocument(name, bytes, (doc) => JSON.parse(doc.info_json()) as Info);
}

export function sampleInfo(): Info {
  const doc = Document.sample();
  try {
    return JSON.parse(doc.info_json()) as Info;
  } finally {
    doc.free();
  }
}

export function exportOf(name: string, bytes: Uint8Array, format: 'ascii' | 'binary' | 'glb' | 'gltf' | 'stl'): Uint8Array {
  return withDocument(name, bytes, (doc) => {
    if (format === 'glb') return doc.glb();
    if (format === 'gltf') return doc.gltf();
    if (format === 'stl') return doc.stl();
    return doc.export(format);
  });
}

/** The error the codec throws for a file (its JSON), or null when the file opens. */
export function openError(name: string, bytes: Uint8Array): { code: string; offset: number | null; message: string; text: string } | null {
  try {
    Document.open(name, bytes).free();
    return null;
  } catch (thrown) {
    return JSON.parse((thrown as Error).message) as { code: string; offset: number | null; message: string; text: string };
  }
}

/** OBJ export as the codec writes it, given the same textures: the .obj, the .mtl, then textures. */
export function objOf(name: string, bytes: Uint8Array, stem: string, textures: { name: string; bytes: Uint8Array }[]): { name: string; bytes: Uint8Array }[] {
  return withDocument(name, bytes, (doc) => {
    for (const t of textures) doc.add_texture(t.name, t.bytes);
    return doc.obj(stem) as { name: string; bytes: Uint8Array }[];
  });
}

/** A glTF/OBJ model converted as the codec does it (`beside`: the files next to it, an OBJ's
 *  .mtl and textures): the .cob first, then its textures. */
export function importOf(name: string, bytes: Uint8Array, flavour: 'ascii' | 'binary', beside: { name: string; bytes: Uint8Array }[] = []): { name: string; bytes: Uint8Array }[] {
  const result = import_to_cob(name, bytes, beside.map((f) => f.name), beside.map((f) => f.bytes), flavour);
  return (result as { files: { name: string; bytes: Uint8Array }[] }).files;
}

/** The GLB the codec makes of a model with its textures (embedded). */
export function glbWith(name: string, bytes: Uint8Array, textures: { name: string; bytes: Uint8Array }[]): Uint8Array {
  return withDocument(name, bytes, (doc) => {
    for (const t of textures) doc.add_texture(t.name, t.bytes);
    return doc.glb();
  });
}
