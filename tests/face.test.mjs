// What the viewer's worker calls on the WASM face, over the release build the site ships (these
// were wasm-bindgen-test cases run in Chromium on a debug build of their own; the e2e specs run
// this same build in Chromium).
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { corpus, thrown, Document } from './wasm.mjs';

const molecule = readFileSync(join(corpus, 'assimp', 'molecule.cob'));

test('the molecule opens and lists its four meshes, END last', () => {
  const info = JSON.parse(Document.open('molecule.cob', molecule).info_json());
  assert.equal(info.chunks.filter((c) => c.type === 'PolH').length, 4);
  assert.equal(info.chunks.at(-1).type, 'END ');
});

test('the molecule exported as binary is its own bytes', () => {
  assert.ok(Buffer.from(Document.open('molecule.cob', molecule).export('binary')).equals(molecule));
});

test('the hand-edited molecule saved by an editor as UTF-16 opens, its export goes back as it came, its binary is trueSpace\'s', () => {
  // Notepad's "Unicode": a byte order mark, then two bytes a character.
  const text = readFileSync(join(corpus, 'assimp', 'molecule_ascii.cob'));
  const utf16 = Buffer.concat([Buffer.from([0xff, 0xfe]), Buffer.from(text.toString('latin1'), 'utf16le')]);
  const doc = Document.open('molecule_utf16.cob', utf16);
  const info = JSON.parse(doc.info_json());
  assert.equal(info.warnings[0].code, 'text-encoding');
  assert.equal(info.chunks.filter((c) => c.type === 'PolH').length, 4);
  assert.ok(Buffer.from(doc.export('ascii')).equals(utf16));
  const plain = Document.open('molecule_ascii.cob', text);
  assert.ok(Buffer.from(doc.export('binary')).equals(Buffer.from(plain.export('binary'))));
  assert.ok(doc.glb().length > 1000);
});

test('the sample converts to a GLB with triangles', () => {
  const doc = Document.sample();
  const glb = doc.glb();
  assert.equal(Buffer.from(glb.subarray(0, 4)).toString('latin1'), 'glTF');
  assert.ok(JSON.parse(doc.stats_json()).triangles > 0);
});

test('a truncated file is a coded error with its place, not a WebAssembly trap', () => {
  // `thrown` parses the error's JSON message: a trap (RuntimeError) would fail here.
  const err = thrown(() => Document.open('cut.cob', molecule.subarray(0, 5000)));
  assert.equal(typeof err.code, 'string');
  assert.equal(err.file, 'cut.cob');
  assert.match(err.message, /cut\.cob/);
});
