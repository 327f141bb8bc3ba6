// `npm test`: set up what is missing, then run every test; exits non-zero if anything fails.
// On exactly the inputs of the last green run it says so and stops (`--rerun` runs anyway).
import { join } from 'node:path';
import { greenOn, inputsKey, rememberGreen, sourcesDigest } from './last-green.mjs';
import { finish, freshLog, main, root, runAsync, step } from './lib.mjs';
import { setupBrowser, setupNodeInBackground, setupRust } from './setup.mjs';
import { buildSite, buildWasm } from './build.mjs';

// The WASM face has no native tests (tests/ drives its real build) and the criterion benches are
// not tests: leaving both out spares a cold run wasm-bindgen's macros and criterion's tree.
const workspace = ['--workspace', '--exclude', 'cobweb-wasm', '--exclude', 'cobweb-bench', '--manifest-path', 'rust/Cargo.toml'];

main(async () => {
  const started = Date.now();
  // CI always runs everything (a replay there would prove nothing about the clean clone), and
  // so does `--rerun`; both still remember a green run for the next plain `npm test`.
  const sources = sourcesDigest();
  const last = process.env.CI || process.argv.includes('--rerun') ? null : greenOn(inputsKey(undefined, sources));
  if (last) {
    step(`Nothing changed since every test passed (${last.at}, ${last.seconds} s): the sources, the corpus, `
      + 'the toolchain, chromium, assimp and the npm packages are the same; not run again '
      + '(`npm test -- --rerun` runs them anyway)');
    return;
  }
  setupRust();
  // On a cold machine four things at once: npm and apt download (chromium and assimp; they wait
  // on the network and dpkg more than on the CPU), the release WASM builds (ending in one long
  // single-threaded LTO step), and the tests compile. The interchange tests need assimp, so the
  // tests run once apt is done.
  const deps = setupNodeInBackground();
  const tools = setupBrowser();
  const wasmLog = freshLog(join(root, 'rust', 'target', 'wasm-build.log'));
  step(`Building the WASM codec in the background (log: ${wasmLog})`);
  const wasm = buildWasm({ deps, log: wasmLog });
  wasm.catch(() => undefined); // awaited below; this only keeps an early failure from counting as unhandled
  step('Compiling the Rust tests (cargo test --no-run, whole workspace)');
  await runAsync('cargo', ['test', '--no-run', ...workspace]);
  await finish("Debian's chromium and assimp", tools);
  step('Rust tests (cargo test, whole workspace)');
  await runAsync('cargo', ['test', ...workspace]);
  await finish('the WASM build', wasm);
  await buildSite();
  step('Node tests over the real WASM build (tests/)');
  await runAsync('node', ['--test', '--test-reporter=spec', 'tests/']);
  step("Browser tests (Playwright in Debian's chromium-headless-shell, e2e/)");
  await runAsync('playwright', ['test', '--config', 'e2e/playwright.config.ts']);
  if (sources && !rememberGreen(sources, (Date.now() - started) / 1000)) {
    step('Some file changed while the tests ran: this green run is not remembered');
  }
});
