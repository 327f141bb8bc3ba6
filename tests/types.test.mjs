// The viewer's TypeScript type-checks: Vite builds it with esbuild, which strips the types
// without checking them, so without this a type error reaches the browser tests (or users) as
// whatever the JavaScript then does. The page and its workers have different globals (DOM,
// WebWorker), hence two projects; both read the WASM's generated .d.ts, built before these tests.
import test from 'node:test';
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const tsc = createRequire(import.meta.url).resolve('typescript/bin/tsc');

function typeCheck(project) {
  return new Promise((resolve) => {
    execFile(process.execPath, [tsc, '--noEmit', '-p', join(root, project)], { cwd: root }, (error, stdout, stderr) => resolve({ code: error ? error.code : 0, output: stdout + stderr }));
  });
}

for (const project of ['web/tsconfig.json', 'web/tsconfig.worker.json']) {
  test(`${project} type-checks without an error`, async () => {
    const { code, output } = await typeCheck(project);
    assert.equal(code, 0, `tsc -p ${project}:\n${output}`);
  });
}
