// What the last green `npm test` ran on, so that a run on exactly the same inputs can say so
// instead of spending five minutes to learn it again (issue #14's warm run, "nothing changed").
//
// The inputs are everything a test can read: every file git would commit (tracked and untracked,
// not ignored, by content), the corpus the tests read, the tools that build and run them (rustc,
// cargo, Node, the installed npm packages, the browser, assimp) and the COBWEB_* settings. Whatever
// is derived from those (rust/target, the WASM package, web/dist) is made again by the run
// anyway. CI never replays (`CI` set), nor does `npm test -- --rerun`; both still remember.
import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { output, root } from './lib.mjs';
import { CHROMIUM } from './browser.mjs';

/** The checkout, its corpus (found as rust/testkit finds it) and where the record is kept. */
function places(at = {}) {
  const tree = at.tree ?? root;
  return {
    tree,
    corpus: at.corpus ?? (process.env.COBWEB_CORPUS || join(tree, '..', 'shared', 'corpus')),
    record: at.record ?? join(tree, 'node_modules', '.cache', 'cobweb', 'last-green.json'),
  };
}

function hashTree(hash, dir) {
  if (!existsSync(dir)) {
    hash.update(`missing ${dir}\n`);
    return;
  }
  const walk = (at) => {
    for (const entry of readdirSync(at, { withFileTypes: true }).sort((a, b) => (a.name < b.name ? -1 : 1))) {
      const path = join(at, entry.name);
      if (entry.isDirectory()) walk(path);
      else if (statSync(path, { throwIfNoEntry: false })?.isFile()) {
        hash.update(`${relative(dir, path)}\0`).update(readFileSync(path)).update('\0');
      }
    }
  };
  walk(dir);
}

/** A digest of the files a test run reads (the checkout's and the corpus), or null when it
 *  cannot be known (no git). `at` (tests only) names another tree, corpus and record. */
export function sourcesDigest(at) {
  const { tree, corpus } = places(at);
  const listed = output('git', ['-C', tree, 'ls-files', '-z', '--cached', '--others', '--exclude-standard']);
  if (listed === null) return null;
  const hash = createHash('sha256');
  for (const file of [...new Set(listed.split('\0').filter(Boolean))].sort()) {
    const path = join(tree, file);
    // A tracked file deleted from the tree is an input too: its absence.
    const bytes = existsSync(path) && statSync(path).isFile() ? readFileSync(path) : null;
    hash.update(`${file}\0`).update(bytes ?? 'deleted').update('\0');
  }
  hash.update('corpus\0');
  hashTree(hash, corpus);
  return hash.digest('hex');
}

/** A digest of every input of the test run: `sources` (as `sourcesDigest` gives them) and the
 *  tools and settings the run uses; null without `sources`. */
export function inputsKey(at, sources = sourcesDigest(at)) {
  if (!sources) return null;
  const { tree } = places(at);
  const hash = createHash('sha256').update(`sources ${sources}\0`);
  const tools = [
    ['rustc', ['-vV']],
    ['cargo', ['-V']],
    ['rustup', ['target', 'list', '--installed']],
    [CHROMIUM, ['--version']],
    ['dpkg-query', ['-W', 'assimp-utils', 'chromium', 'chromium-headless-shell']],
  ];
  for (const [cmd, args] of tools) hash.update(`${cmd} ${args.join(' ')}\0${output(cmd, args) ?? 'missing'}\0`);
  hash.update(`node ${process.version}\0`);
  const installed = join(tree, 'node_modules', '.package-lock.json');
  hash.update(existsSync(installed) ? readFileSync(installed) : 'no node_modules').update('\0');
  for (const name of Object.keys(process.env).filter((n) => n.startsWith('COBWEB_')).sort()) {
    hash.update(`${name}=${process.env[name]}\0`);
  }
  return hash.digest('hex');
}

/** The last green run's record when it ran on `key`, else null. */
export function greenOn(key, at) {
  const { record } = places(at);
  if (!key || !existsSync(record)) return null;
  try {
    const last = JSON.parse(readFileSync(record, 'utf8'));
    return last.key === key ? last : null;
  } catch {
    return null;
  }
}

/** Remembers a green run that took `seconds`, on the inputs there are now, unless its files
 *  changed since `sourcesAtStart` (its `sourcesDigest` when it began). The tools are taken at
 *  the end: a cold run installs them as it goes. */
export function rememberGreen(sourcesAtStart, seconds, at) {
  const { record } = places(at);
  const sources = sourcesDigest(at);
  // Files edited while the tests ran: what passed is not what is there now.
  if (!sourcesAtStart || sources !== sourcesAtStart) return false;
  const key = inputsKey(at, sources);
  mkdirSync(dirname(record), { recursive: true });
  writeFileSync(record, JSON.stringify({ key, at: new Date().toISOString(), seconds: Math.round(seconds) }, null, 2) + '\n');
  return true;
}
