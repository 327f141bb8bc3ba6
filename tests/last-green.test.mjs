// The warm `npm test` replay (scripts/last-green.mjs): a green run is remembered on a digest of
// everything the tests read, and only a run on exactly those inputs may say "nothing changed".
// Each case builds a small git checkout and corpus of its own in a temp folder (not this repo).
import test from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { greenOn, inputsKey, rememberGreen, sourcesDigest } from '../scripts/last-green.mjs';

function checkout() {
  const base = mkdtempSync(join(tmpdir(), 'cobweb-green-'));
  const tree = join(base, 'main');
  const corpus = join(base, 'corpus');
  mkdirSync(join(tree, 'rust'), { recursive: true });
  mkdirSync(join(corpus, 'assimp'), { recursive: true });
  writeFileSync(join(tree, '.gitignore'), 'node_modules/\nrust/target/\n');
  writeFileSync(join(tree, 'rust', 'lib.rs'), 'fn main() {}\n');
  writeFileSync(join(corpus, 'assimp', 'dwarf.cob'), 'Caligari V00.01ALH \n');
  execFileSync('git', ['init', '-q', tree]);
  execFileSync('git', ['-C', tree, 'add', '.']);
  return { tree, corpus, record: join(tree, 'node_modules', '.cache', 'last-green.json') };
}

test('a green run is replayed only on the very inputs it ran on', () => {
  const at = checkout();
  const key = inputsKey(at);
  assert.match(key, /^[0-9a-f]{64}$/);
  assert.equal(greenOn(key, at), null, 'nothing is remembered before a green run');
  assert.ok(rememberGreen(sourcesDigest(at), 312, at));
  const last = greenOn(inputsKey(at), at);
  assert.equal(last?.seconds, 312);
  // What the run itself leaves in ignored places (builds, the record) changes nothing.
  mkdirSync(join(at.tree, 'rust', 'target'), { recursive: true });
  writeFileSync(join(at.tree, 'rust', 'target', 'cobweb'), 'binary');
  assert.equal(inputsKey(at), key);
});

test('an edited, added, deleted or corpus file, or a COBWEB_ setting, is a change', () => {
  const at = checkout();
  const key = inputsKey(at);
  const changes = [
    () => writeFileSync(join(at.tree, 'rust', 'lib.rs'), 'fn main() { }\n'),
    () => writeFileSync(join(at.tree, 'rust', 'new_test.rs'), '#[test] fn t() {}\n'),
    () => rmSync(join(at.tree, 'rust', 'lib.rs')),
    () => writeFileSync(join(at.corpus, 'assimp', 'dwarf.cob'), 'Caligari V00.01BLH \n'),
    () => writeFileSync(join(at.corpus, 'assimp', 'spider.cob'), 'Caligari V00.01ALH \n'),
  ];
  let previous = key;
  for (const change of changes) {
    change();
    const now = inputsKey(at);
    assert.notEqual(now, previous, String(change));
    previous = now;
  }
  process.env.COBWEB_CORPUS_TEST_SETTING = '1';
  try {
    assert.notEqual(inputsKey(at), previous, 'a COBWEB_ variable');
  } finally {
    delete process.env.COBWEB_CORPUS_TEST_SETTING;
  }
  assert.equal(inputsKey(at), previous);
});

test('a green run whose files changed while it ran is not remembered', () => {
  const at = checkout();
  const key = inputsKey(at);
  const sources = sourcesDigest(at);
  writeFileSync(join(at.tree, 'rust', 'lib.rs'), '// edited during the run\n');
  assert.equal(rememberGreen(sources, 300, at), false);
  assert.equal(greenOn(key, at), null);
  assert.equal(greenOn(inputsKey(at), at), null);
});

test('what a cold run installs as it goes is taken at its end, and a later change to it is a change', () => {
  // A cold `npm test` starts without node_modules (npm ci runs beside the build): the run is
  // remembered with the packages it installed, and replayed only while they stay the same.
  const at = checkout();
  const sources = sourcesDigest(at);
  const before = inputsKey(at, sources);
  mkdirSync(join(at.tree, 'node_modules'), { recursive: true });
  writeFileSync(join(at.tree, 'node_modules', '.package-lock.json'), '{"packages": {"three": "0.187.0"}}');
  assert.ok(rememberGreen(sources, 610, at));
  assert.equal(greenOn(before, at), null, 'the inputs before the install are not the ones remembered');
  assert.equal(greenOn(inputsKey(at), at)?.seconds, 610);
  writeFileSync(join(at.tree, 'node_modules', '.package-lock.json'), '{"packages": {"three": "0.188.0"}}');
  assert.equal(greenOn(inputsKey(at), at), null, 'another npm package version');
});

test('outside a git checkout nothing is replayed', () => {
  const bare = mkdtempSync(join(tmpdir(), 'cobweb-nogit-'));
  const at = { tree: bare, corpus: bare, record: join(bare, 'record.json') };
  assert.equal(sourcesDigest(at), null);
  assert.equal(inputsKey(at), null);
  assert.equal(rememberGreen(null, 1, at), false);
  assert.equal(greenOn(null, at), null);
});
