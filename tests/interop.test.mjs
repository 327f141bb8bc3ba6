// Interchange through the WASM build: OBJ and STL out of every corpus file, and a glTF written
// by another writer (three.js's GLTFExporter) into a .cob, whose GLB is then valid and shows the
// same bounds, triangle count and materials as the scene three.js exported.
import test from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { validate } from './validator.mjs';
import * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { MTLLoader } from 'three/examples/jsm/loaders/MTLLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { corpus, corpusFiles, label, open, textures, Document, thrown } from './wasm.mjs';
import { import_to_cob } from '../web/src/wasm/pkg/cobweb_wasm.js';

// GLTFExporter reads its Blobs with FileReader, which Node lacks: the two calls it makes.
globalThis.FileReader ??= class {
  readAsArrayBuffer(blob) {
    blob.arrayBuffer().then((b) => { this.result = b; this.onloadend?.(); });
  }
  readAsDataURL(blob) {
    blob.arrayBuffer().then((b) => {
      this.result = `data:${blob.type || 'application/octet-stream'};base64,${Buffer.from(b).toString('base64')}`;
      this.onloadend?.();
    });
  }
};

for (const path of corpusFiles()) {
  test(`${label(path)}: OBJ (with its .mtl) and STL come out of the WASM build`, () => {
    const doc = open(path);
    const files = doc.obj('model');
    assert.equal(files[0].name, 'model.obj');
    assert.equal(files[1].name, 'model.mtl');
    const obj = Buffer.from(files[0].bytes).toString('utf8');
    assert.match(obj, /^mtllib model\.mtl$/m);
    const faces = obj.split('\n').filter((l) => l.startsWith('f ')).length;
    assert.ok(faces > 0);
    const stl = doc.stl();
    const count = Buffer.from(stl).readUInt32LE(80);
    assert.equal(count, faces, 'STL and OBJ hold the same triangles');
    assert.equal(stl.length, 84 + 50 * count);
  });
}

test("a tiled texture's repeat and offset reach three.js through the OBJ and MTL the WASM build writes", () => {
  // The ASCII dwarf with its textures repeated 4 × 2 and shifted by half in V, as trueSpace's
  // shader panel writes them (each ShBx now two bytes over its Size, read with a warning).
  const text = readFileSync(join(corpus, 'assimp', 'dwarf_ascii.cob'), 'latin1')
    .replaceAll('S repeat: float 1\n', 'S repeat: float 4\n')
    .replaceAll('T repeat: float 1\n', 'T repeat: float 2\n')
    .replaceAll('T offset: float 0\n', 'T offset: float 0.5\n');
  const doc = Document.open('tiled.cob', Buffer.from(text, 'latin1'));
  for (const name of ['dwarf.jpg', 'axe.jpg']) doc.add_texture(name, readFileSync(join(textures, name)));
  const [obj, mtl] = doc.obj('tiled').map((f) => Buffer.from(f.bytes).toString('utf8'));
  const creator = new MTLLoader().parse(mtl, '');
  const maps = Object.values(creator.materialsInfo).map((m) => creator.getTextureParams(m.map_kd, {}));
  assert.deepEqual(maps.map((t) => t.url).sort(), ['axe.jpg', 'dwarf.jpg']);
  for (const t of maps) {
    assert.deepEqual([t.scale.x, t.scale.y, t.offset.x, t.offset.y], [4, 2, 0, 0.5]);
  }
  // And OBJLoader finds the UVs those placements apply to, under both materials.
  const meshes = new OBJLoader().parse(obj).children.filter((c) => c.isMesh);
  assert.deepEqual(meshes.flatMap((m) => [m.material].flat().map((x) => x.name)).sort(), Object.keys(creator.materialsInfo).sort());
  for (const m of meshes) assert.equal(m.geometry.attributes.uv.count, m.geometry.attributes.position.count);
  doc.free();
});

/** An 8 × 8 32-bit TGA: a green disc, its outside clear. */
function leafTga() {
  const out = new Uint8Array(18 + 8 * 8 * 4);
  Object.assign(out, { 2: 2, 12: 8, 14: 8, 16: 32, 17: 8 });
  for (let y = 0; y < 8; y++) {
    for (let x = 0; x < 8; x++) out.set([40, 170, 30, (x - 3.5) ** 2 + (y - 3.5) ** 2 < 9 ? 255 : 0], 18 + (y * 8 + x) * 4);
  }
  return out;
}

