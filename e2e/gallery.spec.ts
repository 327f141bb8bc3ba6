// Archive mode: a drop of several models (or a .zip of a folder) is a gallery of cards, each read
// by the codec; a card opens in the viewer and back returns to the gallery as it was; "convert
// all" downloads one .zip whose entries are exactly what the codec writes for each file.
import { readFileSync } from 'node:fs';
import { unzipSync, zipSync } from 'fflate';
import validator from 'gltf-validator';
import type { Download, Page } from '@playwright/test';
import { TEXTURES, exportOf, importOf, infoOf, objOf, openError, withDocument } from './support/codec';
import { dropFiles, expect, fromCorpus, openViewer, settled, test, type DropFile } from './support/fixtures';
import { leafModel } from './support/leaf';

// spider_4_3_ascii.cob has no BitM chunk: its card shows our own render instead.
const NAMES = ['molecule.cob', 'molecule_ascii.cob', 'spider_4_3_ascii.cob', 'spider_6_6.cob', 'history/molecule_ascii.pre-5819.cob'];
/** Not a trueSpace file at all: its card must be an error naming why, and converting it fails. */
const BAD: DropFile = { name: 'notes.cob', bytes: new TextEncoder().encode('just some text, not Caligari at all\n') };

type CardState = 'ready' | 'warning' | 'error';

/** What the codec itself says of a file: an error, warnings (reading or converting), or neither. */
function expectedState(file: DropFile): CardState {
  if (openError(file.name, file.bytes)) return 'error';
  return withDocument(file.name, file.bytes, (doc) => {
    const read = (JSON.parse(doc.info_json()) as { warnings: unknown[] }).warnings.length;
    try {
      doc.glb();
    } catch {
      return 'error';
    }
    const converted = (JSON.parse(doc.last_warnings_json()) as unknown[]).length;
    return read + converted > 0 ? 'warning' : 'ready';
  });
}

function same(a: Uint8Array, b: Uint8Array): boolean {
  return a.length === b.length && Buffer.from(a).equals(Buffer.from(b));
}

async function allRead(page: Page, count: number): Promise<void> {
  await expect(page.locator('[data-testid=gallery] [data-testid=card]')).toHaveCount(count, { timeout: 60_000 });
  await expect(page.locator('[data-testid=gallery-count]')).toHaveAttribute('data-reading', 'false');
}

async function cardNames(page: Page): Promise<string[]> {
  return page.locator('[data-testid=card]').evaluateAll((cards) => cards.map((c) => (c as HTMLElement).dataset.name ?? ''));
}

function zipEntries(download: string): Record<string, Uint8Array> {
  return unzipSync(new Uint8Array(readFileSync(download)));
}

