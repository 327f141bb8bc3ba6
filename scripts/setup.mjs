// Installs what a fresh machine lacks, and nothing that is already there.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { background, freshLog, newer, output, root, run, step } from './lib.mjs';
import { CHROMIUM, CHROMIUM_PACKAGE, DEFAULT_CHROMIUM } from './browser.mjs';

export function setupRust() {
  const targets = output('rustup', ['target', 'list', '--installed']) ?? '';
  if (!targets.split('\n').includes('wasm32-unknown-unknown')) {
    step('Adding the wasm32-unknown-unknown target');
    run('rustup', ['target', 'add', 'wasm32-unknown-unknown']);
  }
  // No wasm-bindgen CLI to install: the glue is written by rust/bindgen, wasm-bindgen's own
  // library built in the workspace at the pinned version.
}

function nodeModulesStale() {
  const lock = join(root, 'package-lock.json');
  const stamp = join(root, 'node_modules', '.package-lock.json');
  return !existsSync(stamp) || newer(lock, stamp) || newer(join(root, 'package.json'), stamp);
}

const npmInstall = () => [existsSync(join(root, 'package-lock.json')) ? 'ci' : 'install', '--no-audit', '--no-fund'];

/**
 * npm's dependencies, installed in the background (log: rust/target/npm-install.log) when
 * missing: a cold set-up downloads them while Rust compiles. Resolves when they are in place.
 */
export function setupNodeInBackground() {
  if (!nodeModulesStale()) return Promise.resolve();
  const logPath = freshLog(join(root, 'rust', 'target', 'npm-install.log'));
  step(`Installing npm dependencies in the background (log: ${logPath})`);
  return background('installing npm dependencies', 'npm', npmInstall(), logPath);
}

const ASSIMP = '/usr/bin/assimp';

/** The apt packages of the browser tests' tools that are not there yet. */
function missingPackages() {
  const tools = [[CHROMIUM, CHROMIUM_PACKAGE], [ASSIMP, 'assimp-utils']];
  return tools.filter(([path]) => !existsSync(path)).map(([, pkg]) => pkg);
}

function haveBrowserTools() {
  return missingPackages().length === 0;
}

/**
 * Debian's chromium-headless-shell (the browser tests; scripts/browser.mjs) and assimp-utils
 * (the outside reader the interchange tests check our files with), those missing. As root it
 * runs in the background, its output in rust/target/apt-install.log: apt waits on the network
 * and dpkg, so it costs the compile that runs meanwhile little. Resolves when installed.
 */
export function setupBrowser() {
  if (haveBrowserTools()) return Promise.resolve();
  if (CHROMIUM !== DEFAULT_CHROMIUM && !existsSync(CHROMIUM)) {
    throw new Error(`COBWEB_CHROMIUM is ${CHROMIUM}, which does not exist`);
  }
  const packages = missingPackages();
  const install = ['install', '-y', '--no-install-recommends', ...packages];
  if (process.getuid?.() !== 0) {
    step(`Installing Debian's ${packages.join(' and ')} for the browser and interchange tests`);
    run('sudo', ['apt-get', 'update']);
    run('sudo', ['apt-get', ...install]);
    return Promise.resolve();
  }
  const logPath = freshLog(join(root, 'rust', 'target', 'apt-install.log'));
  step(`Installing Debian's ${packages.join(' and ')} in the background (log: ${logPath})`);
  return background(`installing ${packages.join(', ')}`, 'sh', ['-c', `apt-get update && apt-get ${install.join(' ')}`], logPath)
    .then(() => {
      if (!haveBrowserTools()) throw new Error(`apt-get installed ${packages.join(', ')} but ${CHROMIUM} or ${ASSIMP} is missing; see ${logPath}`);
    });
}
