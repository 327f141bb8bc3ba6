// Picking through a BVH (viewer/bvh.ts): a big mesh gets one after its first frame, built in a
// worker, and clicks then find what three.js's own raycast (`?picking=plain`) finds. How fast
// that is, is measured by e2e/bench/picking.mjs, not here.
import type { Page } from '@playwright/test';
import { gridCob } from '../tests/big-mesh.mjs';
import { expect, hideGrid, openViewer, settled, test } from './support/fixtures';

// 125,000 triangles: above the BVH's threshold.
const grid = gridCob(250);

async function openGrid(page: Page, query: string): Promise<void> {
  await openViewer(page, query);
  await page.setInputFiles('input[type=file]', { name: 'grid.cob', mimeType: 'application/octet-stream', buffer: Buffer.from(grid.bytes) });
  await settled(page);
  await hideGrid(page);
}

/** What each click selects (the chunk's type, or '' for nothing), at points across the view. */
async function picks(page: Page): Promise<string[]> {
  const box = (await page.locator('canvas').boundingBox())!;
  const points = [[0.5, 0.5], [0.3, 0.6], [0.7, 0.4], [0.02, 0.98], [0.55, 0.7], [0.98, 0.02], [0.4, 0.35]] as const;
  const selected: string[] = [];
  for (const [x, y] of points) {
    await page.mouse.click(box.x + box.width * x, box.y + box.height * y);
    // Apart in time: no double click (which frames).
    await page.waitForTimeout(450);
    const row = page.locator('[data-testid=chunk][aria-selected=true]');
    selected.push((await row.count()) > 0 ? (await row.first().getAttribute('data-type')) ?? '' : '');
  }
  return selected;
}

test('a big mesh gets a BVH after its first frame, and clicks find what plain raycasting finds', async ({ page, browser }) => {
  await openGrid(page, '?testhooks');
  const canvas = page.locator('canvas');
  await expect(canvas).toHaveAttribute('data-picking', 'bvh', { timeout: 60_000 });
  const withBvh = await picks(page);
  expect(withBvh).toContain('PolH');
  expect(withBvh).toContain('');

  const other = await browser.newPage({ viewport: page.viewportSize()! });
  try {
    await openGrid(other, '?testhooks&picking=plain');
    await expect(other.locator('canvas')).toHaveAttribute('data-picking', 'plain');
    expect(await picks(other)).toEqual(withBvh);
  } finally {
    await other.close();
  }
});

test('a small model is picked without a BVH', async ({ page }) => {
  await openViewer(page);
  const canvas = page.locator('canvas');
  await expect(canvas).toHaveAttribute('data-picking', 'plain');
  const box = (await canvas.boundingBox())!;
  await page.locator('#btn-grid').click();
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await expect(page.locator('[data-testid=chunk][aria-selected=true]')).toHaveAttribute('data-type', 'PolH');
});
