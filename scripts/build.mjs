// Builds the WASM face (cargo → cobweb-bindgen → wasm-opt) and the static site in web/dist.
import { existsSync, mkdirSync, renameSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { background, finish, freshLog, main, newer, root, runAsync, step } from './lib.mjs';
import { setupNodeInBackground, setupRust } from './setup.mjs';

export const pkgDir = join(root, 'web', 'src', 'wasm', 'pkg');
const manifest = ['--manifest-path', 'rust/Cargo.toml'];
const target = join(root, 'rust', 'target');

/**
 * The WASM codec in web/src/wasm/pkg. The glue writer compiles beside it: it builds in
 * target/debug and the WASM in target/wasm*, whose locks are apart, so the two cargo runs do not
 * wait on each other. `glueBuilt`, when given, is a cargo run already building the glue writer
 * in target/debug (`npm test`'s `cargo test --no-run`, for the writer's own test): a second cargo
 * run there would wait for that one's lock and only then compile the writer's crates, after the
 * WASM was done (50 s of a cold `npm test`). `deps` is the npm install that brings wasm-opt,
 * awaited only when wasm-opt is due. With `log`, every step's output goes there and the build runs
 * wholly in the background of the caller's steps.
 */
export async function buildWasm({ deps = Promise.resolve(), log, glueBuilt } = {}) {
  const exec = log ? (what, cmd, args) => background(what, cmd, args, log) : (_what, cmd, args) => runAsync(cmd, args);
  const say = log ? () => undefined : step;
  const glueTool = glueBuilt ?? background('building the glue writer (cobweb-bindgen)', 'cargo',
    ['build', '-p', 'cobweb-bindgen', ...manifest], freshLog(join(target, 'bindgen-build.log')));
  say('Building the WASM codec (cargo build --profile wasm)');
  await exec('the WASM build', 'cargo', ['build', '--profile', 'wasm', '--target', 'wasm32-unknown-unknown', '-p', 'cobweb-wasm', ...manifest]);
  await (log ? glueTool : finish('the glue writer (cobweb-bindgen)', glueTool));
  const wasm = join(target, 'wasm32-unknown-unknown', 'wasm', 'cobweb_wasm.wasm');
  const glue = join(target, 'debug', 'cobweb-bindgen');
  const out = join(pkgDir, 'cobweb_wasm_bg.wasm');
  // The package is made of the WASM, the glue writer and this script: when it is newer than all
  // three (cargo leaves an unchanged WASM's time alone), a warm run keeps it.
  if ([wasm, glue, fileURLToPath(import.meta.url)].every((input) => newer(out, input)) && existsSync(join(pkgDir, 'cobweb_wasm.js'))) {
    say('The WASM package is up to date (web/src/wasm/pkg)');
    return;
  }
  mkdirSync(pkgDir, { recursive: true });
  say('Writing the JS glue (cobweb-bindgen) and optimising the WASM (wasm-opt)');
  await exec('writing the JS glue', glue, [wasm, pkgDir]);
  await (log ? deps : finish('the npm dependencies', deps));
  // npm binaryen (wasm-opt 132); Debian's wasm-opt 108 breaks current rustc output. -O1, not -O3:
  // after rustc's own opt-level 3 and fat LTO, -O3 took 49 s (-O2 31 s, -O1 11 s, one thread) and
  // converted the 71 MB sphere no faster (first conversion in a fresh Node, 4 runs each: -O1
  // 0.73-0.95 s, -O3 0.92-1.23 s; binary 0.11 s either way).
  await exec('wasm-opt', 'wasm-opt', ['-O1', '--enable-bulk-memory', '--enable-nontrapping-float-to-int',
    '--enable-sign-ext', '--enable-mutable-globals', '--enable-reference-types',
    '--enable-multivalue', out, '-o', `${out}.opt`]);
  renameSync(`${out}.opt`, out);
  if (!existsSync(join(pkgDir, 'cobweb_wasm.js'))) throw new Error('cobweb-bindgen wrote no JS');
}

export function buildSite() {
  step('Building the site (web/dist)');
  return runAsync('vite', ['build', '--config', 'web/vite.config.ts']);
}

if (import.meta.url === `file://${process.argv[1]}`) {
  main(async () => {
    setupRust();
    // npm's packages download while the WASM compiles.
    await buildWasm({ deps: setupNodeInBackground() });
    if (!process.argv.includes('--wasm-only')) await buildSite();
  });
}
