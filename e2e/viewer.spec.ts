// Interaction: keyboard shortcuts, the tree's arrow keys, chunk details and hex, picking in the
// view, lighting, screenshots, and the content security policy.
import { readFileSync } from 'node:fs';
import { dropFiles, expect, fromCorpus, hideGrid, openViewer, settled, test, viewPixels } from './support/fixtures';

test('F, W and G frame the model, toggle wireframe and the grid', async ({ page }) => {
  await openViewer(page);
  await page.locator('canvas').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('w');
  await expect(page.locator('#btn-wireframe')).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press('g');
  await expect(page.locator('#btn-grid')).toHaveAttribute('aria-pressed', 'false');
  await page.keyboard.press('g');
  await expect(page.locator('#btn-grid')).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press('f');
  await page.keyboard.press('w');
  await expect(page.locator('#btn-wireframe')).toHaveAttribute('aria-pressed', 'false');
});

test('the chunk tree is an ARIA tree that the arrow keys walk', async ({ page }) => {
  await openViewer(page);
  const tree = page.locator('[role=tree][data-testid=chunk-tree]');
  await expect(tree).toBeVisible();
  const first = tree.locator('[role=treeitem]').first();
  await expect(first).toHaveAttribute('aria-expanded', 'true');
  await first.locator(':scope > .row').click();
  await expect(first).toHaveAttribute('aria-selected', 'true');
  await page.keyboard.press('ArrowDown');
  const second = tree.locator('[role=treeitem]').nth(1);
  await expect(second).toBeFocused();
  await expect(second).toHaveAttribute('aria-selected', 'true');
  await page.keyboard.press('ArrowLeft');
  await expect(first).toBeFocused();
  await page.keyboard.press('ArrowLeft');
  await expect(first).toHaveAttribute('aria-expanded', 'false');
  await expect(second).toBeHidden();
  await page.keyboard.press('ArrowRight');
  await expect(first).toHaveAttribute('aria-expanded', 'true');
  await page.keyboard.press('End');
  await expect(tree.locator('[role=treeitem]').last()).toBeFocused();
});

test('selecting a chunk shows its decoded fields and its bytes', async ({ page }) => {
  await openViewer(page);
  await dropFiles(page, fromCorpus('molecule.cob'));
  await settled(page);
  await page.locator('[data-testid=chunk][data-type=Mat1] .row').first().click();
  const details = page.locator('#details');
  await expect(details).toContainText('Mat1');
  await details.locator('summary').click();
  await expect(details.locator('pre')).toContainText('4d 61 74 31');
  await expect(page.locator('#thumbnail')).toBeVisible();
});

test('clicking an object in the view selects its chunk, and selecting a chunk outlines it', async ({ page }) => {
  await openViewer(page);
  await page.locator('#btn-grid').click();
  const box = (await page.locator('canvas').boundingBox())!;
  // The sample's sphere sits in the middle of the framed view.
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  const selected = page.locator('[data-testid=chunk][aria-selected=true]');
  await expect(selected).toHaveCount(1);
  await expect(selected).toHaveAttribute('data-type', /PolH|Grou/);
  await page.locator('[data-testid=chunk][data-type=PolH] .row').first().click();
  await expect(page.locator('[data-testid=chunk][data-type=PolH]').first()).toHaveAttribute('aria-selected', 'true');
});

test('the page carries a content security policy without unsafe-eval', async ({ page }) => {
  await openViewer(page);
  const csp = await page.locator('meta[http-equiv=Content-Security-Policy]').getAttribute('content');
  expect(csp).toContain("'wasm-unsafe-eval'");
  expect(csp).not.toContain("'unsafe-eval'");
  expect(csp).not.toContain("'unsafe-inline'");
});

test('with the room environment (PMREM) the sample is lit and drawn', async ({ page }) => {
  test.slow(); // prefiltering the environment takes seconds in a software renderer
  await openViewer(page, '?lighting=room');
  await expect(page.locator('canvas')).toHaveAttribute('data-lighting', 'room');
  await page.locator('#btn-grid').click();
  const { covered } = await viewPixels(page);
  expect(covered).toBeGreaterThan(0.01);
  await page.locator('#btn-background').click();
  await page.locator('#btn-background').click();
  await page.locator('#btn-background').click();
  await expect(page.locator('#btn-background')).toHaveText('Background: environment');
});

