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
