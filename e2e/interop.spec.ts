// OBJ (zipped with its .mtl and textures) and STL downloads, made on the first click; a dropped
// GLB becomes a trueSpace file that the viewer opens and offers, with its textures, as a zip.
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { unzipSync } from 'fflate';
import type { Page } from '@playwright/test';
import { exportOf, glbWith, importOf, infoOf, objOf } from './support/codec';
import { leafModel } from './support/leaf';
import { dropFiles, expect, fromCorpus, openViewer, settled, test } from './support/fixtures';

async function download(page: Page, testid: string): Promise<{ name: string; bytes: Uint8Array }> {
  const link = page.locator(`[data-testid=${testid}]`);
  await expect(link).toHaveAttribute('aria-disabled', 'false');
  const [file] = await Promise.all([page.waitForEvent('download'), link.click()]);
  const path = await file.path();
  return { name: file.suggestedFilename(), bytes: new Uint8Array(readFileSync(path)) };
}

const same = (a: Uint8Array, b: Uint8Array) => a.length === b.length && Buffer.from(a).equals(Buffer.from(b));

test('the dwarf with its textures downloads as an OBJ zip (.obj, .mtl, textures) and an STL', async ({ page }) => {
  await openViewer(page);
  const files = fromCorpus('dwarf.cob', 'textures/dwarf.jpg', 'textures/axe.jpg');
  await dropFiles(page, files);
  await settled(page);
  const obj = await download(page, 'download-obj');
  expect(obj.name).toBe('dwarf_obj.zip');
  const entries = unzipSync(obj.bytes);
  const want = objOf('dwarf.cob', files[0]!.bytes, 'dwarf', files.slice(1));
  expect(Object.keys(entries).sort()).toEqual(want.map((f) => f.name).sort());
  for (const f of want) expect(same(entries[f.name]!, f.bytes), `${f.name} is the codec's bytes`).toBe(true);
  expect(Object.keys(entries)).toEqual(expect.arrayContaining(['dwarf.obj', 'dwarf.mtl', 'dwarf.jpg', 'axe.jpg']));

  const stl = await download(page, 'download-stl');
  expect(stl.name).toBe('dwarf.stl');
  expect(same(stl.bytes, exportOf('dwarf.cob', files[0]!.bytes, 'stl')), 'STL is the codec\'s bytes').toBe(true);
});

test('a dropped GLB is converted into a .cob, shown, and offered with its textures as a zip', async ({ page }) => {
  await openViewer(page);
  const [dwarf, ...images] = fromCorpus('dwarf.cob', 'textures/dwarf.jpg', 'textures/axe.jpg');
  // A GLB with embedded textures, as another tool would hand it over.
  const glb = glbWith('dwarf.cob', dwarf!.bytes, images);
  await dropFiles(page, [{ name: 'hero.glb', bytes: glb }]);
  await settled(page);
  const expected = importOf('hero.glb', glb, 'binary');
  const rows = infoOf('hero.cob', expected[0]!.bytes).chunks.length;
  await expect(page.locator('[data-testid=chunk]')).toHaveCount(rows);
  const zip = await download(page, 'download-imported');
  expect(zip.name).toBe('hero.zip');
  const entries = unzipSync(zip.bytes);
  expect(Object.keys(entries).sort()).toEqual(expected.map((f) => f.name).sort());
  expect(same(entries['hero.cob']!, expected[0]!.bytes), 'the .cob is the codec\'s bytes').toBe(true);
  expect(Object.keys(entries)).toEqual(expect.arrayContaining(['dwarf.jpg', 'axe.jpg']));
});

/** Renders an OBJ with three.js's own OBJLoader and MTLLoader in a page of its own (`files`
 *  served beside it), head on, the clear colour black; the pixels at the middle and a corner. */
