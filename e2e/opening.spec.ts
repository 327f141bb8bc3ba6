// Opening files: the sample on first visit, every corpus model dropped and picked, each giving
// one tree row per chunk (END included) and a picture in the view.
import { readFileSync } from 'node:fs';
import { corpusFile, infoOf, MODELS, sampleInfo } from './support/codec';
import { chunkRows, dropFiles, expect, fromCorpus, hideGrid, openViewer, settled, test, viewPixels } from './support/fixtures';
import { synthSphere } from './support/stress';

test('the first visit shows the built-in sample with one row per chunk', async ({ page }) => {
  await openViewer(page);
  const info = sampleInfo();
  expect(await chunkRows(page)).toBe(info.chunks.length);
  await expect(page.locator('[data-testid=chunk]').last()).toHaveAttribute('data-type', /^END/);
  await hideGrid(page);
  expect((await viewPixels(page)).covered).toBeGreaterThan(0.01);
  await expect(page.locator('[data-testid=stats]')).toContainText('triangles');
});

for (const name of MODELS) {
  test(`dropping ${name} lists its chunks, counts its objects and draws it`, async ({ page }) => {
    await openViewer(page);
    const [file] = fromCorpus(name);
    await dropFiles(page, [file!]);
    const info = infoOf(file!.name, file!.bytes);
    await expect(page.locator('[data-testid=chunk-tree] [data-testid=chunk]')).toHaveCount(info.chunks.length);
    await settled(page);
    // Its objects are its polygon objects, as its gallery card counts them: not the glTF's nodes
    // (the dwarf's one mesh and its group made 3 of them).
    await expect(page.locator('[data-stat=objects]')).toHaveText(String(info.chunks.filter((c) => c.type === 'PolH').length));
    await hideGrid(page);
    expect((await viewPixels(page)).covered).toBeGreaterThan(0.005);
  });
}

test('picking every corpus model with the file button lists each one with its chunks', async ({ page }) => {
  await openViewer(page);
  for (const name of MODELS) {
    const bytes = new Uint8Array(readFileSync(corpusFile(name)));
    const info = infoOf(name, bytes);
    await page.setInputFiles('input[type=file]', corpusFile(name));
    const rows = page.locator('[data-testid=chunk-tree] [data-testid=chunk]');
    await expect(rows).toHaveCount(info.chunks.length);
    await expect(rows.first()).toHaveAttribute('data-type', info.chunks[0]!.type);
    await expect(rows.first()).toHaveAttribute('data-id', String(info.chunks[0]!.id));
    await settled(page);
  }
});

test('several models dropped together become a list to switch between', async ({ page }) => {
  await openViewer(page);
  await dropFiles(page, fromCorpus('molecule.cob', 'spider_6_6.cob'));
  await settled(page);
  const list = page.locator('#model-list');
  await expect(list).toBeVisible();
  await expect(list.locator('option')).toHaveCount(3);
  const spider = fromCorpus('spider_6_6.cob')[0]!;
  await list.selectOption({ label: 'spider_6_6.cob' });
  await expect(page.locator('[data-testid=chunk]')).toHaveCount(infoOf(spider.name, spider.bytes).chunks.length);
  await settled(page);
});

test('the model list is remade only when models come or go, and always shows the current one', async ({ page }) => {
  await openViewer(page);
  await dropFiles(page, fromCorpus('molecule.cob', 'spider_6_6.cob'));
  await settled(page);
  const list = page.locator('#model-list');
  await expect(list.locator('option')).toHaveCount(3);
  // Each model's exports, counts and inspection arrive as updates of the models: the options
  // stay the same elements through them (a drop of 500 files remade 500 options each time).
  await list.evaluate((select: HTMLSelectElement) => {
    for (const option of select.options) (option as HTMLOptionElement & { kept?: boolean }).kept = true;
  });
  const shown = () => list.evaluate((select: HTMLSelectElement) => select.selectedOptions[0]?.textContent ?? null);
  const kept = () => list.evaluate((select: HTMLSelectElement) => [...select.options].every((o) => (o as HTMLOptionElement & { kept?: boolean }).kept === true));
  expect(await shown()).toBe('molecule.cob');
  await list.selectOption({ label: 'spider_6_6.cob' });
  await settled(page);
  await expect(page.locator('[data-testid=download-glb]')).toHaveAttribute('download', 'spider_6_6.glb');
  expect(await shown()).toBe('spider_6_6.cob');
  expect(await kept(), 'the same option elements after the switch and the exports').toBe(true);
  // A model that goes is a new list: closing the current one leaves two options, the next shown.
  await page.locator('#btn-close').click();
  await settled(page);
  await expect(list.locator('option')).toHaveCount(2);
  expect(await shown()).not.toBeNull();
  await expect(page.locator('.file-name[data-file-name]')).toContainText((await shown())!);
});

