// Incoming: the worker reads a dropped file straight into the codec's memory, in slices, and
// opens it from there (web/src/codec/worker-shared.ts, readIntoCodec). What is opened that way
// must be exactly the file, and a file the codec cannot hold must be a clear error, not a trap.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { Document, Incoming, corpusFiles, label } from './wasm.mjs';
import { gridCob } from './big-mesh.mjs';

/** Writes `bytes` in as the worker does: slices of `slice` bytes, a fresh view before each. */
function incomingOf(name, bytes, slice) {
  const incoming = new Incoming(name, bytes.length);
  for (let at = 0; at < bytes.length; at += slice) {
    incoming.view().set(bytes.subarray(at, Math.min(bytes.length, at + slice)), at);
  }
  return incoming;
}

test('a file written in slices opens exactly as the same bytes given to open', () => {
  for (const path of corpusFiles()) {
    const bytes = readFileSync(path);
    const plain = Document.open(label(path), bytes);
    // An odd slice size, so slices end inside chunks and numbers.
    const doc = Document.open_incoming(label(path), incomingOf(label(path), bytes, 4093), () => {});
    assert.equal(doc.info_json(), plain.info_json(), `${label(path)}: same chunk list`);
    assert.ok(Buffer.from(doc.glb()).equals(Buffer.from(plain.glb())), `${label(path)}: same GLB`);
    assert.ok(Buffer.from(doc.source()).equals(bytes), `${label(path)}: the source is the file`);
    plain.free();
    doc.free();
  }
});

test('views taken anew stay right while the codec memory grows between slices', () => {
  // A 300x300 grid is some MB; opening another document between two slices grows the memory,
  // which detaches every view taken before: the next slice's fresh view must still land.
  const { bytes, faces } = gridCob(300);
  const incoming = new Incoming('grid.cob', bytes.length);
  const half = bytes.length >> 1;
  incoming.view().set(bytes.subarray(0, half), 0);
  const other = Document.open('other.cob', gridCob(400).bytes);
  other.glb();
  incoming.view().set(bytes.subarray(half), half);
  other.free();
  assert.equal(incoming.length(), bytes.length);
  const doc = Document.open_incoming('grid.cob', incoming, () => {});
  doc.glb();
  assert.equal(JSON.parse(doc.stats_json()).triangles, faces);
  assert.ok(Buffer.from(doc.source()).equals(Buffer.from(bytes)));
  doc.free();
});

test('a file too big for the codec memory is an out-of-memory error naming it', () => {
  // 3.9 GB: more than a 32-bit WASM memory can add to what it holds.
  assert.throws(() => new Incoming('huge.cob', 3_900_000_000), (e) => {
    const error = JSON.parse(e.message);
    assert.equal(error.code, 'out-of-memory');
    assert.equal(error.file, 'huge.cob');
    assert.match(error.message, /^huge\.cob: too big for this browser: the codec ran out of memory for the file's 3900000000 bytes$/);
    return true;
  });
  // The codec is still usable afterwards.
  const { bytes } = gridCob(20);
  const doc = Document.open_incoming('grid.cob', incomingOf('grid.cob', bytes, 1 << 16), () => {});
  assert.ok(doc.glb().length > 0);
  doc.free();
});

test('a truncated file read this way gets the same error as through open', () => {
  const path = corpusFiles().find((p) => /dwarf\.cob$/.test(p));
  // Cut inside its first chunk: nothing before the cut to show.
  const bytes = readFileSync(path).subarray(0, 600);
  const message = (fn) => {
    try {
      fn();
    } catch (e) {
      return JSON.parse(e.message);
    }
    assert.fail('no error');
  };
  const viaOpen = message(() => Document.open('dwarf.cob', bytes));
  const viaIncoming = message(() => Document.open_incoming('dwarf.cob', incomingOf('dwarf.cob', bytes, 999), () => {}));
  assert.deepEqual(viaIncoming, viaOpen);
  assert.equal(viaOpen.file, 'dwarf.cob');
  assert.equal(viaOpen.cause, 'format');
});
