// The test fixture every spec uses: a page that fails the test on any page error or console
// error (the page's own or its workers'), and helpers to drop, pick and look at the view.
import { readFileSync } from 'node:fs';
import { basename } from 'node:path';
import { expect, test as base, type Page } from '@playwright/test';
import { corpusFile } from './codec';

export { expect };

export const test = base.extend<{ problems: string[] }>({
  problems: async ({}, use) => {
    await use([]);
  },
  page: async ({ page, problems }, use) => {
    page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
    page.on('console', (message) => {
      if (message.type() === 'error') problems.push(`console error: ${message.text()} (${message.location().url})`);
    });
    page.on('worker', (worker) => worker.on('console', (message) => {
      if (message.type() === 'error') problems.push(`worker console error: ${message.text()}`);
    }));
    page.on('dialog', (dialog) => {
      problems.push(`dialog: ${dialog.message()}`);
      void dialog.dismiss();
    });
    await use(page);
    expect(problems, 'no page errors, console errors or dialogs').toEqual([]);
  },
});

export interface DropFile {
  name: string;
  bytes: Uint8Array;
}

export function fromCorpus(...names: string[]): DropFile[] {
  return names.map((name) => ({ name: basename(name), bytes: new Uint8Array(readFileSync(corpusFile(name))) }));
}

/** Drops files on the drop zone with a synthetic `drop` event carrying a real DataTransfer. */
export async function dropFiles(page: Page, files: DropFile[]): Promise<void> {
  const payload = files.map((f) => ({ name: f.name, data: Buffer.from(f.bytes).toString('base64') }));
  const dataTransfer = await page.evaluateHandle((list) => {
    const dt = new DataTransfer();
    for (const { name, data } of list) {
      const binary = atob(data);
      const bytes = new Uint8Array(binary.length);
      for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
      dt.items.add(new File([bytes], name));
    }
    return dt;
  }, payload);
  await page.dispatchEvent('[data-testid=drop-zone]', 'drop', { dataTransfer });
}

/** Waits until the page has finished loading; says what the banner says if it ends otherwise. */
export async function settled(page: Page, state: 'ready' | 'error' = 'ready'): Promise<void> {
  const body = page.locator('body');
  await expect(body).toHaveAttribute('data-state', /^(ready|error|empty)$/, { timeout: 60_000 });
  const reached = await body.getAttribute('data-state');
  if (reached !== state) {
    const banner = await page.locator('[data-testid=error]').textContent();
    throw new Error(`expected the page to be ${state}, it is ${reached}: ${banner ?? ''}`);
  }
}

/**
 * Opens the viewer and waits for the built-in sample (the first visit shows it). Animations do
 * not start by themselves unless the query says `autoplay=1`: a playing dwarf is drawn at 60
 * frames a second, and in SwiftShader that took a core and a fifth for as long as a test kept it
 * open (4.6 CPU-s in a 4 s test), a fifth of the suite's CPU on the two cores the tests share.
 * The specs of playing (viewer, handheld) ask for it.
 */
export async function openViewer(page: Page, query = ''): Promise<void> {
  const params = new URLSearchParams(query);
  if (!params.has('autoplay')) params.set('autoplay', '0');
  await page.goto(`./?${params}`);
  await settled(page);
}

export async function hideGrid(page: Page): Promise<void> {
  const grid = page.locator('#btn-grid');
  if ((await grid.getAttribute('aria-pressed')) === 'true') await grid.click();
  await expect(grid).toHaveAttribute('aria-pressed', 'false');
}

export interface ViewPixels {
  /** Share of pixels that differ clearly from the background (the corner pixel). */
  covered: number;
  /** Mean colour of those pixels. */
  mean: [number, number, number];
}

/** Looks at what the canvas shows on screen (a screenshot, so the GPU's own output). */
export async function viewPixels(page: Page): Promise<ViewPixels> {
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  // Only the 3D view counts: the overlays over it (banner, stats, thumbnail, warnings) step aside.
  const overlays = '.viewport > :not(canvas)';
  await page.evaluate((selector) => {
    for (const e of document.querySelectorAll<HTMLElement>(selector)) e.style.visibility = 'hidden';
  }, overlays);
  const png = await page.locator('canvas').screenshot();
  await page.evaluate((selector) => {
    for (const e of document.querySelectorAll<HTMLElement>(selector)) e.style.visibility = '';
  }, overlays);
  return page.evaluate(async (data) => {
    const binary = atob(data);
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
    const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const context = canvas.getContext('2d');
    if (!context) throw new Error('no 2d context');
    context.drawImage(bitmap, 0, 0);
    const { data: px, width, height } = context.getImageData(0, 0, bitmap.width, bitmap.height);
    const bg = [px[0]!, px[1]!, px[2]!];
    let covered = 0;
    const sum = [0, 0, 0];
    for (let i = 0; i < width * height * 4; i += 4) {
      const d = Math.abs(px[i]! - bg[0]!) + Math.abs(px[i + 1]! - bg[1]!) + Math.abs(px[i + 2]! - bg[2]!);
      if (d > 24) {
        covered++;
        sum[0] += px[i]!;
        sum[1] += px[i + 1]!;
        sum[2] += px[i + 2]!;
      }
    }
    const n = Math.max(1, covered);
    return { covered: covered / (width * height), mean: [sum[0]! / n, sum[1]! / n, sum[2]! / n] as [number, number, number] };
  }, png.toString('base64'));
}

export async function chunkRows(page: Page): Promise<number> {
  return page.locator('[data-testid=chunk-tree] [data-testid=chunk]').count();
}
