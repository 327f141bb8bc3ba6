// The inspection tabs beside the details: the validation panel (the Khronos validator's report
// on the GLB the page made, the codec's structure checks, the reader's and converter's warnings,
// each with its place) and the materials list (colour, texture picture, users, missing textures).
import type { Page } from '@playwright/test';
import { withDocument } from './support/codec';
import { dropFiles, expect, fromCorpus, openViewer, settled, test, type DropFile } from './support/fixtures';
import { bmp, ts5File } from './support/ts5';

interface GltfMaterials {
  materials: { name: string }[];
}

/** The materials of the GLB the codec makes of `file` (with `textures`), read from its JSON chunk. */
function glbMaterials(file: DropFile, textures: DropFile[] = []): GltfMaterials {
  return withDocument(file.name, file.bytes, (doc) => {
    for (const t of textures) doc.add_texture(t.name, t.bytes);
    const glb = doc.glb();
    const length = new DataView(glb.buffer, glb.byteOffset).getUint32(12, true);
    return JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + length))) as GltfMaterials;
  });
}

/** The codec's own warnings and structure problems for `file` (reader, then converter). */
function codecFindings(file: DropFile): { warnings: string[]; problems: number } {
  return withDocument(file.name, file.bytes, (doc) => {
    const read = (JSON.parse(doc.info_json()) as { warnings: { code: string }[] }).warnings.map((w) => w.code);
    doc.glb();
    const converted = (JSON.parse(doc.last_warnings_json()) as { code: string }[]).map((w) => w.code);
    return { warnings: [...read, ...converted], problems: (JSON.parse(doc.problems_json()) as unknown[]).length };
  });
}

async function openTab(page: Page, name: 'materials' | 'validation'): Promise<void> {
  await page.locator(`[data-testid=tab-${name}]`).click();
  await expect(page.locator(`[data-testid=${name}]`)).toBeVisible();
}

/** trueSpace 5 style ASCII cube (support/ts5.ts) with two hand edits that the reader and the
 *  converter report: a stray line inside Mat1 (skipped, at its line) and a face using material
 *  3 which the cube does not have (a structure problem, and grey in the view). */
function cubeWithWarnings(): DropFile {
  let text = new TextDecoder().decode(ts5File([200, 100, 0], [230, 120, 20]));
  text = text.replace('shader: phong', 'this line means nothing\nshader: phong');
  text = text.replace('Face verts 4 flags 0 mat 0', 'Face verts 4 flags 0 mat 3');
  return { name: 'cube-edited.cob', bytes: new TextEncoder().encode(text) };
}

test('the validation panel shows the validator finding no errors in the GLB made of a corpus file', async ({ page }) => {
  await openViewer(page);
  await dropFiles(page, fromCorpus('molecule.cob'));
  await settled(page);
  await openTab(page, 'validation');
  const panel = page.locator('[data-testid=validation]');
  const summary = panel.locator('[data-testid=validator-summary]');
  await expect(summary).toHaveAttribute('data-errors', '0');
  await expect(summary).toHaveAttribute('data-warnings', '0');
  await expect(summary).toContainText(/^0 errors, 0 warnings, \d+ infos?, \d+ hints?/);
  await expect(summary).toContainText(/validator 2\.0\.0/);
  const expected = codecFindings(fromCorpus('molecule.cob')[0]!);
  expect(expected.problems, 'the corpus molecule has no structure problems').toBe(0);
  await expect(panel.locator('[data-testid=no-problems]')).toBeVisible();
  await expect(panel.locator('[data-testid=our-warning]')).toHaveCount(expected.warnings.length);
});

