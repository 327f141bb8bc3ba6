// Every GLB and .gltf the WASM build makes passes the Khronos validator with no errors or warnings.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { validate as validateOnce } from './validator.mjs';
import { corpusFiles, label, open, textures, Document } from './wasm.mjs';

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
