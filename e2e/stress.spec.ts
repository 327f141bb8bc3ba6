// A page that survives: 500 files dropped at once, a 300 MB file, a crashing worker. Through all
// of it the main thread never blocks for more than 100 ms, every file's outcome is said, and the
// next file opens. The inputs are written by the project's own writer in the test's temp folder.
// They run in the `stress` project, alone and after the others (playwright.config.ts); to run
// only them: npx playwright test --config e2e/playwright.config.ts --project stress --no-deps
import { readFileSync } from 'node:fs';
import { openError, withDocument } from './support/codec';
import { expect, fromCorpus, openViewer, settled, test } from './support/fixtures';
import { prepareDrop, responsive, synthSphere, watchLongTasks } from './support/stress';

type CardState = 'ready' | 'warning' | 'error';

function stateOf(name: string, bytes: Uint8Array): CardState {
  if (openError(name, bytes)) return 'error';
  return withDocument(name, bytes, (doc) => {
    const read = (JSON.parse(doc.info_json()) as { warnings: unknown[] }).warnings.length;
    try {
      doc.glb();
    } catch {
      return 'error';
    }
    return read + (JSON.parse(doc.last_warnings_json()) as unknown[]).length > 0 ? 'warning' : 'ready';
  });
}

test('500 files dropped at once: every card says its outcome and no task blocks the page', async ({ page }, info) => {
  test.setTimeout(120_000);
  // Four spheres of both flavours, a binary one cut in half (it opens what comes before the cut,
  // with a warning) and one cut inside its first chunk (an error saying where).
  const variants = [
    synthSphere(info.outputPath('a.cob'), 6, 4, 'ascii'),
    synthSphere(info.outputPath('b.cob'), 8, 6, 'binary'),
    synthSphere(info.outputPath('c.cob'), 12, 8, 'ascii'),
    synthSphere(info.outputPath('d.cob'), 16, 12, 'binary'),
  ].map((path) => new Uint8Array(readFileSync(path)));
  variants.push(variants[3]!.slice(0, variants[3]!.length >> 1), variants[3]!.slice(0, 40));
  const files = Array.from({ length: 500 }, (_, i) => ({ name: `sphere-${String(i).padStart(3, '0')}.cob`, variant: i % variants.length }));

  await openViewer(page);
  // The DataTransfer is built before the watch starts: only the page's own work is measured.
  const dataTransfer = await page.evaluateHandle(({ payloads, list }) => {
    const bytes = payloads.map((data) => Uint8Array.from(atob(data), (c) => c.charCodeAt(0)));
    const dt = new DataTransfer();
    for (const { name, variant } of list) dt.items.add(new File([bytes[variant]!], name));
    return dt;
  }, { payloads: variants.map((v) => Buffer.from(v).toString('base64')), list: files });
  await watchLongTasks(page);
  await page.dispatchEvent('[data-testid=drop-zone]', 'drop', { dataTransfer });

  const cards = page.locator('[data-testid=gallery] [data-testid=card]');
  await expect(cards).toHaveCount(files.length, { timeout: 100_000 });
  await expect(page.locator('[data-testid=gallery-count]')).toHaveAttribute('data-reading', 'false');
  await settled(page);

  const expected = variants.map((bytes, i) => stateOf(`v${i}.cob`, bytes));
  expect(expected, 'the drop holds both good files and broken ones').toContain('error');
  expect(expected[4], 'the sphere cut in half opens with a warning').toBe('warning');
  const shown = await cards.evaluateAll((all) => all.map((c) => ({
    name: (c as HTMLElement).dataset.name ?? '',
    state: (c as HTMLElement).dataset.state ?? '',
    error: c.querySelector('.card-error')?.textContent ?? '',
  })));
  const byName = new Map(shown.map((c) => [c.name, c]));
  for (const file of files) {
    const card = byName.get(file.name);
    expect(card?.state, file.name).toBe(expected[file.variant]);
    // The codec's sentence and where in the file (the card names the file).
    if (card?.state === 'error') expect(card.error, file.name).toContain(`${openError(file.name, variants[file.variant]!)!.text} (byte offset `);
  }
  await responsive(page);

  // And a card still opens its model.
  // The card's open button, as a user clicks it: the card's middle can be its warnings list,
  // where a click is ignored by design (gallery.spec.ts does the same).
  await cards.filter({ hasText: files[3]!.name }).locator('.card-open').click();
  await settled(page);
  await expect(page.locator('.file-name[data-file-name]')).toContainText(files[3]!.name);
});

test('a crashing worker: the file says so, the worker is replaced and the next file opens', async ({ page }) => {
  await openViewer(page, '?testhooks');
  const crash = { name: '__cobweb_test_crash__.cob', bytes: new Uint8Array(64) };
  const drop = await prepareDrop(page, [crash, ...fromCorpus('molecule.cob', 'spider_6_6.cob')]);
  await watchLongTasks(page);
  await drop();
  // The viewer opened the first file: its banner says the worker crashed, and names the file.
  await settled(page, 'error');
  const banner = page.locator('[data-testid=error]');
  await expect(banner).toHaveAttribute('data-code', 'worker-crash');
  // Its card says so too; the cards after it were read by the new worker.
  const card = (name: string) => page.locator(`[data-testid=card][data-name="${name}"]`);
  await expect(card(crash.name)).toHaveAttribute('data-state', 'error');
  await expect(card(crash.name).locator('.card-error')).toContainText('crashed');
  await expect(card('molecule.cob')).toHaveAttribute('data-state', /ready|warning/);
  await expect(card('spider_6_6.cob')).toHaveAttribute('data-state', /ready|warning/);
  await card('spider_6_6.cob').locator('.card-open').click();
  await settled(page);
  await expect(banner).toBeHidden();
  await responsive(page);
});

test('a 300 MB file: the page stays responsive, says what happened, and the next file opens', async ({ page }, info) => {
  test.setTimeout(180_000);
  const path = synthSphere(info.outputPath('sphere-300mb.cob'), 1410, 1410, 'ascii');
  await openViewer(page);
  const next = await prepareDrop(page, fromCorpus('molecule.cob'));
  await watchLongTasks(page);
  await page.setInputFiles('input[type=file]', path);
  const body = page.locator('body');
  await expect(body).toHaveAttribute('data-state', 'loading');
  await expect(body).toHaveAttribute('data-state', /^(ready|error)$/, { timeout: 150_000 });
  if ((await body.getAttribute('data-state')) === 'error') {
    await expect(page.locator('[data-testid=error]')).toContainText('sphere-300mb.cob');
  } else {
    await expect(page.locator('[data-stat=triangles]')).not.toHaveText('0');
  }
  await responsive(page);
  await next();
  await settled(page);
  await expect(page.locator('.file-name[data-file-name]')).toContainText('molecule');
});