async function renderedByThreeLoaders(page: Page, files: Record<string, Uint8Array>, obj: string): Promise<{ middle: number[]; corner: number[]; warnings: string[] }> {
  const three = resolve(dirname(fileURLToPath(import.meta.url)), '..', 'node_modules', 'three');
  const html = `<!doctype html><script type="importmap">{"imports":{"three":"/three/build/three.module.js","three/addons/":"/three/examples/jsm/"}}</script>
<script type="module">
import * as THREE from 'three';
import { MTLLoader } from 'three/addons/loaders/MTLLoader.js';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
const warnings = [];
const manager = new THREE.LoadingManager();
manager.onError = (url) => warnings.push('could not load ' + url);
let progress = [0, 1];
manager.onProgress = (_url, loaded, total) => { progress = [loaded, total]; };
const materials = await new MTLLoader(manager).setPath('/model/').loadAsync(${JSON.stringify(obj.replace(/\.obj$/, '.mtl'))});
materials.preload();
const object = await new OBJLoader(manager).setMaterials(materials).setPath('/model/').loadAsync(${JSON.stringify(obj)});
// The textures preload() started, each ended (loaded or failed).
while (progress[0] < progress[1]) await new Promise((done) => setTimeout(done, 20));
const box = new THREE.Box3().setFromObject(object);
const size = box.getSize(new THREE.Vector3()), centre = box.getCenter(new THREE.Vector3());
// Looking along the box's thinnest side: the quad fills the view head on.
const axis = ['x', 'y', 'z'].reduce((a, b) => (size[a] <= size[b] ? a : b));
const half = Math.max(...['x', 'y', 'z'].filter((k) => k !== axis).map((k) => size[k])) / 2;
const camera = new THREE.OrthographicCamera(-half, half, half, -half, 0.01, 100);
camera.position.copy(centre).setComponent('xyz'.indexOf(axis), centre[axis] + 10);
if (axis === 'y') camera.up.set(0, 0, -1);
camera.lookAt(centre);
const scene = new THREE.Scene();
scene.add(object, new THREE.AmbientLight(0xffffff, 3));
object.traverse((o) => { if (o.isMesh) [o.material].flat().forEach((m) => { m.side = THREE.DoubleSide; }); });
const renderer = new THREE.WebGLRenderer({ preserveDrawingBuffer: true });
renderer.setSize(64, 64);
renderer.setClearColor(0x000000, 1);
renderer.render(scene, camera);
const gl = renderer.getContext();
const at = (x, y) => { const p = new Uint8Array(4); gl.readPixels(x, y, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, p); return [...p]; };
window.rendered = { middle: at(32, 32), corner: at(2, 2), warnings };
</script>`;
  await page.route('http://obj.test/**', async (route) => {
    const path = new URL(route.request().url()).pathname;
    if (path === '/') return route.fulfill({ contentType: 'text/html', body: html });
    if (path.startsWith('/three/')) return route.fulfill({ contentType: 'text/javascript', body: readFileSync(join(three, path.slice('/three/'.length))) });
    const file = files[decodeURIComponent(path.slice('/model/'.length))];
    return file ? route.fulfill({ body: Buffer.from(file) }) : route.fulfill({ status: 404, body: 'not beside the .obj' });
  });
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto('http://obj.test/');
  await page.waitForFunction(() => 'rendered' in window, undefined, { timeout: 30_000 }).catch((thrown: Error) => {
    throw new Error(`three.js's loaders did not render: ${errors.join('; ') || thrown.message}`);
  });
  return page.evaluate(() => (window as unknown as { rendered: { middle: number[]; corner: number[]; warnings: string[] } }).rendered);
}

test("a cut-out TGA texture's OBJ zip renders textured in three.js's OBJ and MTL loaders, the cut-out clear", async ({ page }) => {
  // The hand-made leaf (support/leaf.ts), dropped with its TGA. Its OBJ zip must load in a
  // browser as it is: no browser decodes a TGA, so a map_Kd naming one leaves three.js's
  // material untextured.
  const { cob, tga } = leafModel();
  await openViewer(page);
  await dropFiles(page, [cob, tga]);
  await settled(page);
  const zip = unzipSync((await download(page, 'download-obj')).bytes);
  const stem = cob.name.replace(/\.cob$/, '');
  const mtl = new TextDecoder().decode(zip[`${stem}.mtl`]);
  expect(mtl).toMatch(/^map_Kd \S+\.png$/m);
  expect(mtl).toMatch(/^map_d \S+\.png$/m);
  const shown = await renderedByThreeLoaders(await page.context().newPage(), zip, `${stem}.obj`);
  expect(shown.warnings).toEqual([]);
  const [r, g, b] = shown.middle;
  expect(g!, `the disc is green in the middle: ${shown.middle}`).toBeGreaterThan(2 * Math.max(r!, b!) + 40);
  expect(shown.corner.slice(0, 3), 'the clear corner shows the black behind').toEqual([0, 0, 0]);
});
