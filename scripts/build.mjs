// Builds the WASM face (cargo → wasm-bindgen → wasm-opt) and the static site in web/dist.
import { existsSync, mkdirSync, renameSync } from 'node:fs';
import { join } from 'node:path';
import { main, root, run, step } from './lib.mjs';
import { setup } from './setup.mjs';

export const pkgDir = join(root, 'web', 'src', 'wasm', 'pkg');

export function buildWasm() {
  step('Building the WASM codec');
  run('cargo', ['build', '--release', '--target', 'wasm32-unknown-unknown', '-p', 'cobweb-wasm',
    '--manifest-path', 'rust/Cargo.toml']);
  const wasm = join(root, 'rust', 'target', 'wasm32-unknown-unknown', 'release', 'cobweb_wasm.wasm');
  mkdirSync(pkgDir, { recursive: true });
  run('wasm-bindgen', ['--target', 'web', '--out-dir', pkgDir, wasm]);
  const out = join(pkgDir, 'cobweb_wasm_bg.wasm');
  // npm binaryen (wasm-opt 132); Debian's wasm-opt 108 breaks current rustc output.
  run('wasm-opt', ['-O3', '--enable-bulk-memory', '--enable-nontrapping-float-to-int',
    '--enable-sign-ext', '--enable-mutable-globals', '--enable-reference-types',
    '--enable-multivalue', out, '-o', `${out}.opt`]);
  renameSync(`${out}.opt`, out);
}

export function buildSite() {
  step('Building the site (web/dist)');
  run('vite', ['build', '--config', 'web/vite.config.ts']);
}

if (import.meta.url === `file://${process.argv[1]}`) {
  main(() => {
    setup();
    buildWasm();
    if (!process.argv.includes('--wasm-only')) buildSite();
    if (!existsSync(join(pkgDir, 'cobweb_wasm.js'))) throw new Error('wasm-bindgen wrote no JS');
  });
}
