// Errors and safety: a damaged file gives a banner with the place and keeps the model on
// screen; a name made of HTML stays text; a crashed or hung worker is replaced.
import { DAMAGED, exportOf, infoOf, openError } from './support/codec';
import { chunkRows, dropFiles, expect, fromCorpus, hideGrid, openViewer, settled, test, viewPixels } from './support/fixtures';
import { readFileSync } from 'node:fs';
import { corpusFile } from './support/codec';

test('a dwarf cut inside its first chunk gives a banner with its byte offset and the previous model stays', async ({ page }) => {
  await openViewer(page);
  await hideGrid(page);
  const molecule = fromCorpus('molecule.cob')[0]!;
  await dropFiles(page, [molecule]);
  await settled(page);
  const rows = infoOf(molecule.name, molecule.bytes).chunks.length;
  expect(await chunkRows(page)).toBe(rows);
  const before = await viewPixels(page);

  // Cut inside its first chunk, the thumbnail: nothing before the cut to show. (A file cut
  // later opens what comes before the cut, and the CRLF-damaged dwarf of the corpus opens,
  // its damaged channels kept as they are.)
  const dwarf = fromCorpus('dwarf.cob')[0]!;
  const damaged = { name: 'dwarf.truncated.cob', bytes: dwarf.bytes.slice(0, 600) };
  expect(openError(DAMAGED.split('/').pop()!, fromCorpus(DAMAGED)[0]!.bytes), 'the CRLF-damaged dwarf opens').toBeNull();
  const expected = openError(damaged.name, damaged.bytes);
  expect(expected, 'the codec rejects the truncated file').not.toBeNull();
  await dropFiles(page, [damaged]);
  await settled(page, 'error');
  const banner = page.locator('[data-testid=error]');
  await expect(banner).toBeVisible();
  await expect(banner).toContainText(damaged.name);
  await expect(banner).toContainText(String(expected!.offset));
  expect(await chunkRows(page)).toBe(rows);
  const after = await viewPixels(page);
  expect(after.covered).toBeGreaterThan(0.005);
  expect(Math.abs(after.covered - before.covered)).toBeLessThan(0.01);
  await expect(page.locator('[data-testid=download-glb]')).toHaveAttribute('download', 'molecule.glb');

  // And the next good file opens.
  await dropFiles(page, fromCorpus('spider_6_6.cob'));
  await settled(page);
  await expect(banner).toBeHidden();
});

test('a dwarf whose download stopped shows what came before the cut and says where it was cut', async ({ page }) => {
  await openViewer(page);
  await hideGrid(page);
  const dwarf = fromCorpus('dwarf.cob')[0]!;
  const cut = { name: 'dwarf.cut.cob', bytes: dwarf.bytes.slice(0, 500_000) };
  expect(openError(cut.name, cut.bytes), 'the codec opens the cut file').toBeNull();
  await dropFiles(page, [cut]);
  await settled(page);
  await expect(page.locator('[data-testid=error]')).toBeHidden();
  expect(await chunkRows(page)).toBe(infoOf(cut.name, cut.bytes).chunks.length);
  expect((await viewPixels(page)).covered, 'the dwarf is on screen').toBeGreaterThan(0.005);
  const said = page.locator('#warnings li[data-code=truncated]');
  await expect(said).toHaveCount(1);
  await expect(said).toContainText('499643');
  await expect(said).toContainText('708 chunks before it are read');
});

test('a dwarf with a zeroed run in its face list is on screen, and the damage is listed', async ({ page }) => {
  // 20 bytes zeroed a thousand bytes into the mesh's faces (a bad sector, a bad copy): the
  // faces on both sides of the run are read, and the warning names the mesh.
  await openViewer(page);
  await hideGrid(page);
  const dwarf = fromCorpus('dwarf.cob')[0]!;
  const bytes = dwarf.bytes.slice();
  const mesh = infoOf('dwarf.cob', dwarf.bytes).chunks.find((c) => c.type === 'PolH')!.offset;
  const v = new DataView(bytes.buffer, bytes.byteOffset);
  const vertexCount = mesh + 20 + 4 + v.getUint16(mesh + 22, true) + 96;
  const uvCount = vertexCount + 4 + v.getUint32(vertexCount, true) * 12;
  const firstFace = uvCount + 4 + v.getUint32(uvCount, true) * 8 + 4;
  bytes.fill(0, firstFace + 1000, firstFace + 1020);
  const zeroed = { name: 'dwarf.zeroed.cob', bytes };
  await dropFiles(page, [zeroed]);
  await settled(page);
  await expect(page.locator('[data-testid=error]')).toBeHidden();
  expect((await viewPixels(page)).covered, 'the dwarf is on screen').toBeGreaterThan(0.005);
  const said = page.locator('#warnings li[data-code=damaged-faces]');
  await expect(said).toHaveCount(1);
  await expect(said).toContainText('PolH');
});

