// Real trueSpace 5 files must look like trueSpace's own thumbnail of them (the BitM chunk): the
// model's colour, and its texture once the image is there. The file is in trueSpace 5's style
// (see support/ts5.ts), whose irregular lines once turned every material grey.
import { dropFiles, expect, hideGrid, openViewer, settled, test, viewPixels } from './support/fixtures';
import { bmp, coloursAgree, hueOf, ts5File, type Rgb } from './support/ts5';
import type { Page } from '@playwright/test';

const ORANGE: Rgb = [230, 120, 20];
const GREY: Rgb = [204, 204, 204];

/** Mean colour of the thumbnail's model pixels (those that differ from its corner), as shown. */
async function thumbnailColour(page: Page): Promise<Rgb> {
  await expect(page.locator('#thumbnail')).toBeVisible();
  return page.evaluate(async () => {
    const img = document.querySelector<HTMLImageElement>('#thumbnail')!;
    await img.decode();
    const canvas = new OffscreenCanvas(img.naturalWidth, img.naturalHeight);
    const context = canvas.getContext('2d')!;
    context.drawImage(img, 0, 0);
    const { data } = context.getImageData(0, 0, canvas.width, canvas.height);
    const bg = [data[0]!, data[1]!, data[2]!];
    const sum = [0, 0, 0];
    let n = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (Math.abs(data[i]! - bg[0]!) + Math.abs(data[i + 1]! - bg[1]!) + Math.abs(data[i + 2]! - bg[2]!) > 24) {
        sum[0] += data[i]!;
        sum[1] += data[i + 1]!;
        sum[2] += data[i + 2]!;
        n++;
      }
    }
    return sum.map((s) => s / Math.max(1, n)) as [number, number, number];
  });
}

async function modelColour(page: Page): Promise<Rgb> {
  const view = await viewPixels(page);
  expect(view.covered, 'the model covers part of the view').toBeGreaterThan(0.01);
  return view.mean;
}

function shown(c: Rgb): string {
  const { hue, saturation } = hueOf(c);
  return `rgb(${c.map(Math.round).join(', ')}) hue ${hue.toFixed(0)} saturation ${saturation.toFixed(2)}`;
}

test('a trueSpace 5 file renders in the colour of its own thumbnail', async ({ page }) => {
  await openViewer(page, '?autoplay=0');
  await hideGrid(page);
  // Scripts fetched from the drop on (the workers' too): the pictures worker's.
  const scripts: Promise<number>[] = [];
  page.on('response', (response) => {
    if (new URL(response.url()).pathname.endsWith('.js')) scripts.push(response.body().then((body) => body.length));
  });
  await dropFiles(page, [{ name: 'panel.cob', bytes: ts5File(ORANGE, ORANGE) }]);
  await settled(page);
  const thumb = await thumbnailColour(page);
  // Showing the file's own thumbnail does not load three.js (600 KB) into the pictures worker.
  const bytes = await Promise.all(scripts);
  expect(bytes.length, 'the pictures worker was fetched').toBeGreaterThan(0);
  expect(bytes.reduce((a, b) => a + b, 0), 'bytes of script fetched to show the thumbnail').toBeLessThan(50_000);
  const model = await modelColour(page);
  expect(coloursAgree(model, thumb), `model ${shown(model)} vs thumbnail ${shown(thumb)}`).toBe(true);
  // The texture it names is not there: listed by name with the hint.
  const missing = page.locator('[data-testid=missing-textures]');
  await expect(missing).toBeVisible();
  await expect(missing.locator('li')).toHaveText(['tech01.bmp']);
  await expect(missing).toContainText(/drop the folder/i);
});

test('a trueSpace 5 mesh edited by hand, in a CRLF copy, still renders whole in the colour of its thumbnail', async ({ page }) => {
  await openViewer(page, '?autoplay=0');
  await hideGrid(page);
  // A note among the vertices, a stale face count, a face line that lost its material, a corner
  // with blanks inside, a label in capitals: the strict reader refuses each, the mesh survives all.
  const edit = (head: string, body: string) => !head.startsWith('PolH') ? body : body
    .replace('World Vertices 8\n', 'World Vertices 8\n; cube corners, moved by hand\n')
    .replace('Faces 6', 'Faces 9')
    .replace('Face verts 4 flags 0 mat 0\n<4,0>', 'Face verts 4 flags 0\n< 4 , 0 >')
    .replace('Texture Vertices', 'TEXTURE VERTICES');
  await dropFiles(page, [{ name: 'edited.cob', bytes: ts5File(ORANGE, ORANGE, edit, true) }]);
  await settled(page);
  const thumb = await thumbnailColour(page);
  const model = await modelColour(page);
  expect(coloursAgree(model, thumb), `model ${shown(model)} vs thumbnail ${shown(thumb)}`).toBe(true);
  // Every face came through: the cube is whole (12 triangles), and the warnings name the lines.
  await expect(page.locator('[data-stat=triangles]')).toHaveText('12');
  await expect(page.locator('#warnings')).toContainText(/moved by hand/);
});

