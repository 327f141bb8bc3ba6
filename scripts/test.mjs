// `npm test`: set up what is missing, then run every test; exits non-zero if anything fails.
import { main, run, step } from './lib.mjs';
import { setup } from './setup.mjs';
import { buildSite, buildWasm } from './build.mjs';

main(() => {
  setup({ browser: true });
  step('Rust tests (cargo test, whole workspace)');
  run('cargo', ['test', '--workspace', '--manifest-path', 'rust/Cargo.toml']);
  step('WASM tests in headless Chromium (wasm-bindgen-test, rust/wasm/tests)');
  run('cargo', ['test', '-p', 'cobweb-wasm', '--test', 'browser', '--target', 'wasm32-unknown-unknown',
    '--manifest-path', 'rust/Cargo.toml'], {
    env: { ...process.env, CHROMEDRIVER: '/usr/bin/chromedriver',
      CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER: 'wasm-bindgen-test-runner' },
  });
  buildWasm();
  buildSite();
  step('Node tests over the real WASM build (tests/)');
  run('node', ['--test', '--test-reporter=spec', 'tests/']);
  step('Browser tests (Playwright in Debian chromium, e2e/)');
  run('playwright', ['test', '--config', 'e2e/playwright.config.ts']);
});
