// OBJ (zipped with its .mtl and textures) and STL downloads, made on the first click; a dropped
// GLB becomes a trueSpace file that the viewer opens and offers, with its textures, as a zip.
import { readFileSync } from 'node:fs';
import { unzipSync } from 'fflate';
import type { Page } from '@playwright/test';
import { exportOf, glbWith, importOf, infoOf, objOf } from './support/codec';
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