test('a grey model under a coloured thumbnail fails the comparison, and its texture, once dropped, passes it', async ({ page }) => {
  await openViewer(page, '?autoplay=0');
  await hideGrid(page);
  await dropFiles(page, [{ name: 'grey.cob', bytes: ts5File(ORANGE, GREY) }]);
  await settled(page);
  const thumb = await thumbnailColour(page);
  const grey = await modelColour(page);
  expect(coloursAgree(grey, thumb), `grey model ${shown(grey)} must not pass for thumbnail ${shown(thumb)}`).toBe(false);

  // The texture, named in another case than the file's, dropped on its own: it replaces the colour.
  await dropFiles(page, [{ name: 'TECH01.BMP', bytes: bmp(ORANGE) }]);
  await settled(page);
  const textured = await modelColour(page);
  expect(coloursAgree(textured, thumb), `textured model ${shown(textured)} vs thumbnail ${shown(thumb)}`).toBe(true);
  await expect(page.locator('[data-testid=missing-textures]')).toBeHidden();
});

test('of two same-named textures in a dropped folder, the one beside the model is used', async ({ page }) => {
  await openViewer(page, '?autoplay=0');
  await hideGrid(page);
  const BLUE: Rgb = [30, 80, 230];
  const files = [
    // The other folder's copy comes first in the drop: only the preference for the model's own
    // folder picks the right one.
    { path: 'cd/other/tech01.bmp', data: Buffer.from(bmp(BLUE)).toString('base64') },
    { path: 'cd/models/panel.cob', data: Buffer.from(ts5File(ORANGE, GREY)).toString('base64') },
    { path: 'cd/models/TECH01.BMP', data: Buffer.from(bmp(ORANGE)).toString('base64') },
  ];
  // Chromium's real entries cannot be made by a script: stand-ins with the same interface.
  await page.evaluate((list) => {
    type Node = { name: string; children: Map<string, Node>; file?: File; path: string };
    const root: Node = { name: '', children: new Map(), path: '' };
    for (const { path, data } of list) {
      const binary = atob(data);
      const bytes = new Uint8Array(binary.length);
      for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
      let at = root;
      const parts = path.split('/');
      parts.forEach((part, i) => {
        if (!at.children.has(part)) at.children.set(part, { name: part, children: new Map(), path: `${at.path}/${part}` });
        at = at.children.get(part)!;
        if (i === parts.length - 1) at.file = new File([bytes], part);
      });
    }
    const entry = (node: Node): unknown => node.file
      ? { isFile: true, isDirectory: false, name: node.name, fullPath: node.path, file: (ok: (f: File) => void) => setTimeout(() => ok(node.file!)) }
      : {
        isFile: false, isDirectory: true, name: node.name, fullPath: node.path,
        createReader: () => {
          let done = false;
          return { readEntries: (ok: (batch: unknown[]) => void) => { const batch = done ? [] : [...node.children.values()].map(entry); done = true; setTimeout(() => ok(batch)); } };
        },
      };
    const top = entry(root.children.get('cd')!);
    DataTransferItem.prototype.webkitGetAsEntry = function () {
      return top as FileSystemEntry;
    };
    const dt = new DataTransfer();
    dt.items.add(new File([''], 'cd'));
    (window as unknown as { __drop: DataTransfer }).__drop = dt;
  }, files);
  const dataTransfer = await page.evaluateHandle(() => (window as unknown as { __drop: DataTransfer }).__drop);
  await page.dispatchEvent('[data-testid=drop-zone]', 'drop', { dataTransfer });
  await settled(page);
  const thumb = await thumbnailColour(page);
  const model = await modelColour(page);
  expect(coloursAgree(model, thumb), `model ${shown(model)} vs thumbnail ${shown(thumb)} (blue would be the other folder's copy)`).toBe(true);
  await expect(page.locator('#warnings')).toContainText(/2 files match; used cd\/models\/TECH01\.BMP/);
});
