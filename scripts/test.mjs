// `npm test`: set up what is missing, then run every test; exits non-zero if anything fails.
// On exactly the inputs of the last green run it says so and stops (`--rerun` runs anyway).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { greenOn, inputsKey, rememberGreen, sourcesDigest } from './last-green.mjs';
import { background, finish, freshLog, main, root, runAsync, step } from './lib.mjs';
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
  step('Compiling the Rust tests and the glue writer (cargo test --no-run, whole workspace)');
  const testBuild = runAsync('cargo', ['test', '--no-run', ...workspace]);
  testBuild.catch(() => undefined); // awaited below, as the WASM build is
  const wasmLog = freshLog(join(root, 'rust', 'target', 'wasm-build.log'));
  step(`Building the WASM codec in the background (log: ${wasmLog})`);
  // The glue writer comes from the test build: its integration test makes cargo build it there.
  const wasm = buildWasm({ deps, log: wasmLog, glueBuilt: testBuild });
  wasm.catch(() => undefined); // awaited below; this only keeps an early failure from counting as unhandled
  await testBuild;
  await finish("Debian's chromium-headless-shell and assimp", tools);
  // The Rust and Node tests run beside the browser tests, their output in logs printed after:
  // the browser suite leaves a fifth of the two cores idle (its pages wait on each other and on
  // SwiftShader), and the others end long before its stress tests, which run last and alone.
  const rustLog = freshLog(join(root, 'rust', 'target', 'rust-tests.log'));
  step(`Rust tests in the background (cargo test, whole workspace; log: ${rustLog})`);
  const rust = background('the Rust tests', 'cargo', ['test', ...workspace], rustLog);
  await finish('the WASM build', wasm);
  await buildSite();
  const nodeLog = freshLog(join(root, 'rust', 'target', 'node-tests.log'));
  step(`Node tests over the real WASM build in the background (tests/; log: ${nodeLog})`);
  const nodeTests = background('the Node tests', 'node', ['--test', '--test-reporter=spec', 'tests/'], nodeLog);
  step("Browser tests (Playwright in Debian's chromium-headless-shell, e2e/)");
  const browser = runAsync('playwright', ['test', '--config', 'e2e/playwright.config.ts']);
  const outcomes = await Promise.allSettled([rust, nodeTests, browser]);
  for (const [what, log] of [['Rust tests', rustLog], ['Node tests', nodeLog]]) {
    step(`${what}: their log (${log})`);
    process.stdout.write(readFileSync(log, 'utf8'));
  }
  const failed = outcomes.filter((o) => o.status === 'rejected').map((o) => o.reason.message);
  if (failed.length) throw new Error(failed.join('\n'));
  if (sources && !rememberGreen(sources, (Date.now() - started) / 1000)) {
    step('Some file changed while the tests ran: this green run is not remembered');
  }
});