test('several dropped models become a gallery: a card per file with its picture, facts and state', async ({ page }) => {
  await openViewer(page);
  // How many cards there were each time the gallery changed.
  await page.evaluate(() => {
    const counts: number[] = [];
    (window as unknown as { cardCounts: number[] }).cardCounts = counts;
    const gallery = document.querySelector('[data-testid=gallery]')!;
    new MutationObserver(() => counts.push(gallery.querySelectorAll('[data-testid=card]').length))
      .observe(gallery, { childList: true, subtree: true });
  });
  const files = [...fromCorpus(...NAMES), BAD];
  await dropFiles(page, files);
  const gallery = page.locator('[data-testid=gallery]');
  await expect(gallery).toBeVisible();
  await allRead(page, files.length);
  // Cards come one by one as the files are read, not all at the end.
  const counts = await page.evaluate(() => (window as unknown as { cardCounts: number[] }).cardCounts);
  for (let n = 1; n <= files.length; n++) expect(counts, `a moment with ${n} cards`).toContain(n);
  // The viewer underneath opened the first model as before (the list of opened models too).
  await settled(page);
  await expect(page.locator('#model-list option')).toHaveCount(files.length + 1);

  const states = new Set<CardState>();
  for (const file of files) {
    const card = gallery.locator(`[data-testid=card][data-name="${file.name}"]`);
    const state = expectedState(file);
    states.add(state);
    await expect(card).toHaveAttribute('data-state', state);
    // Errors and warnings as the model's own lists say them: the sentence and its place, not
    // the file's name again (the card names it) with the chunk before the sentence.
    if (state === 'error') {
      const error = openError(file.name, file.bytes)!;
      await expect(card.locator('.card-error')).toContainText(error.text);
      await expect(card.locator('.card-error')).not.toContainText(file.name);
      continue;
    }
    for (const line of await card.locator('.card-warning:not(.more)').allTextContents()) expect(line, file.name).not.toContain(`${file.name}:`);
    const info = infoOf(file.name, file.bytes);
    await expect(card).toContainText(info.flavour === 'ascii' ? 'ASCII' : 'binary');
    await expect(card).toContainText(`${info.chunks.filter((c) => c.type === 'PolH').length} object`);
    // Drawn: trueSpace's BitM thumbnail, or for a file without one our own render.
    const picture = card.locator('img.card-picture');
    await expect(picture).toBeVisible();
    await expect.poll(() => picture.evaluate((img: HTMLImageElement) => img.complete && img.naturalWidth > 0)).toBe(true);
  }
  expect([...states].sort(), 'the drop has a card of every state').toEqual(['error', 'ready', 'warning']);
  // Our render is not a blank picture: it has pixels of more than one colour.
  const rendered = gallery.locator('[data-testid=card][data-name="spider_4_3_ascii.cob"] img.card-picture');
  const colours = await rendered.evaluate(async (img: HTMLImageElement) => {
    const canvas = new OffscreenCanvas(img.naturalWidth, img.naturalHeight);
    const context = canvas.getContext('2d')!;
    context.drawImage(img, 0, 0);
    const { data } = context.getImageData(0, 0, canvas.width, canvas.height);
    const seen = new Set<number>();
    for (let i = 0; i < data.length; i += 4) if (data[i + 3]! > 0) seen.add((data[i]! << 16) | (data[i + 1]! << 8) | data[i + 2]!);
    return seen.size;
  });
  expect(colours).toBeGreaterThan(8);
  // The converter's warning on it, the sentence with its place.
  await expect(gallery.locator('[data-testid=card][data-name="spider_4_3_ascii.cob"] .card-warning', { hasText: 'degenerate' }))
    .toHaveText('Mesh.1: 56 degenerate faces (zero area or fewer than 3 distinct points) skipped (chunk PolH #211536116, line 2, byte offset 32 (0x20))');
  // Drawn on the grey of trueSpace's own thumbnails, as the BitM cards beside it are.
  const corner = (name: string) => gallery.locator(`[data-testid=card][data-name="${name}"] img.card-picture`).evaluate((img: HTMLImageElement) => {
    const context = new OffscreenCanvas(img.naturalWidth, img.naturalHeight).getContext('2d')!;
    context.drawImage(img, 0, 0);
    return [...context.getImageData(0, 0, 1, 1).data];
  });
  expect(await corner('spider_6_6.cob'), 'a BitM thumbnail').toEqual([191, 191, 191, 255]);
  expect(await corner('spider_4_3_ascii.cob'), 'our render').toEqual([191, 191, 191, 255]);
});

