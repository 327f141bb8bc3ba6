// A phone's drawer (the chunk tree and a chunk's details) lies over the lower part of the view,
// or on a phone on its side over the left part: while it is open the model is drawn whole in
// what the drawer leaves in sight, the same shape, clear of the stats and the thumbnail, and in
// the whole view again once it closes.
import type { Page } from '@playwright/test';
import { expect, openViewer, test } from './support/fixtures';
import { GRID, silhouetteOf, viewShot, type Silhouette } from './support/silhouette';
import { gesture } from './support/touch';

/** Where the model is drawn on the canvas now, in its pixels: the drawer hidden from the shot
 *  alone (it keeps its place, so the view keeps its framing). */
async function shapeNow(page: Page): Promise<Silhouette> {
  return silhouetteOf(page, [await viewShot(page, '#sidebar')]);
}

/** The silhouette once two shots in a row agree: on a loaded machine a shot just after the
 *  drawer opens or a gesture ends can still show the frame before (a cold `npm test` saw it). */
async function modelShape(page: Page): Promise<Silhouette> {
  let last = await shapeNow(page);
  for (let tries = 0; tries < 20; tries++) {
    const next = await shapeNow(page);
    if (JSON.stringify(next.box) === JSON.stringify(last.box)) return next;
    last = next;
  }
  throw new Error(`the view did not settle: last box ${JSON.stringify(last.box)}`);
}

async function modelBox(page: Page): Promise<Silhouette['box']> {
  return (await modelShape(page)).box;
}

/** A point of the canvas where the model is drawn: the middle of the silhouette's cell of
 *  model nearest its box's centre. */
function onTheModel({ box, cells }: Silhouette): { x: number; y: number } {
  let best = { d: Infinity, x: 0, y: 0 };
  cells.forEach((on, i) => {
    const [gx, gy] = [i % GRID, Math.floor(i / GRID)];
    const d = (gx - GRID / 2) ** 2 + (gy - GRID / 2) ** 2;
    if (on && d < best.d) best = { d, x: box.x + ((gx + 0.5) * box.width) / GRID, y: box.y + ((gy + 0.5) * box.height) / GRID };
  });
  return best;
}

for (const size of [{ name: 'upright', width: 390, height: 844 }, { name: 'on its side', width: 844, height: 390 }]) {
  test.describe(`a phone ${size.name}`, () => {
    test.use({ viewport: { width: size.width, height: size.height }, hasTouch: true, isMobile: true });

    test('with the drawer open the model is drawn whole beside it, and in the whole view once it closes', async ({ page }) => {
      await openViewer(page, '?autoplay=0');
      // The grid (wider than the model) would be part of the silhouette.
      const grid = page.locator('#btn-grid');
      await grid.evaluate((button) => (button as HTMLButtonElement).click());
      await expect(grid).toHaveAttribute('aria-pressed', 'false');
      const whole = await modelBox(page);
      expect(whole.width, 'the model is drawn').toBeGreaterThan(0);

      await page.locator('#btn-sidebar').tap();
      const drawer = page.locator('#sidebar');
      await expect(drawer).toBeVisible();
      // The view has been told what the drawer leaves (left top width height).
      const canvasElement = page.locator('canvas');
      await expect(canvasElement).toHaveAttribute('data-uncovered', /^\d+ \d+ \d+ \d+$/);
      // The stats and the thumbnail would cover the model in that strip: the drawer says more.
      await expect(page.locator('[data-testid=stats]')).toBeHidden();
      await expect(page.locator('#thumbnail')).toBeHidden();
      const canvas = (await page.locator('canvas').boundingBox())!;
      const over = (await drawer.boundingBox())!;
      // What the drawer leaves in sight, in the canvas's pixels: above it upright, right of it on its side.
      const free = size.width < size.height
        ? { x: 0, y: 0, width: canvas.width, height: over.y - canvas.y }
        : { x: over.x + over.width - canvas.x, y: 0, width: canvas.x + canvas.width - (over.x + over.width), height: canvas.height };
      const shape = await modelShape(page);
      const beside = shape.box;
      expect(beside.x, 'left edge in sight').toBeGreaterThanOrEqual(free.x);
      expect(beside.y, 'top edge in sight').toBeGreaterThanOrEqual(free.y);
      expect(beside.x + beside.width, 'right edge in sight').toBeLessThanOrEqual(free.x + free.width);
      expect(beside.y + beside.height, 'bottom edge in sight').toBeLessThanOrEqual(free.y + free.height);
      // The whole view's picture scaled to fit what is in sight and centred there: the model
      // as large in it, and where it was, as in the whole view.
      const scale = Math.min(free.width / canvas.width, free.height / canvas.height);
      expect(beside.width / (whole.width * scale), 'width scaled as the picture').toBeCloseTo(1, 1);
      expect(beside.height / (whole.height * scale), 'height scaled as the picture').toBeCloseTo(1, 1);
      const centre = (box: { x: number; width: number; y: number; height: number }) => [box.x + box.width / 2, box.y + box.height / 2];
      const [wx, wy] = centre(whole);
      const [bx, by] = centre(beside);
      const [fx, fy] = centre(free);
      expect(Math.abs(bx! - (fx! + (wx! - canvas.width / 2) * scale)), 'across, where it was').toBeLessThan(4);
      expect(Math.abs(by! - (fy! + (wy! - canvas.height / 2) * scale)), 'down, where it was').toBeLessThan(4);

      // A tap on the model there picks it: picking goes through the same projection.
      const point = onTheModel(shape);
      await page.touchscreen.tap(canvas.x + point.x, canvas.y + point.y);
      await expect(drawer.locator('[role=treeitem][aria-selected=true] > .row')).toContainText('PolH');
      // And one on nothing (the free part's lower left corner) lets go of it, and of its box.
      await page.touchscreen.tap(canvas.x + free.x + 4, canvas.y + free.y + free.height - 4);
      await expect(drawer.locator('[role=treeitem][aria-selected=true]')).toHaveCount(0);

      await page.locator('#btn-sidebar-close').tap();
      await expect(drawer).toBeHidden();
      await expect(canvasElement).toHaveAttribute('data-uncovered', '');
      await expect(page.locator('[data-testid=stats]')).toBeVisible();
      expect(await modelBox(page), 'drawn as before the drawer opened').toEqual(whole);

      // Two fingers moving together in the strip move the model with them, not slower (the
      // picture there is smaller than the view it was framed for).
      await page.locator('#btn-sidebar').tap();
      await expect(drawer).toBeVisible();
      await expect(canvasElement).toHaveAttribute('data-uncovered', /^\d+ \d+ \d+ \d+$/);
      const before = await modelBox(page);
      const at = { x: canvas.x + free.x + free.width / 2, y: canvas.y + free.y + free.height / 2 };
      const fingers = [{ x: at.x - 30, y: at.y }, { x: at.x + 30, y: at.y }];
      await gesture(page, fingers, fingers.map((p) => ({ x: p.x + 40, y: p.y })));
      const after = await modelBox(page);
      expect(Math.abs(after.x + after.width / 2 - (before.x + before.width / 2) - 40), 'moved as far as the fingers').toBeLessThan(8);
    });
  });
}
