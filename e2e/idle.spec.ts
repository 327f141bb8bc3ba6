// An idle codec worker is stopped (it holds every parsed file); the next job goes to a worker
// started ahead once the page was quiet, which holds no document, reopens the model from the
// page's copy of the file, and instantiated the codec the first worker compiled (the page hands
// it on) instead of fetching and compiling it again.
import { readFileSync } from 'node:fs';
import type { Worker } from '@playwright/test';
import { dropFiles, expect, fromCorpus, openViewer, settled, test } from './support/fixtures';

// Workers are told apart by the name the page gives them: others (three-mesh-bvh's, a pictures
// worker) have "worker" in their URLs too and need not stop when the codec's does.
const names = new Map<Worker, string>();
function codecWorkers(workers: Worker[]): Worker[] {
  return workers.filter((w) => names.get(w) === 'cobweb-codec');
}

interface WorkerCounts {
  compiled: number;
  takenAhead: number;
  current: boolean;
  spare: boolean;
}

test('an idle codec worker is stopped, and the next request goes to one started ahead that reopens the model without compiling the codec again', async ({ page }) => {
  const started: Worker[] = [];
  const stopped: Worker[] = [];

  page.on('worker', (worker) => {
    started.push(worker);
    worker.evaluate(() => (self as unknown as { name: string }).name).then((name) => names.set(worker, name), () => names.set(worker, ''));
    worker.on('close', () => stopped.push(worker));
  });
  const counts = (): Promise<WorkerCounts> => page.evaluate(() => (window as unknown as { cobwebCodecWorkers: WorkerCounts }).cobwebCodecWorkers);
  await openViewer(page, '?idle=1500&testhooks');
  await dropFiles(page, fromCorpus('molecule.cob'));
  await settled(page);
  // The downloads are the last jobs after opening; then the worker has nothing to do.
  await expect(page.locator('[data-testid=download-cob]')).toHaveAttribute('href', /^blob:/);
  // (A drop while the sample's exports still run restarts the worker: count them all.) What
  // stays is one worker: the spare, which no job has reached.
  const running = (): Worker[] => codecWorkers(started).filter((w) => !stopped.includes(w));
  await expect.poll(async () => {
    const now = await counts();
    return !now.current && now.spare && running().length === 1;
  }, { message: 'the idle worker has stopped, and only the spare is left', timeout: 30_000 }).toBe(true);
  const spare = running()[0];
  expect(spare, 'the spare is the last worker started').toBe(codecWorkers(started).at(-1));
  const before = await counts();
  expect(before.compiled, 'workers that compiled the codec themselves').toBe(1);

  // A chunk's details need the document: the spare reopens it.
  await page.locator('[data-testid=chunk][data-type=Mat1] .row').first().click();
  const details = page.locator('#details');
  await expect(details).toContainText('Mat1');
  await details.locator('summary').click();
  await expect(details.locator('pre')).toContainText('4d 61 74 31');
  const after = await counts();
  expect(after.takenAhead, 'the request went to the spare').toBe(before.takenAhead + 1);
  expect(after.compiled, 'the spare instantiated the codec it was handed').toBe(1);
  expect(stopped, 'the spare is still at work').not.toContain(spare);

  // And the other flavour's export, from the same worker.
  await page.locator('[data-testid=flavour-ascii]').check();
  await expect(page.locator('[data-testid=download-cob]')).toHaveAttribute('href', /^blob:/);
  const download = page.waitForEvent('download');
  await page.locator('[data-testid=download-cob]').click();
  const file = await (await download).path();
  expect(readFileSync(file).subarray(0, 16).toString('latin1')).toBe('Caligari V00.01A');
  expect((await counts()).compiled).toBe(1);
});
