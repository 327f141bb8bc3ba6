// Closing a model gives its memory back: the page, its workers and the GPU process together are
// within 20% of where they were before the model was opened. Memory is the resident size of the
// browser's renderer and GPU processes (the workers run in the renderer), read from /proc after a
// garbage collection, as a user's task manager would show it.
import { readFileSync } from 'node:fs';
import type { Browser, CDPSession, Page } from '@playwright/test';
import { expect, openViewer, settled, test } from './support/fixtures';
import { synthSphere } from './support/stress';

async function residentBytes(browser: Browser, page: Page, cdp: CDPSession): Promise<number> {
  await cdp.send('HeapProfiler.collectGarbage');
  await page.waitForTimeout(1500); // freed pages are handed back to the system lazily
  await cdp.send('HeapProfiler.collectGarbage');
  const session = await browser.newBrowserCDPSession();
  const { processInfo } = await session.send('SystemInfo.getProcessInfo') as { processInfo: { type: string; id: number }[] };
  await session.detach();
  let total = 0;
  for (const process of processInfo.filter((p) => p.type === 'renderer' || p.type === 'GPU')) {
    const status = readFileSync(`/proc/${process.id}/status`, 'utf8');
    total += Number(/VmRSS:\s+(\d+) kB/.exec(status)?.[1] ?? 0) * 1024;
  }
  return total;
}

async function exportsReady(page: Page): Promise<void> {
  for (const link of ['download-cob', 'download-glb', 'download-gltf']) {
    await expect(page.locator(`[data-testid=${link}]`)).toHaveAttribute('aria-disabled', 'false', { timeout: 60_000 });
  }
}

test('closing a model gives its memory back, and the model before it is on screen again', async ({ page, browser }, info) => {
  test.setTimeout(180_000);
  const path = synthSphere(info.outputPath('sphere-500.cob'), 500, 500, 'binary');
  await openViewer(page);
  await exportsReady(page);
  const cdp = await page.context().newCDPSession(page);
  const before = await residentBytes(browser, page, cdp);

  await page.setInputFiles('input[type=file]', path);
  await settled(page);
  await expect(page.locator('.file-name[data-file-name]')).toHaveText('sphere-500.cob');
  await exportsReady(page);
  const opened = await residentBytes(browser, page, cdp);
  // The sphere must have cost memory worth measuring, else the check below proves nothing.
  expect(opened - before, `opening the sphere took ${((opened - before) / 2 ** 20).toFixed(0)} MB`).toBeGreaterThan(100 * 2 ** 20);

  await page.locator('[data-testid=close-model]').click();
  await settled(page);
  await expect(page.locator('.file-name[data-file-name]')).toHaveText('sample.cob');
  await expect(page.locator('#model-list')).toBeHidden();
  const after = await residentBytes(browser, page, cdp);
  const mb = (bytes: number): string => `${(bytes / 2 ** 20).toFixed(0)} MB`;
  info.annotations.push({ type: 'memory', description: `before ${mb(before)}, opened ${mb(opened)}, closed ${mb(after)}` });
  expect(after, `before ${mb(before)}, opened ${mb(opened)}, closed ${mb(after)}`).toBeLessThanOrEqual(before * 1.2);

  // Closing the last model leaves the page empty, with nothing of the file beside the view.
  await page.locator('[data-testid=close-model]').click();
  await expect(page.locator('body')).toHaveAttribute('data-state', 'empty');
  await expect(page.locator('#hint')).toBeVisible();
  await expect(page.locator('[data-testid=chunk]')).toHaveCount(0);
  await expect(page.locator('[data-testid=close-model]')).toBeDisabled();
  await expect(page.locator('[data-testid=download-glb]')).toHaveAttribute('aria-disabled', 'true');
});
