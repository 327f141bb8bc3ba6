// Layout and colours: everything fits from 1024 px wide, and the page follows the system's
// colour scheme (the 3D view's background too).
import { expect, openViewer, test } from './support/fixtures';

test('at 1024 px wide nothing overflows and every control is on screen', async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 700 });
  await openViewer(page);
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  expect(overflow).toBeLessThanOrEqual(0);
  for (const selector of ['#btn-frame', '#btn-screenshot', '[data-testid=download-gltf]', '[data-testid=flavour-ascii]']) {
    const box = await page.locator(selector).boundingBox();
    expect(box, selector).not.toBeNull();
    expect(box!.x + box!.width, selector).toBeLessThanOrEqual(1024);
  }
  const canvas = await page.locator('canvas').boundingBox();
  expect(canvas!.width).toBeGreaterThan(500);
  expect(canvas!.height).toBeGreaterThan(500);
});

for (const scheme of ['light', 'dark'] as const) {
  test(`the ${scheme} colour scheme colours the page and the view`, async ({ page }) => {
    await page.emulateMedia({ colorScheme: scheme });
    await openViewer(page);
    const luminance = await page.evaluate(() => {
      const [r, g, b] = getComputedStyle(document.body).backgroundColor.match(/\d+/g)!.map(Number);
      return (r! + g! + b!) / 3;
    });
    const png = await page.locator('canvas').screenshot({ clip: { x: 2, y: 2, width: 4, height: 4 } });
    const corner = await page.evaluate(async (data) => {
      const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
      const context = new OffscreenCanvas(bitmap.width, bitmap.height).getContext('2d')!;
      context.drawImage(bitmap, 0, 0);
      const [r, g, b] = context.getImageData(0, 0, 1, 1).data;
      return (r! + g! + b!) / 3;
    }, png.toString('base64'));
    if (scheme === 'dark') {
      expect(luminance).toBeLessThan(80);
      expect(corner).toBeLessThan(80);
    } else {
      expect(luminance).toBeGreaterThan(180);
      expect(corner).toBeGreaterThan(180);
    }
  });
}