test("a leaf's clear background reaches three.js's MTLLoader as an alpha map: OBJ → .cob → OBJ through the WASM build", () => {
  // A quad whose TGA is clear outside a disc, as another tool would export it; into a .cob
  // (the texture's alpha kept as trueSpace's transparency), and out again as an OBJ.
  const obj = 'mtllib leaf.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl leaf\nf 1/1 2/2 3/3 4/4\n';
  const mtl = 'newmtl leaf\nKd 1 1 1\nmap_Kd leaf.tga\n';
  const imported = import_to_cob('leaf.obj', Buffer.from(obj), ['leaf.mtl', 'leaf.tga'], [Buffer.from(mtl), leafTga()], 'binary');
  const [cob, ...images] = imported.files;
  const doc = Document.open(cob.name, cob.bytes);
  for (const image of images) doc.add_texture(image.name, image.bytes);
  const out = doc.obj('leaf');
  doc.free();
  const files = Object.fromEntries(out.map((f) => [f.name, f.bytes]));
  const creator = new MTLLoader().parse(Buffer.from(files['leaf.mtl']).toString('utf8'), '');
  const [name] = Object.keys(creator.materialsInfo);
  const info = creator.materialsInfo[name];
  assert.ok(files[info.map_kd] && files[info.map_d], `both maps are beside the .obj: ${JSON.stringify(info)}`);
  // The material three.js makes of it (images handed over by name instead of fetched).
  const loaded = [];
  const manager = new THREE.LoadingManager();
  manager.addHandler(/\.(png|tga)$/, { load: (url) => { loaded.push(url); return new THREE.Texture(); }, setCrossOrigin() {}, setPath() {} });
  creator.setManager(manager);
  const material = creator.create(name);
  assert.ok(material.map && material.alphaMap, 'a colour map and an alpha map');
  assert.equal(material.transparent, true);
  assert.deepEqual(loaded.sort(), [info.map_d, info.map_kd].sort());
  // What the mask holds (grey and alpha both the leaf's alpha) is checked in rust/interop's tests.
});

/** Two meshes, three materials, a hierarchy with a translation, rotation and scale. */
function threeScene() {
  const scene = new THREE.Scene();
  const group = new THREE.Group();
  group.name = 'rig';
  group.position.set(1, 2, 3);
  group.rotation.set(0.3, 0.5, 0.1);
  scene.add(group);
  const box = new THREE.Mesh(new THREE.BoxGeometry(2, 1, 0.5), new THREE.MeshStandardMaterial({ color: 0xcc3311, roughness: 0.4 }));
  box.name = 'box';
  group.add(box);
  const sphereGeometry = new THREE.SphereGeometry(0.7, 16, 8);
  sphereGeometry.addGroup(0, 240, 0);
  sphereGeometry.addGroup(240, sphereGeometry.index.count - 240, 1);
  const sphere = new THREE.Mesh(sphereGeometry, [
    new THREE.MeshStandardMaterial({ color: 0x2266aa, metalness: 1, roughness: 0.2 }),
    new THREE.MeshStandardMaterial({ color: 0x55aa33, transparent: true, opacity: 0.5 }),
  ]);
  sphere.name = 'sphere';
  sphere.position.set(-2, 0, 0);
  sphere.scale.set(1, 2, 1);
  group.add(sphere);
  scene.updateMatrixWorld(true);
  return scene;
}

/** `assimp info FILE -r`: (vertices, faces) per mesh. assimp 5.2.5 comes with the set-up; a
 *  missing one fails the test. */