test('the gallery filters by name and sorts by name, size and problems', async ({ page }) => {
  await openViewer(page);
  const files = [...fromCorpus(...NAMES), BAD];
  await dropFiles(page, files);
  await allRead(page, files.length);
  expect(await cardNames(page)).toEqual(files.map((f) => f.name).sort((a, b) => a.localeCompare(b)));

  await page.locator('[data-testid=gallery-filter]').fill('SPIDER');
  await expect.poll(() => cardNames(page)).toEqual(['spider_4_3_ascii.cob', 'spider_6_6.cob']);
  await expect(page.locator('[data-testid=gallery-count]')).toContainText('2 match the filter');
  await page.locator('[data-testid=gallery-filter]').fill('');
  await expect(page.locator('[data-testid=card]')).toHaveCount(files.length);

  await page.locator('[data-testid=gallery-sort]').selectOption('size');
  const bySize = [...files].sort((a, b) => b.bytes.length - a.bytes.length).map((f) => f.name);
  await expect.poll(() => cardNames(page)).toEqual(bySize);

  await page.locator('[data-testid=gallery-sort]').selectOption('state');
  await expect.poll(async () => (await cardNames(page))[0]).toBe(BAD.name);
});

test('cards read while the gallery is sorted by size or state come in their places', async ({ page }) => {
  // Each card read is put in its place among the sorted ones (a drop of thousands is not
  // sorted again per card): the order it ends in is the one a sort of all of them gives.
  await openViewer(page);
  await dropFiles(page, fromCorpus('molecule.cob', 'spider_6_6.cob'));
  await allRead(page, 2);
  await page.locator('[data-testid=gallery-sort]').selectOption('size');
  // The sort stays for the next drop: 30 files read in an order far from any sort's, with
  // equal sizes (copies) whose order comes from their paths.
  const corpus = [...fromCorpus(...NAMES), BAD];
  const files = Array.from({ length: 30 }, (_, i) => {
    const file = corpus[(i * 7) % corpus.length]!;
    return { name: `${String.fromCharCode(122 - i % 26)}${i}-${file.name.replace(/^.*\//, '')}`, bytes: file.bytes };
  });
  await dropFiles(page, files);
  await allRead(page, files.length);
  const bySize = [...files].sort((a, b) => b.bytes.length - a.bytes.length || a.name.localeCompare(b.name)).map((f) => f.name);
  expect(await cardNames(page)).toEqual(bySize);

  // By state, then sorted again from scratch by size: the same two orders.
  await page.locator('[data-testid=gallery-sort]').selectOption('state');
  const severity = { error: 0, warning: 1, ready: 2 } as const;
  const state = new Map(files.map((f) => [f.name, severity[expectedState(f)]]));
  const byState = [...files].sort((a, b) => state.get(a.name)! - state.get(b.name)! || a.name.localeCompare(b.name)).map((f) => f.name);
  await expect.poll(() => cardNames(page)).toEqual(byState);
  await page.locator('[data-testid=gallery-sort]').selectOption('size');
  await expect.poll(() => cardNames(page)).toEqual(bySize);

  // A drop read while sorted by state puts each card in that order as it comes.
  await page.locator('[data-testid=gallery-sort]').selectOption('state');
  const again = files.map((f) => ({ ...f, name: `again-${f.name}` }));
  await dropFiles(page, again);
  await allRead(page, again.length);
  const againByState = [...again].sort((a, b) => state.get(a.name.slice(6))! - state.get(b.name.slice(6))! || a.name.localeCompare(b.name)).map((f) => f.name);
  expect(await cardNames(page)).toEqual(againByState);
});

