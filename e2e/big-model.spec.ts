// A model big enough that the viewer uploads its geometry in slices before the first frame (and
// GLTFLoader reads it in place, without copies): it must look, pick and toggle exactly as with
// three.js's own one-call upload (`?upload=plain`).
import type { Page } from '@playwright/test';
import { gridCob } from '../tests/big-mesh.mjs';
import { expect, hideGrid, openViewer, settled, test, viewPixels } from './support/fixtures';

const grid = gridCob(250);

/** Counts the calls the staged upload makes (bytes written in slices, GPU-side copies). */
async function countUploads(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const counts = { sliced: 0, copies: 0 };
    (window as unknown as { uploads: typeof counts }).uploads = counts;
    const proto = WebGL2RenderingContext.prototype;
    const { bufferSubData, copyBufferSubData } = proto;
    proto.bufferSubData = function (this: WebGL2RenderingContext, ...args: unknown[]) {
      if (args[0] === this.COPY_WRITE_BUFFER) counts.sliced += Number(args[4] ?? 0);
      return (bufferSubData as (...a: unknown[]) => void).apply(this, args);
    } as typeof bufferSubData;
    proto.copyBufferSubData = function (this: WebGL2RenderingContext, ...args: Parameters<typeof copyBufferSubData>) {
      counts.copies++;
      return copyBufferSubData.apply(this, args);
    };
  });
}

async function uploads(page: Page): Promise<{ sliced: number; copies: number }> {
  return page.evaluate(() => (window as unknown as { uploads: { sliced: number; copies: number } }).uploads);
}

async function openGrid(page: Page, query = ''): Promise<string[]> {
  const glWarnings: string[] = [];
  page.on('console', (message) => {
    // Performance notes are not errors: with software compositing (the config's, as in a
    // Chromium without a usable GPU) the compositor reads each frame back ("GPU stall due to
    // ReadPixels"). Everything else WebGL or the driver says counts.
    if (/GL_|WebGL/i.test(message.text()) && !/GL Driver Message \(OpenGL, Performance,/.test(message.text())) glWarnings.push(message.text());
  });
  await openViewer(page, query);
  await page.setInputFiles('input[type=file]', { name: 'grid.cob', mimeType: 'application/octet-stream', buffer: Buffer.from(grid.bytes) });
  await settled(page);
  await expect(page.locator('[data-stat=triangles]')).toHaveText(grid.faces.toLocaleString('en'));
  await hideGrid(page);
  return glWarnings;
}

async function canvasShot(page: Page): Promise<Buffer> {
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  await page.evaluate(() => {
    for (const e of document.querySelectorAll<HTMLElement>('.viewport > :not(canvas)')) e.style.visibility = 'hidden';
  });
  return page.locator('canvas').screenshot();
}

test('a big model uploaded in slices shows the same pixels as three.js uploading it at once', async ({ page, browser }) => {
  await countUploads(page);
  const warnings = await openGrid(page);
  const staged = await canvasShot(page);
  const done = await uploads(page);
  expect(done.sliced, 'megabytes went up in slices').toBeGreaterThan(4 << 20);
  expect(done.copies, 'index, positions and normals were copied GPU-side').toBeGreaterThanOrEqual(3);
  expect((await viewPixels(page)).covered, 'the model is drawn').toBeGreaterThan(0.05);

  const other = await browser.newPage({ viewport: page.viewportSize()! });
  try {
    await countUploads(other);
    const otherWarnings = await openGrid(other, '?upload=plain');
    const plain = await canvasShot(other);
    expect(await uploads(other)).toEqual({ sliced: 0, copies: 0 });
    expect(otherWarnings).toEqual([]);
    expect(staged.equals(plain), 'identical screenshots').toBe(true);
  } finally {
    await other.close();
  }
  expect(warnings, 'no WebGL errors').toEqual([]);
});

test('a big model can be picked in the view and drawn as wireframe', async ({ page }) => {
  const warnings = await openGrid(page);
  const solid = await viewPixels(page);
  const box = (await page.locator('canvas').boundingBox())!;
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  const selected = page.locator('[data-testid=chunk][aria-selected=true]');
  await expect(selected).toHaveAttribute('data-type', 'PolH');
  await page.keyboard.press('w');
  await expect(page.locator('#btn-wireframe')).toHaveAttribute('aria-pressed', 'true');
  const wire = await viewPixels(page);
  expect(Math.abs(wire.covered - solid.covered) + Math.abs(wire.mean[0] - solid.mean[0]), 'wireframe looks different').toBeGreaterThan(0.01);
  expect(warnings, 'no WebGL errors').toEqual([]);
});
