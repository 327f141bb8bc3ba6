// The set-up scripts' background steps (scripts/lib.mjs): npm test runs npm, apt, the WASM build
// and the test compile at once, so a failure in the background must still stop the run and say
// which step failed and why, and a success must not be mistaken for one.
import test from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { background, freshLog, runAsync } from '../scripts/lib.mjs';

const logIn = () => join(mkdtempSync(join(tmpdir(), 'cobweb-scripts-')), 'step.log');

test('a background step that succeeds resolves, its output in its log', async () => {
  const log = freshLog(logIn());
  await background('the echo step', process.execPath, ['-e', 'console.log("compiled")'], log);
  assert.match(readFileSync(log, 'utf8'), /compiled/);
});

test('a background step that fails rejects naming the step, its exit code and the end of its log', async () => {
  const log = freshLog(logIn());
  const script = 'console.log("error[E0308]: mismatched types"); process.exit(101)';
  await assert.rejects(background('the WASM build', process.execPath, ['-e', script], log), (e) => {
    assert.match(e.message, /^the WASM build failed \(.* exited with 101\)/);
    assert.match(e.message, /mismatched types/);
    return true;
  });
});

test('steps sharing a log append to it, and freshLog starts it empty', async () => {
  const log = freshLog(logIn());
  await background('first', process.execPath, ['-e', 'console.log("one")'], log);
  await background('second', process.execPath, ['-e', 'console.log("two")'], log);
  assert.equal(readFileSync(log, 'utf8'), 'one\ntwo\n');
  freshLog(log);
  assert.equal(readFileSync(log, 'utf8'), '');
});

test('a missing command is an error that names the step', async () => {
  await assert.rejects(background('the glue writer', '/nonexistent/cobweb-bindgen', [], freshLog(logIn())), /the glue writer/);
  await assert.rejects(runAsync('/nonexistent/cargo', ['test']), /nonexistent\/cargo/);
});

test('a foreground step that fails rejects with its command line and exit code', async () => {
  await assert.rejects(runAsync(process.execPath, ['-e', 'process.exit(3)']), /exited with 3$/);
});
