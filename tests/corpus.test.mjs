// The WASM build reads every real file, and both flavours of a model give the same chunk list.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { corpusFiles, damaged, label, open, thrown, Document } from './wasm.mjs';
import { validate } from './validator.mjs';

for (const path of corpusFiles()) {
  test(`info of ${label(path)} lists every chunk, END last`, () => {
    const doc = open(path);
    const info = JSON.parse(doc.info_json());
    assert.equal(info.file, label(path));
    assert.match(info.flavour, /^(ascii|binary)$/);
    assert.ok(info.chunks.length > 1);
    assert.equal(info.chunks.at(-1).type, 'END ');
    for (const c of info.chunks) {
      for (const key of ['type', 'version', 'id', 'parent', 'parent_index', 'offset', 'size']) assert.ok(key in c, key);
    }
    doc.free();
  });
}

const types = (path) => JSON.parse(open(path).info_json()).chunks.map((c) => c.type);

for (const [bin, ascii] of [
  ['assimp/molecule.cob', 'assimp/molecule_ascii.cob'],
  ['assimp/dwarf.cob', 'assimp/dwarf_ascii.cob'],
]) {
  test(`${bin} and ${ascii} give the same list of chunk types`, () => {
    const p = (f) => corpusFiles().find((x) => label(x) === f);
    assert.deepEqual(types(p(bin)), types(p(ascii)));
  });
}

test('the dwarf has its 1481 animation channels', () => {
  const dwarf = corpusFiles().find((x) => label(x) === 'assimp/dwarf.cob');
  assert.equal(types(dwarf).filter((t) => t === 'Chan').length, 1481);
});

test('the CRLF-damaged dwarf opens, its four shortened channels read as before the transfer, and converts', () => {
  const doc = Document.open('dwarf.broken.cob', readFileSync(damaged));
  const info = JSON.parse(doc.info_json());
  const stale = info.warnings.filter((w) => w.code === 'stale-size');
  assert.equal(stale.length, 4, JSON.stringify(info.warnings.slice(0, 4)));
  assert.match(stale[0].message, /CR LF into LF/);
  const restored = info.warnings.filter((w) => w.code === 'crlf');
  assert.equal(restored.length, 4, JSON.stringify(info.warnings.slice(0, 8)));
  assert.match(restored[0].message, /read as it was before \(a CR put back before the line feed at byte 332363\)/);
  assert.deepEqual(Buffer.from(doc.export('binary')), readFileSync(damaged), 'its bytes go back as they came');
  assert.equal(info.chunks.filter((c) => c.type === 'Chan').length, 1481);
  assert.ok(doc.glb().length > 100_000);
});

test('a truncated dwarf opens what comes before the cut, says where, and its GLB is valid glTF', async () => {
  // A download that stopped at byte 500,000, inside a channel.
  const dwarf = readFileSync(corpusFiles().find((x) => label(x) === 'assimp/dwarf.cob'));
  const cut = dwarf.subarray(0, 500_000);
  const doc = Document.open('dwarf.cut.cob', cut);
  const info = JSON.parse(doc.info_json());
  const said = info.warnings.find((w) => w.code === 'truncated');
  assert.ok(said, JSON.stringify(info.warnings.slice(0, 3)));
  assert.equal(said.offset, 499_643);
  assert.equal(said.type, 'Chan');
  assert.match(said.message, /the 708 chunks before it are read/);
  assert.equal(info.chunks.length, 708);
  const glb = doc.glb();
  assert.ok(JSON.parse(doc.stats_json()).triangles > 1000);
  await validate(glb, 'dwarf.cut.glb');
  // Nothing the user gave is lost: the binary export is the cut file, byte for byte.
  assert.deepEqual(Buffer.from(doc.export('binary')), Buffer.from(cut));
});

test('a dwarf cut inside its first chunk is refused with that chunk and its byte offset', () => {
  const dwarf = corpusFiles().find((x) => label(x) === 'assimp/dwarf.cob');
  const err = thrown(() => Document.open('dwarf.cut.cob', readFileSync(dwarf).subarray(0, 600)));
  assert.equal(err.file, 'dwarf.cut.cob');
  assert.equal(err.offset, 32);
  assert.match(err.message, /chunk BitM id 0 at byte 32: .*truncated/);
});

test('a binary file whose LF bytes a text-mode transfer made CR LF opens as it was, saying so', () => {
  // FTP's ASCII mode on the binary dwarf: every 0x0A byte became 0x0D 0x0A.
  const path = corpusFiles().find((x) => label(x) === 'assimp/dwarf.cob');
  const bytes = readFileSync(path);
  const lfs = bytes.filter((b) => b === 10).length;
  const damagedCopy = new Uint8Array(bytes.length + lfs);
  let k = 0;
  for (const b of bytes) {
    if (b === 10) damagedCopy[k++] = 13;
    damagedCopy[k++] = b;
  }
  const doc = Document.open('dwarf.ftp.cob', damagedCopy);
  const info = JSON.parse(doc.info_json());
  assert.equal(info.chunks.length, JSON.parse(Document.open('dwarf.cob', bytes).info_json()).chunks.length);
  assert.ok(info.warnings.some((w) => w.code === 'crlf' && w.message.includes('text-mode transfer')), JSON.stringify(info.warnings.slice(0, 3)));
  // The hex view's bytes are the repaired file's, where the spans point.
  assert.deepEqual([...doc.chunk_source(0).subarray(0, 4)], [...bytes.subarray(32, 36)]);
  assert.deepEqual([...doc.source()], [...bytes]);
});

test('a file that is not a Caligari file is refused with a code', () => {
  const err = thrown(() => Document.open('x.cob', new TextEncoder().encode('PK\u0003\u0004 not a model')));
  assert.equal(err.code, 'not-caligari');
});

test('the built-in sample opens and lists a group, three meshes and END', () => {
  const info = JSON.parse(Document.sample().info_json());
  const t = info.chunks.map((c) => c.type);
  assert.equal(t.filter((x) => x === 'PolH').length, 3);
  assert.equal(t[0], 'Grou');
  assert.equal(t.at(-1), 'END ');
});
