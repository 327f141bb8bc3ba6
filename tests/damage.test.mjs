// Damage inside the real binary dwarf, through the WASM build as the viewer reads it: each copy
// opens, says what it assumed with the chunk and byte, converts to valid glTF, and exports back
// byte for byte. The copies are made here from ../shared/corpus (what each exercises is said).
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { corpusFiles, label, Document } from './wasm.mjs';
import { validate } from './validator.mjs';

const dwarf = () => new Uint8Array(readFileSync(corpusFiles().find((x) => label(x) === 'assimp/dwarf.cob')));
const clean = Document.open('dwarf.cob', dwarf());
const cleanTriangles = JSON.parse((clean.glb(), clean.stats_json())).triangles;

/** Where the dwarf's mesh keeps its counts and lists (binary PolH: name, axes, transform, lists). */
function meshLayout(bytes) {
  const mesh = JSON.parse(clean.info_json()).chunks.find((c) => c.type === 'PolH').offset;
  const v = new DataView(bytes.buffer, bytes.byteOffset);
  const nameLen = v.getUint16(mesh + 22, true);
  const vertexCount = mesh + 20 + 4 + nameLen + 96;
  const uvCount = vertexCount + 4 + v.getUint32(vertexCount, true) * 12;
  const faceCount = uvCount + 4 + v.getUint32(uvCount, true) * 8;
  return { mesh, vertexCount, faceCount, firstFace: faceCount + 4 };
}

async function opensAndConverts(name, bytes) {
  const doc = Document.open(name, bytes);
  const info = JSON.parse(doc.info_json());
  const glb = doc.glb();
  await validate(glb, `${name}.glb`);
  assert.deepEqual(Buffer.from(doc.export('binary')), Buffer.from(bytes), 'exported back byte for byte');
  return { info, triangles: JSON.parse(doc.stats_json()).triangles };
}

test('a vertex count a flipped bit made impossible: the lists are found by their content', async () => {
  // The count's top bit, as bit rot leaves it: 1,485 vertices read as 2,147,485,133. The face
  // list is found where its count of faces reads to the tail, and the vertices fill the rest.
  const bytes = dwarf();
  const { vertexCount } = meshLayout(bytes);
  bytes[vertexCount + 3] ^= 0x80;
  const { info, triangles } = await opensAndConverts('dwarf.bitrot.cob', bytes);
  const said = info.warnings.find((w) => w.code === 'damaged-faces');
  assert.ok(said, JSON.stringify(info.warnings.slice(0, 3)));
  assert.equal(said.type, 'PolH');
  assert.match(said.message, /2147485133/);
  assert.match(said.message, /found by their content/);
  assert.equal(triangles, cleanTriangles, 'every face');
});

test('a key count a flipped bit made impossible keeps that channel as it is, and the rest opens', async () => {
  // The first channel's key count with its top bit set: 32,791 keys in a chunk of 23.
  const bytes = dwarf();
  const chan = JSON.parse(clean.info_json()).chunks.find((c) => c.type === 'Chan').offset;
  const v = new DataView(bytes.buffer, bytes.byteOffset);
  const typeAt = chan + 22 + v.getUint16(chan + 20, true);
  const typeLen = v.getUint16(typeAt, true);
  const vertex = new TextDecoder().decode(bytes.subarray(typeAt + 2, typeAt + 2 + typeLen)) === 'Vertex' ? 4 : 0;
  const countAt = typeAt + 2 + typeLen + vertex + 2;
  bytes[countAt + 1] ^= 0x80;
  const { info, triangles } = await opensAndConverts('dwarf.bitrot.cob', bytes);
  const said = info.warnings.find((w) => w.code === 'impossible-count');
  assert.ok(said, JSON.stringify(info.warnings.slice(0, 3)));
  assert.equal(said.type, 'Chan');
  assert.equal(said.offset, countAt + 2, 'the place of the list the count cannot be');
  assert.equal(info.chunks.length, JSON.parse(clean.info_json()).chunks.length, 'every chunk is listed');
  assert.equal(triangles, cleanTriangles);
});

test('a zeroed run inside the face list keeps the faces on both sides of it', async () => {
  // 20 bytes zeroed a thousand bytes into the faces, as a bad sector or a bad copy leaves them.
  const bytes = dwarf();
  const { firstFace } = meshLayout(bytes);
  bytes.fill(0, firstFace + 1000, firstFace + 1020);
  const { info, triangles } = await opensAndConverts('dwarf.zeroed.cob', bytes);
  const said = info.warnings.find((w) => w.code === 'damaged-faces');
  assert.ok(said, JSON.stringify(info.warnings.slice(0, 3)));
  assert.equal(said.type, 'PolH');
  assert.ok(triangles >= cleanTriangles * 0.99 && triangles <= cleanTriangles, `${triangles} of ${cleanTriangles} triangles`);
});

test('a mesh and materials of a later version than we know read as the last one we know', async () => {
  // Every PolH and Mat1 made V0.09 with 12 bytes after its fields, as a later trueSpace might.
  const src = dwarf();
  const parts = [src.subarray(0, 32)];
  let changed = 0;
  for (let at = 32; at + 20 <= src.length;) {
    const v = new DataView(src.buffer, src.byteOffset + at);
    const size = v.getUint32(16, true);
    const chunk = src.slice(at, at + 20 + size);
    const type = new TextDecoder().decode(chunk.subarray(0, 4));
    if (type === 'PolH' || type === 'Mat1') {
      const grown = new Uint8Array(chunk.length + 12).fill(0x5a);
      grown.set(chunk);
      const g = new DataView(grown.buffer);
      g.setUint16(6, 9, true);
      g.setUint32(16, size + 12, true);
      parts.push(grown);
      changed += 1;
    } else {
      parts.push(chunk);
    }
    at += 20 + size;
  }
  const bytes = new Uint8Array(Buffer.concat(parts));
  const { info, triangles } = await opensAndConverts('dwarf.later.cob', bytes);
  assert.equal(info.warnings.filter((w) => w.code === 'unknown-version').length, changed, JSON.stringify(info.warnings.slice(0, 3)));
  assert.equal(triangles, cleanTriangles);
});
