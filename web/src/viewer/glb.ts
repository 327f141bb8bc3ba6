// Hands a GLB to GLTFLoader without copying its binary chunk. GLTFLoader.parse(arrayBuffer)
// copies the whole BIN chunk and then every buffer view again (`slice`): for the 67 MB sphere
// that is 2 × 27 MB of main-thread copying, over 100 ms. Here the JSON chunk is read apart and
// every accessor is pointed straight into the GLB's own ArrayBuffer; the scene is the same.
import { GLTFLoader, type GLTF } from 'three/addons/loaders/GLTFLoader.js';

const MAGIC = 0x46546c67; // 'glTF'
const JSON_CHUNK = 0x4e4f534a;
const BIN_CHUNK = 0x004e4942;
const COMPONENT_BYTES: Record<number, number> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
/** Extensions that read buffer views themselves; with them the stock path is used. */
const VIEW_READERS = ['EXT_meshopt_compression', 'KHR_draco_mesh_compression'];

interface BufferViewDef { buffer: number; byteOffset?: number; byteLength: number; byteStride?: number }
interface AccessorDef { bufferView?: number; byteOffset?: number; componentType: number; sparse?: { indices: { bufferView: number }; values: { bufferView: number } } }
interface ImageDef { bufferView?: number }
interface GltfJson {
  buffers?: { uri?: string }[];
  bufferViews?: BufferViewDef[];
  accessors?: AccessorDef[];
  images?: ImageDef[];
  extensionsUsed?: string[];
}

interface Container { json: GltfJson; binStart: number; binLength: number }

function container(glb: ArrayBuffer): Container | null {
  if (glb.byteLength < 20) return null;
  const view = new DataView(glb);
  if (view.getUint32(0, true) !== MAGIC || view.getUint32(4, true) !== 2) return null;
  const jsonLength = view.getUint32(12, true);
  if (view.getUint32(16, true) !== JSON_CHUNK || 20 + jsonLength > glb.byteLength) return null;
  const json = JSON.parse(new TextDecoder().decode(new Uint8Array(glb, 20, jsonLength))) as GltfJson;
  const at = 20 + jsonLength;
  if (at + 8 > glb.byteLength || view.getUint32(at + 4, true) !== BIN_CHUNK) return { json, binStart: at, binLength: 0 };
  return { json, binStart: at + 8, binLength: Math.min(view.getUint32(at, true), glb.byteLength - at - 8) };
}

/**
 * Rewrites `json` so that accessors of plain buffer views (tightly packed, read only by
 * accessors, aligned) address the whole GLB: their offsets become offsets into it. Returns the
 * views so served.
 */
function pointIntoGlb(json: GltfJson, binStart: number): Set<number> {
  const views = json.bufferViews ?? [];
  const accessors = json.accessors ?? [];
  const direct = new Set<number>();
  views.forEach((v, i) => {
    if (v.buffer === 0 && v.byteStride === undefined) direct.add(i);
  });
  for (const image of json.images ?? []) if (image.bufferView !== undefined) direct.delete(image.bufferView);
  for (const a of accessors) {
    if (a.sparse) {
      direct.delete(a.sparse.indices.bufferView);
      direct.delete(a.sparse.values.bufferView);
      if (a.bufferView !== undefined) direct.delete(a.bufferView);
    }
  }
  for (const a of accessors) {
    if (a.bufferView === undefined || !direct.has(a.bufferView)) continue;
    const start = binStart + (views[a.bufferView]!.byteOffset ?? 0) + (a.byteOffset ?? 0);
    if (start % (COMPONENT_BYTES[a.componentType] ?? 4) !== 0) direct.delete(a.bufferView);
  }
  for (const a of accessors) {
    if (a.bufferView === undefined || !direct.has(a.bufferView)) continue;
    a.byteOffset = binStart + (views[a.bufferView]!.byteOffset ?? 0) + (a.byteOffset ?? 0);
  }
  return direct;
}

/** GLTFLoader.parse over `glb`, sharing its memory with the attributes instead of copying it. */
export function parseGlb(glb: ArrayBuffer): Promise<GLTF> {
  const loader = new GLTFLoader();
  const parsed = container(glb);
  const usable = parsed && parsed.json.buffers?.[0]?.uri === undefined
    && !(parsed.json.extensionsUsed ?? []).some((e) => VIEW_READERS.includes(e));
  let input: ArrayBuffer | GltfJson = glb;
  if (parsed && usable) {
    const { json, binStart, binLength } = parsed;
    const direct = pointIntoGlb(json, binStart);
    const views = json.bufferViews ?? [];
    loader.register(() => ({
      name: 'cobweb_glb_in_place',
      loadBufferView: (index: number): Promise<ArrayBuffer> | null => {
        const def = views[index];
        if (!def || def.buffer !== 0) return null;
        if (direct.has(index)) return Promise.resolve(glb);
        // Images and the like: their own small copy, as the stock loader makes.
        const start = binStart + (def.byteOffset ?? 0);
        if (start + def.byteLength > binStart + binLength) return Promise.reject(new Error(`glTF buffer view ${index} runs past the binary chunk`));
        return Promise.resolve(glb.slice(start, start + def.byteLength));
      },
    }));
    input = json;
  }
  return new Promise<GLTF>((resolve, reject) => {
    loader.parse(input as ArrayBuffer, '', resolve, (error) => reject(error instanceof Error ? error : new Error(String(error))));
  });
}