test('a drop of more models than the list fills at once holds the current one until the list is reached for', async ({ page }, info) => {
  // 120 small spheres (more than the 100 options the list takes in one go) and the sample.
  const sphere = new Uint8Array(readFileSync(synthSphere(info.outputPath('s.cob'), 6, 4, 'binary')));
  const files = Array.from({ length: 120 }, (_, i) => ({ name: `s${String(i).padStart(3, '0')}.cob`, bytes: sphere }));
  await openViewer(page);
  await dropFiles(page, files);
  await settled(page);
  const list = page.locator('#model-list');
  const options = list.locator('option');
  await expect(list).toBeVisible();
  await expect(options).toHaveText(['s000.cob']);
  await expect(list).toHaveValue(await options.first().getAttribute('value') ?? '');
  // Reached for (a press, as a mouse or a finger opens it): every model, in the drop's order, the
  // current one chosen. Tabbing to it fills it as well (the focus).
  await list.click();
  await page.keyboard.press('Escape');
  await expect(options).toHaveCount(files.length + 1);
  await expect(options).toHaveText(['sample.cob', ...files.map((f) => f.name)]);
  expect(await list.evaluate((select: HTMLSelectElement) => select.selectedOptions[0]?.textContent)).toBe('s000.cob');
  await list.selectOption({ label: 's077.cob' });
  await settled(page);
  await expect(page.locator('.file-name[data-file-name]')).toContainText('s077.cob');
  // Closing one takes its option out and keeps the others' (no refill of the whole list).
  await page.locator('#btn-close').click();
  await settled(page);
  await expect(options).toHaveCount(files.length);
  await expect(options.filter({ hasText: 's077.cob' })).toHaveCount(0);
});

test('#model=<url> in the address opens that file instead of the sample', async ({ page }) => {
  const spider = fromCorpus('spider_4_3.cob')[0]!;
  await page.route('**/models/spider_4_3.cob', (route) => route.fulfill({ body: Buffer.from(spider.bytes), contentType: 'application/octet-stream' }));
  await page.goto('./#model=models/spider_4_3.cob');
  await settled(page);
  expect(await chunkRows(page)).toBe(infoOf(spider.name, spider.bytes).chunks.length);
  await expect(page.locator('[data-testid=download-glb]')).toHaveAttribute('download', 'spider_4_3.glb');
});

test('the built site works from a sub-path (relative asset URLs)', async ({ page }) => {
  // Everything under /some/sub/path/ is the site; the root would 404 if anything asked for it.
  await page.route('**/some/sub/path/**', async (route) => {
    const response = await route.fetch({ url: route.request().url().replace('/some/sub/path/', '/') });
    await route.fulfill({ response });
  });
  const outside: string[] = [];
  const seen: string[] = [];
  // The context sees the worker's requests (its script, the WASM) as well as the page's.
  page.context().on('request', (request) => {
    const { pathname } = new URL(request.url());
    if (!request.url().startsWith('http')) return;
    seen.push(pathname);
    if (!pathname.startsWith('/some/sub/path/')) outside.push(pathname);
  });
  await page.goto('./some/sub/path/');
  await settled(page);
  expect(await chunkRows(page)).toBe(sampleInfo().chunks.length);
  // The validator is loaded by the worker when its tab is shown: from under the sub-path too.
  await page.locator('[data-testid=tab-validation]').click();
  await expect(page.locator('[data-testid=validation]')).toHaveAttribute('data-state', /^(clean|issues)$/);
  expect(outside, 'requests outside the sub-path').toEqual([]);
  expect(seen.some((path) => path.endsWith('.wasm')), 'the WASM came from under the sub-path').toBe(true);
});
