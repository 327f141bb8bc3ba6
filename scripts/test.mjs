// `npm test`: set up what is missing, then run every test; exits non-zero if anything fails.
import { main, run, step } from './lib.mjs';
import { setup, setupBrowser } from './setup.mjs';
import { buildSite, buildWasm } from './build.mjs';

// The WASM face has no native tests (tests/ drives its real build) and the criterion benches are
// not tests: leaving both out spares a cold run wasm-bindgen's macros and criterion's tree.
const workspace = ['--workspace', '--exclude', 'cobweb-wasm', '--exclude', 'cobweb-bench', '--manifest-path', 'rust/Cargo.toml'];

main(async () => {
  setup();
  // apt installs chromium and assimp while the Rust tests compile; the interchange tests need
  // assimp, so they run once both are done.
  const tools = setupBrowser();
  tools.catch(() => undefined); // awaited below; this only keeps a failure from counting as unhandled
  step('Compiling the Rust tests (cargo test --no-run, whole workspace)');
  run('cargo', ['test', '--no-run', ...workspace]);
  await tools;
  step('Rust tests (cargo test, whole workspace)');
  run('cargo', ['test', ...workspace]);
  buildWasm();
  buildSite();
  step('Node tests over the real WASM build (tests/)');
  run('node', ['--test', '--test-reporter=spec', 'tests/']);
  step('Browser tests (Playwright in Debian chromium, e2e/)');
  run('playwright', ['test', '--config', 'e2e/playwright.config.ts']);
});
