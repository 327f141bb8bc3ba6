// Installs what a fresh machine lacks, and nothing that is already there.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { cargoBin, newer, output, pinnedWasmBindgen, root, run, step } from './lib.mjs';

export function setupRust() {
  const targets = output('rustup', ['target', 'list', '--installed']) ?? '';
  if (!targets.split('\n').includes('wasm32-unknown-unknown')) {
    step('Adding the wasm32-unknown-unknown target');
    run('rustup', ['target', 'add', 'wasm32-unknown-unknown']);
  }
  const want = pinnedWasmBindgen();
  const have = output(join(cargoBin, 'wasm-bindgen'), ['--version']) ?? '';
  if (!have.includes(want)) {
    step(`Installing wasm-bindgen-cli ${want} (matches the pinned wasm-bindgen crate)`);
    // No --locked: with it the install fails on a dependency version.
    run('cargo', ['install', 'wasm-bindgen-cli', '--version', want]);
  }
}

export function setupNode() {
  const lock = join(root, 'package-lock.json');
  const stamp = join(root, 'node_modules', '.package-lock.json');
  if (!existsSync(stamp) || newer(lock, stamp) || newer(join(root, 'package.json'), stamp)) {
    step('Installing npm dependencies');
    run('npm', [existsSync(lock) ? 'ci' : 'install', '--no-audit', '--no-fund']);
  }
}

export function setupBrowser() {
  if (existsSync('/usr/bin/chromium') && existsSync('/usr/bin/chromedriver') && existsSync('/usr/bin/assimp')) return;
  step("Installing Debian's chromium and chromium-driver for the browser tests, and assimp-utils (the outside reader the interchange tests use)");
  const sudo = process.getuid?.() === 0 ? [] : ['sudo'];
  const apt = (args) => (sudo.length ? run('sudo', ['apt-get', ...args]) : run('apt-get', args));
  apt(['update']);
  apt(['install', '-y', '--no-install-recommends', 'chromium', 'chromium-driver', 'assimp-utils']);
}

export function setup({ browser = false } = {}) {
  setupRust();
  setupNode();
  if (browser) setupBrowser();
}
