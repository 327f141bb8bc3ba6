// Textures and folders: images dropped with a model are its textures; a folder is walked
// completely, however many batches the browser hands its entries out in.
import { infoOf, TEXTURES } from './support/codec';
import { chunkRows, dropFiles, expect, fromCorpus, hideGrid, openViewer, settled, test, viewPixels } from './support/fixtures';

test('the dwarf dropped with its textures looks different from the dwarf alone', async ({ page }) => {
  await openViewer(page, '?autoplay=0');
  await hideGrid(page);
  await dropFiles(page, fromCorpus('dwarf.cob'));
  await settled(page);
  const plain = await viewPixels(page);
  await expect(page.locator('#warnings')).toContainText(/dwarf\.jpg|texture/i);

  await dropFiles(page, fromCorpus('dwarf.cob', ...TEXTURES));
  await settled(page);
  const textured = await viewPixels(page);
  expect(plain.covered).toBeGreaterThan(0.005);
  expect(textured.covered).toBeGreaterThan(0.005);
  const distance = Math.hypot(...plain.mean.map((v, i) => v - textured.mean[i]!));
  expect(distance, `mean colour ${plain.mean.map(Math.round)} vs ${textured.mean.map(Math.round)}`).toBeGreaterThan(12);
});

test('a dropped folder is read to the end, batch after batch, including subfolders', async ({ page }) => {
  await openViewer(page);
  const files = fromCorpus('molecule.cob', 'spider_6_6.cob', 'textures/dwarf.jpg');
  const payload = files.map((f) => ({ name: f.name, data: Buffer.from(f.bytes).toString('base64') }));
  // Chromium's real entries cannot be made by a script: stand-ins with the same interface, whose
  // directory reader hands out two entries per readEntries call.
  const calls = await page.evaluateHandle((list) => {
    const made = new Map<string, File>();
    for (const { name, data } of list) {
      const binary = atob(data);
      const bytes = new Uint8Array(binary.length);
      for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
      made.set(name, new File([bytes], name));
    }
    const counter = { readEntries: 0 };
    const fileEntry = (file: File) => ({ isFile: true, isDirectory: false, name: file.name, file: (ok: (f: File) => void) => setTimeout(() => ok(file)) });
    const dirEntry = (name: string, children: unknown[]) => ({
      isFile: false, isDirectory: true, name,
      createReader: () => {
        let at = 0;
        return {
          readEntries: (ok: (batch: unknown[]) => void) => {
            counter.readEntries++;
            const batch = children.slice(at, at + 2);
            at += batch.length;
            setTimeout(() => ok(batch));
          },
        };
      },
    });
    const notes = new File(['not a model'], 'notes.txt');
    const root = dirEntry('models', [
      fileEntry(made.get('molecule.cob')!),
      fileEntry(notes),
      dirEntry('textures', [fileEntry(made.get('dwarf.jpg')!)]),
      fileEntry(made.get('spider_6_6.cob')!),
      fileEntry(new File(['x'], 'readme.md')),
    ]);
    DataTransferItem.prototype.webkitGetAsEntry = function () {
      return root as unknown as FileSystemEntry;
    };
    const dt = new DataTransfer();
    dt.items.add(new File([''], 'models'));
    (window as unknown as { __drop: DataTransfer }).__drop = dt;
    return counter;
  }, payload);
  const dataTransfer = await page.evaluateHandle(() => (window as unknown as { __drop: DataTransfer }).__drop);
  await page.dispatchEvent('[data-testid=drop-zone]', 'drop', { dataTransfer });
  await settled(page);
  const molecule = fromCorpus('molecule.cob')[0]!;
  expect(await chunkRows(page)).toBe(infoOf(molecule.name, molecule.bytes).chunks.length);
  await expect(page.locator('#model-list option')).toHaveText(['sample.cob', 'molecule.cob', 'spider_6_6.cob']);
  // 5 entries in batches of 2 at the top (3 full calls + the empty one), 1 + empty in the subfolder.
  expect(await calls.evaluate((c) => c.readEntries)).toBe(6);
});

test('images dropped alone become textures of the model on screen', async ({ page }) => {
  await openViewer(page, '?autoplay=0');
  await hideGrid(page);
  await dropFiles(page, fromCorpus('dwarf.cob'));
  await settled(page);
  const plain = await viewPixels(page);
  await dropFiles(page, fromCorpus(...TEXTURES));
  await settled(page);
  const textured = await viewPixels(page);
  const distance = Math.hypot(...plain.mean.map((v, i) => v - textured.mean[i]!));
  expect(distance).toBeGreaterThan(12);
  await expect(page.locator('#model-list option')).toHaveCount(2);
});

/** An uncompressed 32-bit TGA, 8 × 8: a green disc, and outside it `outside` as alpha. */
function discTga(outside: number): Uint8Array {
  const out = new Uint8Array(18 + 8 * 8 * 4);
  out[2] = 2;
  out[12] = 8;
  out[14] = 8;
  out[16] = 32;
  out[17] = 8;
  for (let y = 0; y < 8; y++) {
    for (let x = 0; x < 8; x++) {
      const inside = (x - 3.5) ** 2 + (y - 3.5) ** 2 < 9;
      out.set([40, 170, 30, inside ? 255 : outside], 18 + (y * 8 + x) * 4);
    }
  }
  return out;
}

test("a leaf texture's clear background is cut out of the surface on screen", async ({ page }) => {
  // A quad (both windings) textured with a TGA opaque inside a disc: with the disc's background
  // clear, the surface shows the disc alone (alphaMode MASK); with it opaque, the whole square.
  const obj = 'mtllib leaf.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl leaf\nf 1/1 2/2 3/3 4/4\nf 4/4 3/3 2/2 1/1\n';
  const files = (alpha: number) => [
    { name: 'leaf.obj', bytes: new TextEncoder().encode(obj) },
    { name: 'leaf.mtl', bytes: new TextEncoder().encode('newmtl leaf\nKd 1 1 1\nmap_Kd leaf.tga\n') },
    { name: 'leaf.tga', bytes: discTga(alpha) },
  ];
  await openViewer(page, '?autoplay=0');
  await hideGrid(page);
  await dropFiles(page, files(255));
  await settled(page);
  const square = await viewPixels(page);
  await dropFiles(page, files(0));
  await settled(page);
  const disc = await viewPixels(page);
  expect(square.covered).toBeGreaterThan(0.01);
  // The disc covers 28 of the 64 texels (0.44); filtering blurs its edge a little.
  const ratio = disc.covered / square.covered;
  expect(ratio, `disc ${disc.covered}, square ${square.covered}`).toBeGreaterThan(0.25);
  expect(ratio, `disc ${disc.covered}, square ${square.covered}`).toBeLessThan(0.7);
});
