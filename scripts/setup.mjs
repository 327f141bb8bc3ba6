// Installs what a fresh machine lacks, and nothing that is already there.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { background, newer, output, root, run, step } from './lib.mjs';

export function setupRust() {
  const targets = output('rustup', ['target', 'list', '--installed']) ?? '';
  if (!targets.split('\n').includes('wasm32-unknown-unknown')) {
    step('Adding the wasm32-unknown-unknown target');
    run('rustup', ['target', 'add', 'wasm32-unknown-unknown']);
  }
  // No wasm-bindgen CLI to install: the glue is written by rust/bindgen, wasm-bindgen's own
  // library built in the workspace at the pinned version.
}

export function setupNode() {
  const lock = join(root, 'package-lock.json');
  const stamp = join(root, 'node_modules', '.package-lock.json');
  if (!existsSync(stamp) || newer(lock, stamp) || newer(join(root, 'package.json'), stamp)) {
    step('Installing npm dependencies');
    run('npm', [existsSync(lock) ? 'ci' : 'install', '--no-audit', '--no-fund']);
  }
}

const APT_PACKAGES = ['chromium', 'assimp-utils'];

function haveBrowserTools() {
  return existsSync('/usr/bin/chromium') && existsSync('/usr/bin/assimp');
}

/**
 * Debian's chromium (the browser tests) and assimp-utils (the outside reader the interchange
 * tests check our files with), when missing. As root it runs in the background, its output in
 * rust/target/apt-install.log: apt waits on the network and dpkg, so it costs the compile that
 * runs meanwhile little. Resolves when installed.
 */
export function setupBrowser() {
  if (haveBrowserTools()) return Promise.resolve();
  const install = ['install', '-y', '--no-install-recommends', ...APT_PACKAGES];
  if (process.getuid?.() !== 0) {
    step(`Installing Debian's ${APT_PACKAGES.join(' and ')} for the browser and interchange tests`);
    run('sudo', ['apt-get', 'update']);
    run('sudo', ['apt-get', ...install]);
    return Promise.resolve();
  }
  const logPath = join(root, 'rust', 'target', 'apt-install.log');
  step(`Installing Debian's ${APT_PACKAGES.join(' and ')} in the background (log: ${logPath})`);
  return background(`installing ${APT_PACKAGES.join(', ')}`, 'sh', ['-c', `apt-get update && apt-get ${install.join(' ')}`], logPath)
    .then(() => {
      if (!haveBrowserTools()) throw new Error(`apt-get installed ${APT_PACKAGES.join(', ')} but /usr/bin/chromium or /usr/bin/assimp is missing; see ${logPath}`);
    });
}

export function setup() {
  setupRust();
  setupNode();
}