test('a card opens its model in the viewer and back returns to the gallery as it was', async ({ page }) => {
  await openViewer(page);
  const files = [...fromCorpus(...NAMES), BAD];
  await dropFiles(page, files);
  await allRead(page, files.length);
  await settled(page);
  await page.locator('[data-testid=gallery-filter]').fill('spider');
  await expect(page.locator('[data-testid=card]')).toHaveCount(2);

  const spider = files.find((f) => f.name === 'spider_6_6.cob')!;
  await page.locator('[data-testid=card][data-name="spider_6_6.cob"] .card-open').click();
  await expect(page.locator('[data-testid=gallery]')).toBeHidden();
  await expect(page.locator('[data-testid=sidebar-toggle]')).toContainText('spider_6_6.cob');
  await settled(page);
  await expect(page.locator('[data-testid=chunk]')).toHaveCount(infoOf(spider.name, spider.bytes).chunks.length);

  await page.locator('[data-testid=gallery-back]').click();
  await expect(page.locator('[data-testid=gallery]')).toBeVisible();
  await expect(page.locator('[data-testid=gallery-filter]')).toHaveValue('spider');
  await expect(page.locator('[data-testid=card]')).toHaveCount(2);
  await expect(page.locator('[data-testid=card][data-name="spider_6_6.cob"] .card-open')).toBeFocused();

  // The browser's own back does the same.
  await page.locator('[data-testid=gallery-filter]').fill('');
  await page.locator('[data-testid=card][data-name="spider_4_3_ascii.cob"] .card-open').click();
  await expect(page.locator('[data-testid=gallery]')).toBeHidden();
  await expect(page.locator('[data-testid=sidebar-toggle]')).toContainText('spider_4_3_ascii.cob');
  await page.goBack();
  await expect(page.locator('[data-testid=gallery]')).toBeVisible();

  // A single file dropped afterwards is today's viewer again, without a gallery.
  await dropFiles(page, fromCorpus('spider_6_6.cob'));
  await settled(page);
  await expect(page.locator('[data-testid=gallery]')).toBeHidden();
  await expect(page.locator('[data-testid=gallery-back]')).toBeHidden();
});

test('convert all to GLB: one zip of the codec\'s own GLB of each file, valid glTF, with the failure named', async ({ page }) => {
  await openViewer(page);
  const files = [...fromCorpus(...NAMES), BAD];
  await dropFiles(page, files);
  await allRead(page, files.length);
  // Every status line the job shows, as it shows them.
  await page.evaluate(() => {
    const seen: string[] = [];
    (window as unknown as { statusSeen: string[] }).statusSeen = seen;
    const status = document.querySelector('[data-testid=convert-status]')!;
    new MutationObserver(() => seen.push(status.textContent ?? '')).observe(status, { childList: true, characterData: true, subtree: true });
  });
  await page.locator('[data-testid=convert-format]').selectOption('glb');
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.locator('[data-testid=convert-all]').click()]);
  expect(download.suggestedFilename()).toBe('cobweb-glb.zip');
  const entries = zipEntries(await download.path());

  const good = files.filter((f) => f !== BAD);
  expect(Object.keys(entries).sort()).toEqual(good.map((f) => f.name.replace(/\.cob$/, '.glb')).sort());
  for (const file of good) {
    const glb = entries[file.name.replace(/\.cob$/, '.glb')]!;
    expect(same(glb, exportOf(file.name, file.bytes, 'glb')), `${file.name}: the zip's GLB is the codec's bytes`).toBe(true);
    const report = await validator.validateBytes(glb);
    expect(report.issues.numErrors, `${file.name}: ${JSON.stringify(report.issues.messages.slice(0, 5))}`).toBe(0);
  }
  await expect(page.locator('[data-testid=convert-status]')).toHaveText(`${good.length} of ${files.length} files converted; 1 failed:`);
  const failures = page.locator('[data-testid=convert-failures] li');
  await expect(failures).toHaveCount(1);
  await expect(failures).toContainText(openError(BAD.name, BAD.bytes)!.message);
  const seen = await page.evaluate(() => (window as unknown as { statusSeen: string[] }).statusSeen);
  for (let done = 1; done < files.length; done++) {
    expect(seen.some((line) => line.startsWith(`${done} / ${files.length} files, about `) && line.endsWith(' left')), `progress ${done} / ${files.length} in ${JSON.stringify(seen)}`).toBe(true);
  }
});

