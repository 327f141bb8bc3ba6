// Installs what a fresh machine lacks, and nothing that is already there.
import { spawn } from 'node:child_process';
import { closeSync, existsSync, mkdirSync, openSync } from 'node:fs';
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
  const logDir = join(root, 'rust', 'target');
  mkdirSync(logDir, { recursive: true });
  const logPath = join(logDir, 'apt-install.log');
  step(`Installing Debian's ${APT_PACKAGES.join(' and ')} in the background (log: ${logPath})`);
  const log = openSync(logPath, 'w');
  const child = spawn('sh', ['-c', `apt-get update && apt-get ${install.join(' ')}`], { stdio: ['ignore', log, log] });
  return new Promise((resolve, reject) => {
    child.on('error', (e) => reject(new Error(`apt-get: ${e.message}`)));
    child.on('exit', (code) => {
      closeSync(log);
      if (code === 0 && haveBrowserTools()) resolve();
      else reject(new Error(`installing ${APT_PACKAGES.join(', ')} failed (exit ${code}); see ${logPath}`));
    });
  });
}

export function setup() {
  setupRust();
  setupNode();
}
