// `npm test`: set up what is missing, then run every test; exits non-zero if anything fails.
import { join } from 'node:path';
import { background, finish, main, root, run, step } from './lib.mjs';
import { setup, setupBrowser } from './setup.mjs';
import { buildSite } from './build.mjs';

// The WASM face has no native tests (tests/ drives its real build) and the criterion benches are
// not tests: leaving both out spares a cold run wasm-bindgen's macros and criterion's tree.
const workspace = ['--workspace', '--exclude', 'cobweb-wasm', '--exclude', 'cobweb-bench', '--manifest-path', 'rust/Cargo.toml'];

main(async () => {
  setup();
  // Three things at once on a cold machine: apt installs chromium and assimp (waiting on the
  // network and dpkg), the release WASM builds (ending in one long single-threaded LTO step), and
  // the tests compile. The interchange tests need assimp, so the tests run once apt is done.
  const tools = setupBrowser();
  const wasmLog = join(root, 'rust', 'target', 'wasm-build.log');
  step(`Building the WASM codec in the background (log: ${wasmLog})`);
  const wasm = background('the WASM build', process.execPath, ['scripts/build.mjs', '--wasm-only'], wasmLog);
  step('Compiling the Rust tests (cargo test --no-run, whole workspace)');
  run('cargo', ['test', '--no-run', ...workspace]);
  await finish("Debian's chromium and assimp", tools);
  step('Rust tests (cargo test, whole workspace)');
  run('cargo', ['test', ...workspace]);
  await finish('the WASM build', wasm);
  buildSite();
  step('Node tests over the real WASM build (tests/)');
  run('node', ['--test', '--test-reporter=spec', 'tests/']);
  step('Browser tests (Playwright in Debian chromium, e2e/)');
  run('playwright', ['test', '--config', 'e2e/playwright.config.ts']);
});