test('the validator is loaded and run only once its tab is shown', async ({ page }) => {
  // Every script the page and its workers fetch, by whether it is the validator's (which names
  // its issue codes, such as ACCESSOR_MIN_MISMATCH).
  const scripts: Promise<boolean>[] = [];
  page.on('response', (response) => {
    if (new URL(response.url()).pathname.endsWith('.js')) scripts.push(response.text().then((text) => text.includes('ACCESSOR_MIN_MISMATCH')));
  });
  const validatorLoads = async () => (await Promise.all(scripts)).filter(Boolean).length;
  await openViewer(page);
  const panel = page.locator('[data-testid=validation]');
  // The sample's inspection is done (its materials are listed), without the validator.
  await expect(page.locator('[data-testid=materials] [data-testid=material]')).not.toHaveCount(0);
  await page.waitForTimeout(500);
  expect(await validatorLoads(), 'validator scripts fetched before its tab is shown').toBe(0);
  await expect(panel).toHaveAttribute('data-state', 'loading');
  await openTab(page, 'validation');
  await expect(panel.locator('[data-testid=validator-summary]')).toHaveAttribute('data-errors', '0');
  expect(await validatorLoads()).toBe(1);
  // A model opened while the tab is shown is validated unasked.
  await dropFiles(page, fromCorpus('molecule.cob'));
  await settled(page);
  await expect(panel.locator('[data-testid=validator-summary]')).toHaveAttribute('data-errors', '0');
  await expect(panel).not.toContainText('Validating');
});

test('a file without warnings or problems says so in the validation panel', async ({ page }) => {
  // The sample is made by the codec itself: nothing to say about it.
  await openViewer(page);
  await openTab(page, 'validation');
  const panel = page.locator('[data-testid=validation]');
  await expect(panel).toHaveAttribute('data-state', 'clean');
  await expect(panel).toContainText('No problems and no warnings');
  await expect(panel.locator('[data-testid=no-warnings]')).toBeVisible();
  await expect(panel.locator('[data-testid=no-problems]')).toBeVisible();
});

