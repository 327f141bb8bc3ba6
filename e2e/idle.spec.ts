// An idle codec worker is stopped (it holds every parsed file); the next job starts a new one,
// which reopens the model from the page's copy of the file, and instantiates the codec the
// first worker compiled (the page hands it on) instead of fetching and compiling it again.
import { readFileSync } from 'node:fs';
import type { Worker } from '@playwright/test';
import { dropFiles, expect, fromCorpus, openViewer, settled, test } from './support/fixtures';

// Workers are told apart by the name the page gives them: others (three-mesh-bvh's, a pictures
// worker) have "worker" in their URLs too and need not stop when the codec's does.
const names = new Map<Worker, string>();
function codecWorkers(workers: Worker[]): Worker[] {
  return workers.filter((w) => names.get(w) === 'cobweb-codec');
}

test('an idle codec worker is stopped, and the next request starts a new one that knows the model without fetching the codec again', async ({ page }) => {
  const started: Worker[] = [];
  const stopped: Worker[] = [];

  page.on('worker', (worker) => {
    started.push(worker);
    worker.evaluate(() => (self as unknown as { name: string }).name).then((name) => names.set(worker, name), () => names.set(worker, ''));
    worker.on('close', () => stopped.push(worker));
  });
  await openViewer(page, '?idle=1500&testhooks');
  await dropFiles(page, fromCorpus('molecule.cob'));
  await settled(page);
  // The downloads are the last jobs after opening; then the worker has nothing to do.
  await expect(page.locator('[data-testid=download-cob]')).toHaveAttribute('href', /^blob:/);
  // (A drop while the sample's exports still run restarts the worker: count them all.)
  const running = (): number => codecWorkers(started).length - codecWorkers(stopped).length;
  await expect.poll(running, { message: 'every codec worker has stopped', timeout: 30_000 }).toBe(0);
  const before = codecWorkers(started).length;
  expect(before).toBeGreaterThanOrEqual(1);

  // A chunk's details need the document: a new worker reopens it.
  await page.locator('[data-testid=chunk][data-type=Mat1] .row').first().click();
  const details = page.locator('#details');
  await expect(details).toContainText('Mat1');
  await details.locator('summary').click();
  await expect(details.locator('pre')).toContainText('4d 61 74 31');
  expect(codecWorkers(started).length, 'a new worker').toBe(before + 1);
  const compiles = () => page.evaluate(() => (window as unknown as { cobwebCodecCompiles: number }).cobwebCodecCompiles);
  expect(await compiles(), 'workers that compiled the codec themselves').toBe(1);

  // And the other flavour's export, from the same new worker.
  await page.locator('[data-testid=flavour-ascii]').check();
  await expect(page.locator('[data-testid=download-cob]')).toHaveAttribute('href', /^blob:/);
  const download = page.waitForEvent('download');
  await page.locator('[data-testid=download-cob]').click();
  const file = await (await download).path();
  expect(readFileSync(file).subarray(0, 16).toString('latin1')).toBe('Caligari V00.01A');
  // (On a slow machine the new worker may have idled out again before this export: fine.)
  expect(codecWorkers(started).length).toBeGreaterThanOrEqual(before + 1);
});
