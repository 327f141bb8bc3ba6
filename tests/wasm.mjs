// Loads the real WASM build (web/src/wasm/pkg, made by `npm run build:wasm`) into Node.
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
export const root = join(here, '..');
const pkg = join(root, 'web', 'src', 'wasm', 'pkg');

const wasm = await import(join(pkg, 'cobweb_wasm.js'));
wasm.initSync({ module: readFileSync(join(pkg, 'cobweb_wasm_bg.wasm')) });
export const { Document, Incoming } = wasm;

export const corpus = process.env.COBWEB_CORPUS ?? join(root, '..', 'shared', 'corpus');
export const damaged = join(corpus, 'assimp', 'history', 'dwarf.broken-pre-a50b94d.cob');
export const textures = join(corpus, 'assimp', 'textures');

/** Every trueSpace file of the corpus that trueSpace wrote intact. */
export function corpusFiles() {
  const out = [];
  const walk = (dir) => {
    for (const name of readdirSync(dir).sort()) {
      const p = join(dir, name);
      if (statSync(p).isDirectory()) walk(p);
      else if (/\.(cob|scn)$/i.test(name) && p !== damaged) out.push(p);
    }
  };
  walk(corpus);
  if (out.length === 0) throw new Error(`no corpus files under ${corpus}`);
  return out;
}

export const label = (p) => relative(corpus, p);

/** Opens a file; the JSON error the face throws becomes an object. */
export function open(path) {
  return Document.open(label(path), readFileSync(path));
}

export function thrown(fn) {
  try {
    fn();
  } catch (e) {
    return JSON.parse(e.message);
  }
  throw new Error('expected an error');
}