test('a dropped .zip of folders is a gallery; convert all keeps each file\'s path with the new extension', async ({ page }) => {
  await openViewer(page);
  const [molecule, spider, dwarfTexture] = fromCorpus('molecule_ascii.cob', 'spider_6_6.cob', 'textures/dwarf.jpg');
  const zip = zipSync({
    'cd/atoms/molecule_ascii.cob': molecule!.bytes,
    'cd/bugs/spider_6_6.cob': spider!.bytes,
    'cd/bugs/textures/dwarf.jpg': dwarfTexture!.bytes,
    'cd/readme.txt': new TextEncoder().encode('not a model'),
  });
  await dropFiles(page, [{ name: 'cd.zip', bytes: zip }]);
  await allRead(page, 2);
  await expect(page.locator('[data-testid=card][data-name="spider_6_6.cob"] .card-folder')).toHaveText('cd/bugs');

  await page.locator('[data-testid=convert-format]').selectOption('cob-ascii');
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.locator('[data-testid=convert-all]').click()]);
  expect(download.suggestedFilename()).toBe('cd-cob-ascii.zip');
  const entries = zipEntries(await download.path());
  // The trueSpace files name their textures: those go along, where they were.
  expect(Object.keys(entries).sort()).toEqual(['cd/atoms/molecule_ascii.cob', 'cd/bugs/spider_6_6.cob', 'cd/bugs/textures/dwarf.jpg']);
  expect(same(entries['cd/atoms/molecule_ascii.cob']!, exportOf(molecule!.name, molecule!.bytes, 'ascii'))).toBe(true);
  expect(same(entries['cd/bugs/spider_6_6.cob']!, exportOf(spider!.name, spider!.bytes, 'ascii'))).toBe(true);
  expect(same(entries['cd/bugs/textures/dwarf.jpg']!, dwarfTexture!.bytes)).toBe(true);
  await expect(page.locator('[data-testid=convert-status]')).toHaveText('2 of 2 files converted');
});

test('cancelling convert all stops the job: nothing is downloaded and the gallery still works', async ({ page }) => {
  await openViewer(page, '?testhooks');
  const downloads: Download[] = [];
  page.on('download', (d) => downloads.push(d));
  const [molecule, spider] = fromCorpus('molecule.cob', 'spider_6_6.cob');
  // A real model under the test hook's name: it reads like any file, and only converting it hangs.
  await dropFiles(page, [molecule!, spider!, { name: '__cobweb_test_convert_hang__.cob', bytes: molecule!.bytes }]);
  await allRead(page, 3);
  await page.locator('[data-testid=convert-all]').click();
  const cancel = page.locator('[data-testid=convert-cancel]');
  await expect(cancel).toBeVisible();
  await expect(page.locator('[data-testid=convert-progress]')).toBeVisible();
  await cancel.click();
  await expect(page.locator('[data-testid=convert-status]')).toHaveAttribute('data-status', 'cancelled');
  await expect(page.locator('[data-testid=convert-status]')).toContainText('nothing was downloaded');
  await expect(cancel).toBeHidden();
  await expect(page.locator('[data-testid=convert-all]')).toBeEnabled();
  // The hung worker was replaced: a card still opens.
  await page.locator('[data-testid=card][data-name="spider_6_6.cob"] .card-open').click();
  await settled(page);
  await expect(page.locator('[data-testid=chunk]')).toHaveCount(infoOf(spider!.name, spider!.bytes).chunks.length);
  expect(downloads).toHaveLength(0);
});

test('a .zip that cannot be read names itself in the banner', async ({ page }) => {
  await openViewer(page);
  // A zip's end record with nothing before it that it points to: a cut-off download.
  const bytes = new Uint8Array([0x50, 0x4b, 0x05, 0x06, 0, 0, 0, 0, 1, 0, 1, 0, 46, 0, 0, 0, 10, 0, 0, 0, 0, 0]);
  await dropFiles(page, [{ name: 'cut.zip', bytes }]);
  await settled(page, 'error');
  await expect(page.locator('[data-testid=error]')).toHaveAttribute('data-code', 'zip');
  await expect(page.locator('[data-testid=error]')).toContainText('cut.zip: not a readable .zip');
  await expect(page.locator('[data-testid=gallery]')).toBeHidden();
});

