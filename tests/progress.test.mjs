// Document.open_with_progress: the worker's progress bar is fed from these calls, so they must
// rise, end at the file's length, and keep coming from inside one big object.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { Document, corpusFiles, label } from './wasm.mjs';
import { gridCob } from './big-mesh.mjs';

function openRecording(name, bytes) {
  const calls = [];
  const doc = Document.open_with_progress(name, bytes, (done, total) => calls.push({ done, total }));
  return { doc, calls };
}

test('a big one-object file reports rising progress from inside its PolH, ending at the file length', () => {
  const { bytes } = gridCob(300);
  const { doc, calls } = openRecording('grid.cob', bytes);
  const polh = JSON.parse(doc.info_json()).chunks.find((c) => c.type === 'PolH');
  doc.free();
  assert.ok(calls.length > 0, 'progress was called');
  for (const { total } of calls) assert.equal(total, bytes.length, 'total is the file length');
  for (let i = 1; i < calls.length; i++) assert.ok(calls[i].done >= calls[i - 1].done, `done never falls (call ${i})`);
  assert.equal(calls.at(-1).done, bytes.length, 'the last call is the whole file');
  const inside = new Set(calls.map((c) => c.done).filter((d) => d > polh.offset && d < polh.offset + polh.size));
  assert.ok(inside.size >= 3, `at least three distinct steps inside the PolH (got ${[...inside]})`);
});

test('open_with_progress reads a file exactly as open does', () => {
  for (const path of corpusFiles()) {
    const bytes = readFileSync(path);
    const plain = Document.open(label(path), bytes);
    const { doc, calls } = openRecording(label(path), bytes);
    assert.equal(doc.info_json(), plain.info_json(), `${label(path)}: same chunk list`);
    assert.ok(Buffer.from(doc.glb()).equals(Buffer.from(plain.glb())), `${label(path)}: same GLB`);
    assert.equal(calls.at(-1)?.done, bytes.length, `${label(path)}: progress ends at the file length`);
    plain.free();
    doc.free();
  }
});

test('a throwing progress callback does not stop the read', () => {
  const { bytes, faces } = gridCob(200);
  const doc = Document.open_with_progress('grid.cob', bytes, () => {
    throw new Error('the page went away');
  });
  doc.glb();
  assert.equal(JSON.parse(doc.stats_json()).triangles, faces);
  doc.free();
});