test('a software renderer draws without multisampling unless ?aa=1 asks for it', async ({ page }) => {
  // The suite runs on SwiftShader: the default is the software choice.
  await openViewer(page);
  await expect(page.locator('canvas')).toHaveAttribute('data-antialias', 'false');
  await hideGrid(page);
  const plain = await viewPixels(page);
  expect(plain.covered).toBeGreaterThan(0.01);
  await openViewer(page, '?aa=1');
  await expect(page.locator('canvas')).toHaveAttribute('data-antialias', 'true');
  await hideGrid(page);
  const smooth = await viewPixels(page);
  expect(Math.abs(smooth.covered - plain.covered), 'the same model in the same place').toBeLessThan(0.02);
});

test('the screenshot button downloads a PNG of the view', async ({ page }) => {
  await openViewer(page);
  const [file] = await Promise.all([page.waitForEvent('download'), page.locator('#btn-screenshot').click()]);
  expect(file.suggestedFilename()).toBe('sample.png');
  const bytes = readFileSync(await file.path());
  expect(bytes.subarray(0, 8).toString('hex')).toBe('89504e470d0a1a0a');
  expect(bytes.length).toBeGreaterThan(2000);
});

test('a model with animations plays them, and the button pauses them', async ({ page }) => {
  await openViewer(page, '?autoplay=1');
  await dropFiles(page, fromCorpus('dwarf.cob'));
  await settled(page);
  const play = page.locator('#btn-play');
  await expect(play).toBeVisible();
  await expect(play).toHaveAttribute('aria-pressed', 'true');
  const canvas = page.locator('canvas');
  const shot = async () => canvas.screenshot({ animations: 'allow' });
  const a = await shot();
  await page.waitForTimeout(700);
  const b = await shot();
  expect(a.equals(b), 'the view changes while the animation plays').toBe(false);
  await play.click();
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  await expect(play).toHaveText('Play');
  await page.waitForTimeout(200);
  const c = await shot();
  await page.waitForTimeout(700);
  const d = await shot();
  expect(c.equals(d), 'the view holds still when paused').toBe(true);
});

test('a model without animations has no play button', async ({ page }) => {
  await openViewer(page);
  await expect(page.locator('#btn-play')).toBeHidden();
});

test('the warnings over the view fold to their count and open again, and stay folded for the next file', async ({ page }) => {
  await openViewer(page);
  const box = page.locator('[data-testid=warnings]');
  const toggle = box.locator('#btn-warnings');
  const list = box.locator('#warnings');
  await expect(box).toBeHidden();
  // molecule_ascii.cob: three materials whose sizes a hand edit left stale.
  await dropFiles(page, fromCorpus('molecule_ascii.cob'));
  await settled(page);
  await expect(box.getByRole('heading')).toHaveText('3 warnings');
  await expect(list.locator('li')).toHaveCount(3);
  const open = (await box.boundingBox())!.height;

  await toggle.click();
  await expect(toggle).toHaveAttribute('aria-expanded', 'false');
  await expect(toggle).toHaveText('Show');
  await expect(list).toBeHidden();
  await expect(box.getByRole('heading')).toBeVisible();
  expect((await box.boundingBox())!.height, 'folded to its count line').toBeLessThan(Math.min(open, 40));

  // The damaged dwarf has warnings of its own: counted, still folded.
  await dropFiles(page, fromCorpus('history/dwarf.broken-pre-a50b94d.cob'));
  await settled(page);
  await expect(box.getByRole('heading')).not.toHaveText('3 warnings');
  await expect(box.getByRole('heading')).toHaveText(/^\d+ warnings$/);
  await expect(list).toBeHidden();

  await toggle.click();
  await expect(toggle).toHaveAttribute('aria-expanded', 'true');
  await expect(toggle).toHaveText('Hide');
  await expect(list.locator('li').first()).toBeVisible();
});