test('a .zip whose models would unpack to more than 2 GiB is refused by name before any is inflated', async ({ page }) => {
  await openViewer(page);
  // Three entries of 1 MB of noise, deflated, each then said to unpack to 1 GB (in the local
  // header, offset 22, and the central directory, offset 24): within what deflate can make of
  // 1 MB, so fflate takes them, but 3 GB in all.
  const noise = (seed: number) => {
    let x = seed;
    return Uint8Array.from({ length: 1_000_000 }, () => {
      x ^= x << 13;
      x ^= x >>> 17;
      x ^= x << 5;
      return x & 255;
    });
  };
  const bytes = zipSync({ 'a.cob': noise(1), 'b.cob': noise(2), 'c.cob': noise(3) }, { level: 1 });
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  for (let at = 0; at + 4 <= bytes.length; at++) {
    const signature = view.getUint32(at, true);
    if (signature === 0x04034b50) view.setUint32(at + 22, 1_000_000_000, true);
    if (signature === 0x02014b50) view.setUint32(at + 24, 1_000_000_000, true);
  }
  await dropFiles(page, [{ name: 'bomb.zip', bytes }]);
  await settled(page, 'error');
  await expect(page.locator('[data-testid=error]')).toHaveAttribute('data-code', 'zip');
  await expect(page.locator('[data-testid=error]')).toContainText('bomb.zip: its models and images would unpack to more than 2 GiB (at c.cob)');
  await expect(page.locator('[data-testid=gallery]')).toBeHidden();
});

test('convert all to GLB embeds each model\'s textures from the drop, as the codec does with them', async ({ page }) => {
  await openViewer(page);
  const [dwarf, molecule, ...textures] = fromCorpus('dwarf.cob', 'molecule.cob', ...TEXTURES);
  const inZip: Record<string, Uint8Array> = { 'cd/dwarf.cob': dwarf!.bytes, 'cd/molecule.cob': molecule!.bytes };
  for (const texture of textures) inZip[`cd/textures/${texture.name}`] = texture.bytes;
  await dropFiles(page, [{ name: 'cd.zip', bytes: zipSync(inZip) }]);
  await allRead(page, 2);
  // With its textures beside it, the dwarf's card has no missing-texture warning.
  const dwarfCard = page.locator('[data-testid=card][data-name="dwarf.cob"]');
  await expect(dwarfCard).toContainText('1,896 triangles');
  await expect(dwarfCard.locator('.card-warning', { hasText: 'was not found' })).toHaveCount(0);

  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.locator('[data-testid=convert-all]').click()]);
  const entries = zipEntries(await download.path());
  expect(Object.keys(entries).sort()).toEqual(['cd/dwarf.glb', 'cd/molecule.glb']);
  const expected = withDocument(dwarf!.name, dwarf!.bytes, (doc) => {
    doc.set_folder('cd');
    for (const texture of textures) doc.add_texture(`cd/textures/${texture.name}`, texture.bytes);
    return doc.glb();
  });
  const glb = entries['cd/dwarf.glb']!;
  expect(same(glb, expected), 'the dwarf\'s GLB is the codec\'s bytes with its textures').toBe(true);
  const json = JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + new DataView(glb.buffer, glb.byteOffset).getUint32(12, true)))) as { images?: { name?: string }[] };
  // Inside the GLB, named by their file names as `cobweb convert` names them (not by the path in the drop).
  expect((json.images ?? []).map((i) => i.name).sort()).toEqual(['axe.jpg', 'dwarf.jpg']);
  const report = await validator.validateBytes(glb);
  expect(report.issues.numErrors, JSON.stringify(report.issues.messages.slice(0, 5))).toBe(0);
});

