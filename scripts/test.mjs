// `npm test`: set up what is missing, then run every test; exits non-zero if anything fails.
import { main, run, step } from './lib.mjs';
import { setup } from './setup.mjs';
import { buildSite, buildWasm } from './build.mjs';

main(() => {
  setup({ browser: true });
  step('Rust tests (cargo test, whole workspace)');
  run('cargo', ['test', '--workspace', '--manifest-path', 'rust/Cargo.toml']);
  buildWasm();
  buildSite();
  step('Node tests over the real WASM build (tests/)');
  run('node', ['--test', '--test-reporter=spec', 'tests/']);
  step('Browser tests (Playwright in Debian chromium, e2e/)');
  run('playwright', ['test', '--config', 'e2e/playwright.config.ts']);
});