test('the validation panel lists our warnings and structure problems with their places beside the validator', async ({ page }) => {
  const file = cubeWithWarnings();
  const expected = codecFindings(file);
  expect(expected.warnings, 'the hand edits give warnings').toEqual(expect.arrayContaining(['missing-material', 'missing-texture']));
  expect(expected.problems).toBeGreaterThan(0);
  await openViewer(page);
  await dropFiles(page, [file]);
  await settled(page);
  await openTab(page, 'validation');
  const panel = page.locator('[data-testid=validation]');
  await expect(panel.locator('[data-testid=validator-summary]')).toHaveAttribute('data-errors', '0');
  await expect(panel).toHaveAttribute('data-state', 'issues');
  const warnings = panel.locator('[data-testid=our-warning]');
  await expect(warnings).toHaveCount(expected.warnings.length);
  expect(await warnings.evaluateAll((items) => items.map((i) => (i as HTMLElement).dataset.code))).toEqual(expected.warnings);
  // Each warning of this ASCII file names its chunk and line.
  for (const code of ['missing-material', 'missing-texture']) {
    await expect(panel.locator(`[data-testid=our-warning][data-code=${code}]`).first().locator('[data-testid=place]'))
      .toHaveText(/chunk (PolH|Mat1) #\d+, line \d+/);
  }
  const problems = panel.locator('[data-testid=our-problem]');
  await expect(problems).toHaveCount(expected.problems);
  await expect(problems.first()).toContainText('material 3');
  await expect(problems.first().locator('[data-testid=place]')).toHaveText(/chunk PolH #1001, line \d+/);
});

test('the materials list shows each material of a corpus file with its colour and the object using it', async ({ page }) => {
  const molecule = fromCorpus('molecule.cob')[0]!;
  const expected = glbMaterials(molecule).materials.map((m) => m.name);
  expect(expected.length).toBeGreaterThanOrEqual(4);
  await openViewer(page);
  await dropFiles(page, [molecule]);
  await settled(page);
  await openTab(page, 'materials');
  const items = page.locator('[data-testid=materials] [data-testid=material]');
  await expect(items).toHaveCount(expected.length);
  expect(await items.evaluateAll((list) => list.map((i) => (i as HTMLElement).dataset.name))).toEqual(expected);
  // Four differently coloured atoms: at least two swatches differ.
  const colours = await items.locator('[data-testid=material-colour]').evaluateAll((list) => list.map((s) => getComputedStyle(s).backgroundColor));
  expect(new Set(colours).size).toBeGreaterThan(1);
  const first = items.first();
  await expect(first.locator('[data-testid=material-users]')).toContainText(/used by \S/);
  // Its user is a button that selects the object's chunk.
  await first.locator('[data-testid=material-users] button').first().click();
  await expect(page.locator('[data-testid=chunk-tree] [aria-selected=true]')).toHaveAttribute('data-type', 'PolH');
  await expect(page.locator('#details')).toBeVisible();
});

test('a textured material shows its texture once the image is dropped, and names it while it is missing', async ({ page }) => {
  const file = { name: 'cube.cob', bytes: ts5File([200, 100, 0], [230, 120, 20]) };
  await openViewer(page);
  await dropFiles(page, [file]);
  await settled(page);
  await openTab(page, 'materials');
  const material = page.locator('[data-testid=materials] [data-testid=material]');
  await expect(material).toHaveCount(1);
  await expect(material.locator('[data-testid=material-missing]')).toHaveText(/tech01\.bmp not found/);
  await expect(material.locator('[data-testid=material-texture]')).toHaveCount(0);

  await dropFiles(page, [file, { name: 'tech01.bmp', bytes: bmp([20, 160, 60]) }]);
  await settled(page);
  await openTab(page, 'materials');
  await expect(material.locator('[data-testid=material-missing]')).toHaveCount(0);
  const picture = material.locator('[data-testid=material-texture]');
  await expect(picture).toBeVisible();
  // The thumbnail is the dropped image (as embedded in the GLB): green.
  const rgb = await picture.evaluate(async (img: HTMLImageElement) => {
    await img.decode();
    const canvas = new OffscreenCanvas(img.naturalWidth, img.naturalHeight);
    const context = canvas.getContext('2d')!;
    context.drawImage(img, 0, 0);
    return Array.from(context.getImageData(img.naturalWidth >> 1, img.naturalHeight >> 1, 1, 1).data.slice(0, 3));
  });
  expect(rgb[1]!).toBeGreaterThan(rgb[0]! + 60);
  await expect(material).toContainText('tech01.bmp');
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });

  test('the materials and validation tabs are in the drawer, reachable by touch', async ({ page }) => {
    await openViewer(page);
    await dropFiles(page, fromCorpus('molecule.cob'));
    await settled(page);
    await page.locator('[data-testid=sidebar-toggle]').tap();
    for (const name of ['materials', 'validation'] as const) {
      const tab = page.locator(`[data-testid=tab-${name}]`);
      await expect(tab).toBeInViewport({ ratio: 1 });
      await tab.tap();
      const panel = page.locator(`[data-testid=${name}]`);
      await expect(panel).toBeInViewport();
      const first = panel.locator(name === 'materials' ? '[data-testid=material]' : '[data-testid=validator-summary]').first();
      await first.scrollIntoViewIfNeeded();
      await expect(first).toBeInViewport({ ratio: 1 });
    }
  });
});

test('a GLB over the size limit is validated when the button asks for it', async ({ page }) => {
  // ?validatelimit lowers the limit (16 MB) so that a corpus file is over it.
  await openViewer(page, '?validatelimit=1000');
  await dropFiles(page, fromCorpus('molecule.cob'));
  await settled(page);
  await openTab(page, 'validation');
  const panel = page.locator('[data-testid=validation]');
  await expect(panel).toContainText('The GLB is big: the validator runs when asked.');
  await expect(panel.locator('[data-testid=validator-summary]')).toHaveCount(0);
  // The materials came all the same.
  await expect(page.locator('[data-testid=materials] [data-testid=material]')).not.toHaveCount(0);
  await panel.locator('[data-testid=validate-now]').click();
  await expect(panel.locator('[data-testid=validator-summary]')).toHaveAttribute('data-errors', '0');
});