test('convert all to STL and OBJ: each file as the codec writes it, an OBJ with its .mtl, a second of one name numbered', async ({ page }) => {
  await openViewer(page);
  // The spider dropped a second time as `Molecule.scn`: its STL and OBJ would take the name of
  // molecule.cob's (one name on Windows and macOS, where a zip is often unpacked), so they are
  // `Molecule~2.*`, numbered as the CLI's batch and every texture beside another are.
  const [molecule, spider] = fromCorpus('molecule.cob', 'spider_6_6.cob');
  const files = [molecule!, spider!, { name: 'Molecule.scn', bytes: spider!.bytes }];
  const out: Record<string, string> = { 'molecule.cob': 'molecule', 'spider_6_6.cob': 'spider_6_6', 'Molecule.scn': 'Molecule~2' };
  await dropFiles(page, files);
  await allRead(page, files.length);
  const format = page.locator('[data-testid=convert-format]');

  await format.selectOption('stl');
  const [stl] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.locator('[data-testid=convert-all]').click()]);
  const stls = zipEntries(await stl.path());
  expect(Object.keys(stls).sort()).toEqual(['Molecule~2.stl', 'molecule.stl', 'spider_6_6.stl']);
  for (const file of files) {
    expect(same(stls[`${out[file.name]}.stl`]!, exportOf(file.name, file.bytes, 'stl')), `${file.name}: the STL is the codec's bytes`).toBe(true);
  }

  await format.selectOption('obj');
  const [obj] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.locator('[data-testid=convert-all]').click()]);
  const objs = zipEntries(await obj.path());
  expect(Object.keys(objs).sort()).toEqual(['Molecule~2.mtl', 'Molecule~2.obj', 'molecule.mtl', 'molecule.obj', 'spider_6_6.mtl', 'spider_6_6.obj']);
  for (const file of files) {
    const stem = out[file.name]!;
    for (const made of objOf(file.name, file.bytes, stem, [])) {
      expect(same(objs[made.name]!, made.bytes), `${made.name} is the codec's bytes`).toBe(true);
    }
  }
});

test('convert all to OBJ puts each model\'s textures beside its .obj: found in the drop, a TGA as a PNG with its mask', async ({ page }) => {
  // The dwarf with its JPEGs in cd/textures, and the hand-made leaf (support/leaf.ts) with its
  // TGA cut-out beside it, in one zip.
  await openViewer(page);
  const [dwarf, ...textures] = fromCorpus('dwarf.cob', 'textures/dwarf.jpg', 'textures/axe.jpg');
  const { cob: leaf, tga } = leafModel();
  const inZip: Record<string, Uint8Array> = { 'cd/dwarf.cob': dwarf!.bytes, 'cd/leaf.cob': leaf.bytes, 'cd/leaf.tga': tga.bytes };
  for (const texture of textures) inZip[`cd/textures/${texture.name}`] = texture.bytes;
  await dropFiles(page, [{ name: 'cd.zip', bytes: zipSync(inZip) }]);
  await allRead(page, 2);
  await page.locator('[data-testid=convert-format]').selectOption('obj');
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.locator('[data-testid=convert-all]').click()]);
  const entries = zipEntries(await download.path());
  expect(Object.keys(entries).sort()).toEqual(['cd/axe.jpg', 'cd/dwarf.jpg', 'cd/dwarf.mtl', 'cd/dwarf.obj', 'cd/leaf.mtl', 'cd/leaf.obj', 'cd/leaf.png', 'cd/leaf_alpha.png']);
  // Each model's files are what the codec writes of it with the drop's textures.
  for (const [file, stem] of [[dwarf!, 'dwarf'], [leaf, 'leaf']] as const) {
    const made = withDocument(file.name, file.bytes, (doc) => {
      doc.set_folder('cd');
      for (const [path, bytes] of Object.entries(inZip)) if (!path.endsWith('.cob')) doc.add_texture(path, bytes);
      return doc.obj(stem) as { name: string; bytes: Uint8Array }[];
    });
    for (const f of made) expect(same(entries[`cd/${f.name}`]!, f.bytes), `${f.name} is the codec's bytes`).toBe(true);
  }
  const mtl = new TextDecoder().decode(entries['cd/leaf.mtl']);
  expect(mtl).toMatch(/^map_Kd leaf\.png$/m);
  expect(mtl).toMatch(/^map_d leaf_alpha\.png$/m);
});