function assimpMeshes(bytes, name) {
  const dir = mkdtempSync(join(tmpdir(), 'cobweb-assimp-'));
  try {
    const path = join(dir, name);
    writeFileSync(path, bytes);
    const run = spawnSync('assimp', ['info', path, '-r'], { encoding: 'utf8' });
    assert.ok(!run.error, `assimp is not installed: run the set-up (node scripts/setup.mjs, or apt-get install -y --no-install-recommends assimp-utils): ${run.error}`);
    const out = run.stdout + run.stderr;
    assert.match(out, /Importing file \.\.\. +OK/, `assimp could not read ${name}:\n${out}`);
    const table = out.split('Meshes:  (name)')[1] ?? '';
    return [...table.matchAll(/\[(\d+) \/ \d+ \/ (\d+) \|/g)].map((m) => [Number(m[1]), Number(m[2])]);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

async function load(bytes) {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  const gltf = await new GLTFLoader().parseAsync(buffer, '');
  gltf.scene.updateMatrixWorld(true);
  return gltf.scene;
}

function summary(root) {
  let triangles = 0;
  const colours = [];
  root.traverse((o) => {
    if (!o.isMesh) return;
    const g = o.geometry;
    const whole = [{ start: 0, count: g.index ? g.index.count : g.attributes.position.count, materialIndex: 0 }];
    // Groups only mean materials when there is an array of them (BoxGeometry has six groups).
    const groups = Array.isArray(o.material) && g.groups.length ? g.groups : whole;
    const materials = Array.isArray(o.material) ? o.material : [o.material];
    for (const group of groups) {
      triangles += group.count / 3;
      const m = materials[group.materialIndex ?? 0];
      colours.push([m.color.r, m.color.g, m.color.b, m.opacity].map((c) => Math.round(c * 100) / 100).join(','));
    }
  });
  return { triangles, colours: colours.sort(), box: new THREE.Box3().setFromObject(root) };
}

test('a GLB written by three.js GLTFExporter → .cob → GLB is valid with the same bounds, triangles and materials', async () => {
  const scene = threeScene();
  const exported = await new GLTFExporter().parseAsync(scene, { binary: true });
  const glb = new Uint8Array(exported);
  await validate(glb, 'three.glb');
  for (const flavour of ['binary', 'ascii']) {
    const made = import_to_cob('three.glb', glb, [], [], flavour);
    assert.equal(made.files[0].name, 'three.cob');
    // assimp reads it with one mesh per primitive, and as many faces (a vertex per corner).
    const primitives = [];
    scene.traverse((o) => {
      if (!o.isMesh) return;
      const g = o.geometry;
      if (Array.isArray(o.material)) for (const group of g.groups) primitives.push(group.count / 3);
      else primitives.push(g.index.count / 3);
    });
    const meshes = assimpMeshes(made.files[0].bytes, `three-${flavour}.cob`);
    assert.deepEqual(meshes.map(([, f]) => f).sort((a, b) => a - b), primitives.sort((a, b) => a - b), `${flavour}: assimp's faces per mesh`);
    assert.deepEqual(meshes.map(([v]) => v), meshes.map(([, f]) => 3 * f), `${flavour}: assimp's vertices`);
    const doc = Document.open('three.cob', made.files[0].bytes);
    const again = doc.glb();
    await validate(again, `three-${flavour}.glb`);
    const before = summary(scene);
    const after = summary(await load(again));
    assert.equal(before.colours.length, 3, 'the box and the sphere\'s two materials');
    assert.ok(before.triangles > 200);
    assert.equal(after.triangles, before.triangles, `${flavour}: triangles`);
    assert.deepEqual(after.colours, before.colours, `${flavour}: material colours and opacity`);
    const size = before.box.getSize(new THREE.Vector3()).length();
    for (const key of ['min', 'max']) {
      assert.ok(after.box[key].distanceTo(before.box[key]) < 1e-4 * size, `${flavour}: bounds ${key} ${after.box[key].toArray()} vs ${before.box[key].toArray()}`);
    }
  }
});

test('a .gltf and its .bin dropped together convert; without the .bin the error names the buffer', async () => {
  const exported = await new GLTFExporter().parseAsync(threeScene(), { binary: false });
  // Move the embedded buffer out into a file, as most .gltf files keep it.
  const buffer = exported.buffers[0];
  const bin = Buffer.from(buffer.uri.split(',')[1], 'base64');
  buffer.uri = 'scene data.bin';
  const json = new TextEncoder().encode(JSON.stringify(exported));
  const made = import_to_cob('scene.gltf', json, ['scene data.bin'], [new Uint8Array(bin)], 'binary');
  assert.equal(made.files[0].name, 'scene.cob');
  const error = thrown(() => import_to_cob('scene.gltf', json, [], [], 'binary'));
  assert.equal(error.code, 'bad-input');
  assert.equal(error.place, 'buffers[0] (scene data.bin)');
  assert.match(error.message, /^scene\.gltf: buffers\[0\] \(scene data\.bin\): /);
});
