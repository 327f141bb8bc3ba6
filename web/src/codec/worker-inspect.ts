// The inspection panels' data, made in the worker: the Khronos validator's report on the GLB we
// produced, the codec's own structure checks, and the materials the GLB holds (with their
// pictures and the textures they name). The validator is loaded on first use (its own chunk), so
// opening a file never waits for it.
import type { Document } from '../wasm/pkg/cobweb_wasm.js';
import {
  normalizeWarning,
  type CodecWarning, type Inspection, type MaterialInfo, type MaterialTexture, type Request, type ValidatorReport,
} from './protocol';
import { post } from './worker-shared';

/** The validator lists at most this many messages (it counts them all). */
const MAX_MESSAGES = 200;

interface RawReport {
  validatorVersion?: string;
  issues?: {
    numErrors?: number; numWarnings?: number; numInfos?: number; numHints?: number; truncated?: boolean;
    messages?: { code?: string; message?: string; severity?: number; pointer?: string; offset?: number }[];
  };
}

async function validate(glb: Uint8Array): Promise<ValidatorReport> {
  const validator = await import('gltf-validator');
  const raw = await validator.validateBytes(glb, { format: 'glb', maxIssues: MAX_MESSAGES, writeTimestamp: false }) as RawReport;
  const issues = raw.issues ?? {};
  const messages = (issues.messages ?? []).map((m) => ({
    code: String(m.code ?? ''),
    message: String(m.message ?? ''),
    severity: typeof m.severity === 'number' ? m.severity : 0,
    pointer: typeof m.pointer === 'string' ? m.pointer : null,
    offset: typeof m.offset === 'number' ? m.offset : null,
  }));
  return {
    version: String(raw.validatorVersion ?? validator.version()),
    errors: issues.numErrors ?? 0,
    warnings: issues.numWarnings ?? 0,
    infos: issues.numInfos ?? 0,
    hints: issues.numHints ?? 0,
    messages,
    truncated: Boolean(issues.truncated),
  };
}

// ---- the GLB's materials ---------------------------------------------------------------------

interface TextureInfoDef { index: number }
interface MaterialDef {
  name?: string;
  pbrMetallicRoughness?: { baseColorFactor?: number[]; baseColorTexture?: TextureInfoDef };
  normalTexture?: TextureInfoDef;
  extras?: { cobweb?: { chunk?: number; texture?: string; bump?: string } };
}
interface GltfJson {
  materials?: MaterialDef[];
  meshes?: { primitives?: { material?: number }[] }[];
  nodes?: { name?: string; mesh?: number; extras?: { cobweb?: { chunk?: number } } }[];
  textures?: { source?: number }[];
  images?: { bufferView?: number; mimeType?: string }[];
  bufferViews?: { byteOffset?: number; byteLength: number }[];
}

/** The GLB's JSON and where its binary chunk's data starts; null when it is not a GLB. Only the
 *  JSON is read: the pictures are sliced out of the Blob as they are needed. */
async function readGlb(glb: Blob): Promise<{ json: GltfJson; binStart: number } | null> {
  if (glb.size < 20) return null;
  const head = new DataView(await glb.slice(0, 20).arrayBuffer());
  if (head.getUint32(0, true) !== 0x46546c67) return null;
  const jsonLength = head.getUint32(12, true);
  if (20 + jsonLength > glb.size) return null;
  const json = JSON.parse(await glb.slice(20, 20 + jsonLength).text()) as GltfJson;
  return { json, binStart: 20 + jsonLength + 8 };
}

/** sRGB display value of a linear glTF factor. */
function srgb(c: number): number {
  const v = Math.min(1, Math.max(0, c));
  return v <= 0.0031308 ? v * 12.92 : 1.055 * v ** (1 / 2.4) - 0.055;
}

function imageOf(json: GltfJson, glb: Blob, binStart: number, texture: TextureInfoDef | undefined): Blob | null {
  const image = json.images?.[json.textures?.[texture?.index ?? -1]?.source ?? -1];
  const view = json.bufferViews?.[image?.bufferView ?? -1];
  if (!image || !view) return null;
  const start = binStart + (view.byteOffset ?? 0);
  if (start + view.byteLength > glb.size) return null;
  return glb.slice(start, start + view.byteLength, image.mimeType ?? 'application/octet-stream');
}

export async function materialsOf(glb: Blob): Promise<MaterialInfo[]> {
  const parsed = await readGlb(glb);
  if (!parsed) return [];
  const { json, binStart } = parsed;
  const users = new Map<number, MaterialInfo['users']>();
  for (const node of json.nodes ?? []) {
    const mesh = node.mesh === undefined ? undefined : json.meshes?.[node.mesh];
    const used = new Set((mesh?.primitives ?? []).map((p) => p.material).filter((m): m is number => m !== undefined));
    for (const m of used) {
      const list = users.get(m) ?? [];
      list.push({ name: node.name ?? '', chunk: node.extras?.cobweb?.chunk ?? null });
      users.set(m, list);
    }
  }
  return (json.materials ?? []).map((m, index) => {
    const tag = m.extras?.cobweb ?? {};
    const [r = 1, g = 1, b = 1, a = 1] = m.pbrMetallicRoughness?.baseColorFactor ?? [];
    const textures: MaterialTexture[] = [];
    if (tag.texture !== undefined) {
      const found = m.pbrMetallicRoughness?.baseColorTexture !== undefined;
      textures.push({ role: 'colour', path: tag.texture, found, image: found ? imageOf(json, glb, binStart, m.pbrMetallicRoughness?.baseColorTexture) : null });
    }
    if (tag.bump !== undefined) textures.push({ role: 'bump', path: tag.bump, found: m.normalTexture !== undefined, image: null });
    return {
      name: m.name ?? `material ${index}`,
      chunk: tag.chunk ?? null,
      colour: [srgb(r), srgb(g), srgb(b)],
      opacity: a,
      textures,
      users: users.get(index) ?? [],
    };
  });
}

// ---- the job ---------------------------------------------------------------------------------

export async function inspect(request: Extract<Request, { kind: 'inspect' }>, doc: Document): Promise<void> {
  const problems: CodecWarning[] = (JSON.parse(doc.problems_json()) as unknown[])
    .map((raw) => ({ ...normalizeWarning(raw), code: (raw as { code?: string }).code ?? 'structure' }));
  const { glb } = request;
  let validator: ValidatorReport | null = null;
  let validatorNote: string | null = null;
  if (!glb) validatorNote = 'There is no GLB to validate: the file did not convert.';
  else if (!request.validate) validatorNote = 'The GLB is big: the validator runs when asked.';
  else {
    try {
      validator = await validate(new Uint8Array(await glb.arrayBuffer()));
    } catch (thrown) {
      validatorNote = `The validator could not run (${thrown instanceof Error ? thrown.message : String(thrown)}).`;
    }
  }
  const result: Inspection = { validator, validatorNote, problems, materials: glb ? await materialsOf(glb) : [] };
  post({ kind: 'inspected', job: request.job, result });
}