test('convert all to OBJ gives two models of one folder whose textures share a name their own images', async ({ page }) => {
  // Two hand-made quads in cd/: b is the leaf (support/leaf.ts), naming leaf.tga, which its OBJ
  // gets as leaf.png; a names leaf.png, a grey PNG (the leaf's own mask, as the codec writes it)
  // dropped beside it. Both want leaf.png beside their .obj, with other pixels. c is a again:
  // its leaf.png, the same bytes as a's, is written once and named by both .mtl files.
  const { cob: b, tga } = leafModel();
  const grey = objOf('leaf.cob', b.bytes, 'leaf', [tga]).find((f) => f.name === 'leaf_alpha.png')!.bytes;
  const quad = 'mtllib q.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl q\nf 1/1 2/2 3/3 4/4\n';
  const [imported] = importOf('q.obj', new TextEncoder().encode(quad), 'ascii', [{ name: 'q.mtl', bytes: new TextEncoder().encode('newmtl q\nKd 1 1 1\nmap_Kd leaf.png\n') }, { name: 'leaf.png', bytes: grey }]);
  // The import names a PNG's BMP (leaf.bmp): renamed in place, the same length, so each chunk's
  // Size holds.
  const a = imported!.bytes.slice();
  const bmp = new TextEncoder().encode('leaf.bmp');
  for (let at = 0; at + bmp.length <= a.length; at++) {
    if (bmp.every((c, k) => a[at + k] === c)) a.set(new TextEncoder().encode('leaf.png'), at);
  }
  const inZip: Record<string, Uint8Array> = { 'cd/a.cob': a, 'cd/b.cob': b.bytes, 'cd/c.cob': a, 'cd/leaf.png': grey, 'cd/leaf.tga': tga.bytes };
  await openViewer(page);
  await dropFiles(page, [{ name: 'cd.zip', bytes: zipSync(inZip) }]);
  await allRead(page, 3);
  await page.locator('[data-testid=convert-format]').selectOption('obj');
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.locator('[data-testid=convert-all]').click()]);
  const entries = zipEntries(await download.path());
  expect(Object.keys(entries).sort()).toEqual(['cd/a.mtl', 'cd/a.obj', 'cd/b.mtl', 'cd/b.obj', 'cd/c.mtl', 'cd/c.obj', 'cd/leaf.png', 'cd/leaf_alpha.png', 'cd/leaf~2.png']);
  for (const [stem, bytes] of [['a', a], ['b', b.bytes], ['c', a]] as const) {
    // The image the model's own OBJ download would carry, and the one its .mtl names in the zip.
    const alone = withDocument(`${stem}.cob`, bytes, (doc) => {
      doc.set_folder('cd');
      doc.add_texture('cd/leaf.png', grey);
      doc.add_texture('cd/leaf.tga', tga.bytes);
      return doc.obj(stem) as { name: string; bytes: Uint8Array }[];
    }).find((f) => f.name === 'leaf.png')!;
    const named = new TextDecoder().decode(entries[`cd/${stem}.mtl`]).match(/^map_Kd (\S+)$/m)?.[1];
    expect(named, `${stem}.mtl names a colour map`).toBeTruthy();
    expect(same(entries[`cd/${named}`]!, alone.bytes), `${stem}.mtl's ${named} is its own image`).toBe(true);
  }
});
