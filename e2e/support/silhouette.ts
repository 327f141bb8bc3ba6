// The model's silhouette in screenshots of the view: the pixels that differ clearly from the
// background (a pixel near the corner) in any of the shots (the same view on a light and on a
// dark background, so that light and dark parts of a model both count), cropped to their
// bounding box and sampled on a square grid, so that renders at different sizes and aspect
// ratios can be compared by their shape.
import type { Page } from '@playwright/test';

export const GRID = 64;

export interface Silhouette {
  /** The mask's bounding box in the screenshot, in pixels. */
  box: { x: number; y: number; width: number; height: number };
  /** GRID × GRID cells over the box, row by row: 1 where most of the cell is model. */
  cells: number[];
}

/** A PNG of the canvas alone, the overlays over it (buttons, stats, warnings, and whatever
 *  `alsoOver` selects, such as a phone's drawer) hidden; hidden, they keep their place. */
export async function viewShot(page: Page, alsoOver = ''): Promise<Buffer> {
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  const overlays = alsoOver ? `.viewport > :not(canvas), ${alsoOver}` : '.viewport > :not(canvas)';
  await page.evaluate((selector) => {
    for (const e of document.querySelectorAll<HTMLElement>(selector)) e.style.visibility = 'hidden';
  }, overlays);
  const png = await page.locator('canvas').screenshot();
  await page.evaluate((selector) => {
    for (const e of document.querySelectorAll<HTMLElement>(selector)) e.style.visibility = '';
  }, overlays);
  return png;
}

/** The silhouette in `pngs` (shots of one view), worked out in `page` (any page: it only decodes). */
export async function silhouetteOf(page: Page, pngs: Buffer[]): Promise<Silhouette> {
  return page.evaluate(async ({ shots, grid }) => {
    // A rounded canvas box can take in a row of the page beside it: the frame is left out.
    const FRAME = 2;
    let mask: Uint8Array | null = null;
    let [width, height] = [0, 0];
    for (const data of shots) {
      const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
      const context = new OffscreenCanvas(bitmap.width, bitmap.height).getContext('2d');
      if (!context) throw new Error('no 2d context');
      context.drawImage(bitmap, 0, 0);
      const image = context.getImageData(0, 0, bitmap.width, bitmap.height);
      if (mask && (image.width !== width || image.height !== height)) throw new Error(`shots of different sizes: ${image.width}x${image.height}, ${width}x${height}`);
      ({ width, height } = image);
      mask ??= new Uint8Array(width * height);
      const px = image.data;
      const bg = ((FRAME + 1) * width + FRAME + 1) * 4;
      for (let y = FRAME; y < height - FRAME; y++) {
        for (let x = FRAME; x < width - FRAME; x++) {
          const i = (y * width + x) * 4;
          const d = Math.abs(px[i]! - px[bg]!) + Math.abs(px[i + 1]! - px[bg + 1]!) + Math.abs(px[i + 2]! - px[bg + 2]!);
          if (d > 24) mask[y * width + x] = 1;
        }
      }
    }
    let [minX, minY, maxX, maxY] = [width, height, -1, -1];
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        if (!mask![y * width + x]) continue;
        minX = Math.min(minX, x); maxX = Math.max(maxX, x);
        minY = Math.min(minY, y); maxY = Math.max(maxY, y);
      }
    }
    if (maxX < 0) return { box: { x: 0, y: 0, width: 0, height: 0 }, cells: [] };
    const box = { x: minX, y: minY, width: maxX - minX + 1, height: maxY - minY + 1 };
    const cells: number[] = [];
    for (let gy = 0; gy < grid; gy++) {
      for (let gx = 0; gx < grid; gx++) {
        const x0 = minX + Math.floor((gx * box.width) / grid);
        const x1 = Math.max(x0 + 1, minX + Math.floor(((gx + 1) * box.width) / grid));
        const y0 = minY + Math.floor((gy * box.height) / grid);
        const y1 = Math.max(y0 + 1, minY + Math.floor(((gy + 1) * box.height) / grid));
        let on = 0;
        for (let y = y0; y < y1; y++) for (let x = x0; x < x1; x++) on += mask![y * width + x]!;
        cells.push(on * 2 >= (x1 - x0) * (y1 - y0) ? 1 : 0);
      }
    }
    return { box, cells };
  }, { shots: pngs.map((png) => png.toString('base64')), grid: GRID });
}

/** Intersection over union of two silhouettes, each scaled to the same square. */
export function overlap(a: Silhouette, b: Silhouette): number {
  let both = 0;
  let either = 0;
  for (let i = 0; i < GRID * GRID; i++) {
    const p = a.cells[i] ?? 0;
    const q = b.cells[i] ?? 0;
    both += p & q;
    either += p | q;
  }
  return either === 0 ? 0 : both / either;
}

export function aspect(s: Silhouette): number {
  return s.box.width / Math.max(1, s.box.height);
}
