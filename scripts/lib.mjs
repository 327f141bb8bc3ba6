// Shared helpers for the project's scripts. Node built-ins only: these run before `npm install`.
import { spawn, spawnSync } from 'node:child_process';
import { closeSync, existsSync, mkdirSync, openSync, readFileSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { homedir } from 'node:os';

export const root = join(dirname(fileURLToPath(import.meta.url)), '..');
export const cargoBin = join(process.env.CARGO_HOME ?? join(homedir(), '.cargo'), 'bin');
// Make npm's .bin (vite, wasm-opt, playwright) and cargo's binaries visible to every child.
process.env.PATH = [join(root, 'node_modules', '.bin'), cargoBin, process.env.PATH].join(':');

const started = Date.now();
const seconds = () => ((Date.now() - started) / 1000).toFixed(0);

/** Prints a step's title with the seconds since the script began, so a run's log is its profile. */
export function step(title) {
  console.log(`\n\u25b6 [${seconds()} s] ${title}`);
}

/** The last lines of a log, for an error message. */
function tail(path, lines = 40) {
  try {
    return readFileSync(path, 'utf8').trimEnd().split('\n').slice(-lines).join('\n');
  } catch {
    return '';
  }
}

/**
 * Runs a command in the background, its output appended to a log file, while the script goes on;
 * resolves when it exits with 0, and rejects with the log's tail otherwise.
 */
export function background(what, cmd, args, logPath) {
  mkdirSync(dirname(logPath), { recursive: true });
  const log = openSync(logPath, 'a');
  const child = spawn(cmd, args, { cwd: root, stdio: ['ignore', log, log] });
  const done = new Promise((resolve, reject) => {
    child.on('error', (e) => {
      closeSync(log);
      reject(new Error(`${what}: ${cmd}: ${e.message}`));
    });
    child.on('exit', (code, signal) => {
      closeSync(log);
      if (code === 0) resolve();
      else reject(new Error(`${what} failed (${cmd} exited with ${code ?? signal}); the end of ${logPath}:\n${tail(logPath)}`));
    });
  });
  done.catch(() => undefined); // awaited by the caller; this only keeps an early failure from counting as unhandled
  return done;
}

/** Starts a log afresh (background() appends, so that several steps can share one). */
export function freshLog(logPath) {
  mkdirSync(dirname(logPath), { recursive: true });
  closeSync(openSync(logPath, 'w'));
  return logPath;
}

/**
 * Runs a command with inherited output without blocking the event loop, so that background
 * steps awaiting each other (the WASM build's cargo → glue → wasm-opt) go on meanwhile.
 */
export function runAsync(cmd, args) {
  const child = spawn(cmd, args, { cwd: root, stdio: 'inherit' });
  return new Promise((resolve, reject) => {
    child.on('error', (e) => reject(new Error(`${cmd}: ${e.message}`)));
    child.on('exit', (code, signal) => {
      if (code === 0) resolve();
      else reject(new Error(`${cmd} ${args.join(' ')} exited with ${code ?? signal}`));
    });
  });
}

/** Awaits a background step, saying so when it is not done yet. */
export async function finish(what, promise) {
  let done = false;
  promise.then(() => { done = true; }, () => { done = true; });
  await Promise.resolve();
  if (!done) step(`Waiting for ${what}`);
  await promise;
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

export function newer(a, b) {
  return existsSync(a) && existsSync(b) && statSync(a).mtimeMs > statSync(b).mtimeMs;
}

/** Ends the process with a message instead of a stack trace when a step fails. */
export async function main(fn) {
  try {
    await fn();
    console.log(`\n\u2714 [${seconds()} s] done`);
  } catch (e) {
    console.error(`\n\u2716 [${seconds()} s] ${e.message}`);
    process.exit(1);
  }
}
