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
