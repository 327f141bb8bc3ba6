// Shared helpers for the project's scripts. Node built-ins only: these run before `npm install`.
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { homedir } from 'node:os';

export const root = join(dirname(fileURLToPath(import.meta.url)), '..');
export const cargoBin = join(process.env.CARGO_HOME ?? join(homedir(), '.cargo'), 'bin');
// Make freshly installed cargo binaries (wasm-bindgen) and npm's .bin visible to every child.
process.env.PATH = [join(root, 'node_modules', '.bin'), cargoBin, process.env.PATH].join(':');

export function step(title) {
  console.log(`\n\u25b6 ${title}`);
}

/** Runs a command with inherited output; throws on a non-zero exit. */
export function run(cmd, args, options = {}) {
  const r = spawnSync(cmd, args, { stdio: 'inherit', cwd: root, ...options });
  if (r.error) throw new Error(`${cmd}: ${r.error.message}`);
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} exited with ${r.status ?? r.signal}`);
}

/** Runs a command quietly and returns its stdout, or null when it fails or is missing. */
export function output(cmd, args) {
  const r = spawnSync(cmd, args, { cwd: root, encoding: 'utf8' });
  return r.status === 0 ? r.stdout : null;
}

/** The exact wasm-bindgen version pinned in the workspace; the CLI must match it. */
export function pinnedWasmBindgen() {
  const toml = readFileSync(join(root, 'rust', 'Cargo.toml'), 'utf8');
  const m = toml.match(/^wasm-bindgen\s*=\s*"=([0-9.]+)"/m);
  if (!m) throw new Error('rust/Cargo.toml does not pin wasm-bindgen = "=X.Y.Z"');
  return m[1];
}

export function newer(a, b) {
  return existsSync(a) && existsSync(b) && statSync(a).mtimeMs > statSync(b).mtimeMs;
}

/** Ends the process with a message instead of a stack trace when a step fails. */
export async function main(fn) {
  try {
    await fn();
  } catch (e) {
    console.error(`\n\u2716 ${e.message}`);
    process.exit(1);
  }
}
