// Every GLB and .gltf the WASM build makes passes the Khronos validator with no errors or warnings.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { validate as validateOnce } from './validator.mjs';
import { corpusFiles, label, open, textures, Document } from './wasm.mjs';
import { import_to_cob } from '../web/src/wasm/pkg/cobweb_wasm.js';

async function validate(bytes, name) {
  const report = await validateOnce(bytes, name);
  assert.equal(report.issues.numErrors, 0);
  assert.equal(report.issues.numWarnings, 0);
  return report;
}

const cases = [...corpusFiles().map((p) => [label(p), () => open(p)]), ['sample', () => Document.sample()]];

for (const [name, make] of cases) {
  test(`${name} converts to a valid GLB and a valid .gltf`, async () => {
    const doc = make();
    const report = await validate(doc.glb(), `${name}.glb`);
    assert.ok(report.info.totalTriangleCount > 0 || report.info.drawCallCount >= 0);
    const stats = JSON.parse(doc.stats_json());
    assert.ok(stats.triangles > 0, 'has triangles');
    await validate(doc.gltf(), `${name}.gltf`);
  });
}

test('the dwarf with its textures beside it embeds them; without them it warns', async () => {
  const dwarf = corpusFiles().find((p) => label(p) === 'assimp/dwarf.cob');
  const bare = open(dwarf);
  const plain = bare.glb();
  const warnings = JSON.parse(bare.last_warnings_json());
  assert.ok(warnings.some((w) => /dwarf\.jpg/i.test(w.message)), 'missing texture named');

  const textured = open(dwarf);
  for (const f of readdirSync(textures)) textured.add_texture(f, readFileSync(join(textures, f)));
  const glb = textured.glb();
  const report = await validate(glb, 'dwarf-textured.glb');
  assert.ok(report.info.resources.some((r) => r.pointer.startsWith('/images/')), 'images embedded');
  assert.ok(glb.length > plain.length + 80000, 'texture bytes are in the GLB');
});

/** An uncompressed 32-bit TGA, w × h, of `pixel(x, y)` = [r, g, b, a] (rows bottom up). */
function tga(w, h, pixel) {
  const out = Buffer.alloc(18 + w * h * 4);
  out[2] = 2;
  out.writeUInt16LE(w, 12);
  out.writeUInt16LE(h, 14);
  out[16] = 32;
  out[17] = 8;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const [r, g, b, a] = pixel(x, y);
      out.set([b, g, r, a], 18 + (y * w + x) * 4);
    }
  }
  return out;
}

test("a leaf texture's alpha cuts the surface out in a valid GLB (alphaMode MASK)", async () => {
  // A quad textured with a TGA that is opaque inside a disc and clear outside, the way game
  // foliage is made; through the WASM build's OBJ import into a .cob, then out to GLB.
  const leaf = tga(8, 8, (x, y) => [30, 160, 40, (x - 3.5) ** 2 + (y - 3.5) ** 2 < 9 ? 255 : 0]);
  const obj = 'mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl leaf\nf 1/1 2/2 3/3 4/4\n';
  const mtl = 'newmtl leaf\nKd 1 1 1\nmap_Kd leaf.tga\n';
  const made = import_to_cob('a.obj', new TextEncoder().encode(obj), ['a.mtl', 'leaf.tga'], [new TextEncoder().encode(mtl), leaf], 'ascii');
  const doc = Document.open('a.cob', made.files[0].bytes);
  for (const f of made.files.slice(1)) doc.add_texture(f.name, f.bytes);
  const glb = doc.glb();
  await validate(glb, 'leaf.glb');
  const json = JSON.parse(Buffer.from(glb).toString('utf8', 20, 20 + Buffer.from(glb).readUInt32LE(12)));
  assert.equal(json.materials.length, 1);
  assert.equal(json.materials[0].alphaMode, 'MASK');
  assert.equal(json.materials[0].alphaCutoff, 0.5);
  assert.ok(json.materials[0].pbrMetallicRoughness.baseColorTexture, 'textured');
  doc.free();
});

test('write_glb hands over the same bytes as glb(), in pieces, for every corpus file and the sample', () => {
  // The Node benchmark writes its GLB through write_glb: what it writes must be what the viewer
  // gets from glb(). The dwarf also carries its textures, so image pieces are in the stream.
  for (const [name, make] of cases) {
    const doc = make();
    if (name === 'assimp/dwarf.cob') for (const f of readdirSync(textures)) doc.add_texture(f, readFileSync(join(textures, f)));
    const whole = doc.glb();
    const warned = doc.last_warnings_json();
    const pieces = [];
    doc.write_glb((piece) => pieces.push(piece.slice()));
    assert.ok(pieces.length >= 2, `${name}: the header and JSON come apart from the buffer`);
    assert.deepEqual(Buffer.concat(pieces), Buffer.from(whole), name);
    assert.equal(doc.last_warnings_json(), warned, `${name}: the same warnings`);
  }
});

test('an exception thrown by the write_glb callback stops it and is thrown on unchanged', () => {
  const doc = Document.sample();
  const full = new Error('ENOSPC: no space left on device');
  let calls = 0;
  assert.throws(() => doc.write_glb(() => { calls += 1; throw full; }), (e) => e === full);
  assert.equal(calls, 1, 'no piece after the one that threw');
  // The document still works after it.
  assert.ok(doc.glb().length > 0);
});
