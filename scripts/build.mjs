// Builds the WASM face (cargo → cobweb-bindgen → wasm-opt) and the static site in web/dist.
import { existsSync, mkdirSync, renameSync } from 'node:fs';
import { join } from 'node:path';
import { background, finish, main, root, run, step } from './lib.mjs';
import { setup } from './setup.mjs';

export const pkgDir = join(root, 'web', 'src', 'wasm', 'pkg');
const manifest = ['--manifest-path', 'rust/Cargo.toml'];
const target = join(root, 'rust', 'target');

/**
 * The WASM codec in web/src/wasm/pkg. The glue writer compiles in the background meanwhile: it
 * builds in target/debug and the WASM in target/wasm*, whose locks are apart, so the two cargo
 * runs do not wait on each other, and the glue writer's build shares the tests' dependencies.
 */
export async function buildWasm() {
  const glueTool = background('building the glue writer (cobweb-bindgen)', 'cargo',
    ['build', '-p', 'cobweb-bindgen', ...manifest], join(target, 'bindgen-build.log'));
  step('Building the WASM codec (cargo build --profile wasm)');
  run('cargo', ['build', '--profile', 'wasm', '--target', 'wasm32-unknown-unknown', '-p', 'cobweb-wasm', ...manifest]);
  await finish('the glue writer (cobweb-bindgen)', glueTool);
  const wasm = join(target, 'wasm32-unknown-unknown', 'wasm', 'cobweb_wasm.wasm');
  mkdirSync(pkgDir, { recursive: true });
  step('Writing the JS glue (cobweb-bindgen) and optimising the WASM (wasm-opt)');
  run(join(target, 'debug', 'cobweb-bindgen'), [wasm, pkgDir]);
  const out = join(pkgDir, 'cobweb_wasm_bg.wasm');
  // npm binaryen (wasm-opt 132); Debian's wasm-opt 108 breaks current rustc output. -O1, not -O3:
  // after rustc's own opt-level 3 and fat LTO, -O3 took 49 s (-O2 31 s, -O1 11 s, one thread) and
  // converted the 71 MB sphere no faster (first conversion in a fresh Node, 4 runs each: -O1
  // 0.73-0.95 s, -O3 0.92-1.23 s; binary 0.11 s either way).
  run('wasm-opt', ['-O1', '--enable-bulk-memory', '--enable-nontrapping-float-to-int',
    '--enable-sign-ext', '--enable-mutable-globals', '--enable-reference-types',
    '--enable-multivalue', out, '-o', `${out}.opt`]);
  renameSync(`${out}.opt`, out);
  if (!existsSync(join(pkgDir, 'cobweb_wasm.js'))) throw new Error('cobweb-bindgen wrote no JS');
}

export function buildSite() {
  step('Building the site (web/dist)');
  run('vite', ['build', '--config', 'web/vite.config.ts']);
}

if (import.meta.url === `file://${process.argv[1]}`) {
  main(async () => {
    setup();
    await buildWasm();
    if (!process.argv.includes('--wasm-only')) buildSite();
  });
}