test('an object named with HTML shows the name as text', async ({ page }) => {
  const evil = '<img src=x onerror=alert(1)>';
  // The molecule's group renamed by hand in the ASCII file, then written as binary by the codec.
  const ascii = readFileSync(corpusFile('molecule_ascii.cob'), 'latin1').replace('Name Nitrogen', `Name ${evil}`);
  const bytes = exportOf('evil_ascii.cob', new Uint8Array(Buffer.from(ascii, 'latin1')), 'binary');
  const info = infoOf('evil.cob', bytes);
  expect(info.chunks.some((c) => c.name === evil), 'the codec reads the name back').toBe(true);

  await openViewer(page);
  await dropFiles(page, [{ name: 'evil.cob', bytes }]);
  await settled(page);
  const row = page.locator('[data-testid=chunk] .name', { hasText: evil });
  await expect(row.first()).toHaveText(evil);
  // The only image on the page is the file's thumbnail: nothing came from the name.
  expect(await page.locator('img:not(#thumbnail)').count()).toBe(0);
  await row.first().click();
  await expect(page.locator('#details')).toContainText(evil);
  expect(await page.locator('img:not(#thumbnail)').count()).toBe(0);
});

test('a hung worker is stopped after its deadline and the next file works', async ({ page }) => {
  await openViewer(page, '?testhooks&timeout=4000');
  await dropFiles(page, [{ name: '__cobweb_test_hang__.cob', bytes: new Uint8Array(64) }]);
  await settled(page, 'error');
  await expect(page.locator('[data-testid=error]')).toHaveAttribute('data-code', 'worker-timeout');
  await expect(page.locator('[data-testid=error]')).toContainText('__cobweb_test_hang__.cob');
  const molecule = fromCorpus('molecule.cob')[0]!;
  await dropFiles(page, [molecule]);
  await settled(page);
  expect(await chunkRows(page)).toBe(infoOf(molecule.name, molecule.bytes).chunks.length);
});

test('a crashed worker becomes an error message and the next file works', async ({ page }) => {
  await openViewer(page, '?testhooks');
  await dropFiles(page, [{ name: '__cobweb_test_crash__.cob', bytes: new Uint8Array(64) }]);
  await settled(page, 'error');
  await expect(page.locator('[data-testid=error]')).toHaveAttribute('data-code', 'worker-crash');
  const spider = fromCorpus('spider_6_6.cob')[0]!;
  await dropFiles(page, [spider]);
  await settled(page);
  expect(await chunkRows(page)).toBe(infoOf(spider.name, spider.bytes).chunks.length);
});

test('a file that is not a trueSpace file names itself in the banner, under which the model before it keeps its notes', async ({ page }) => {
  await openViewer(page);
  // The dwarf without its textures: a note names them in the view's corner.
  await dropFiles(page, fromCorpus('dwarf.cob'));
  await settled(page);
  const missing = page.locator('[data-testid=missing-textures]');
  await expect(missing).toBeVisible();
  await dropFiles(page, [{ name: 'notes.cob', bytes: new TextEncoder().encode('just some text, not Caligari at all\n') }]);
  await settled(page, 'error');
  const banner = page.locator('[data-testid=error]');
  await expect(banner).toContainText('notes.cob');
  await expect(page.locator('[data-testid=chunk]').first()).toBeVisible();
  const [top, note] = [(await banner.boundingBox())!, (await missing.boundingBox())!];
  expect(note.y, 'the note is below the banner').toBeGreaterThanOrEqual(top.y + top.height);
});

test('a new drop cancels the running job: the new file shows and no error is left', async ({ page }) => {
  await openViewer(page, '?testhooks&timeout=60000');
  await dropFiles(page, [{ name: '__cobweb_test_hang__.cob', bytes: new Uint8Array(64) }]);
  await expect(page.locator('body')).toHaveAttribute('data-state', 'loading');
  const molecule = fromCorpus('molecule.cob')[0]!;
  await dropFiles(page, [molecule]);
  await settled(page);
  expect(await chunkRows(page)).toBe(infoOf(molecule.name, molecule.bytes).chunks.length);
  await expect(page.locator('[data-testid=error]')).toBeHidden();
});
