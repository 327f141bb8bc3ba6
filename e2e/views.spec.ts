// The standard views and the projections: the number keys (Blender's numpad: 1 front, 3 right,
// 7 top, Shift for the opposite side, 5 the projection) and the toolbar's button and select
// turn the camera as asked, and framing fills the view in either projection.
import type { Page } from '@playwright/test';
import { dropFiles, expect, fromCorpus, hideGrid, openViewer, settled, test, viewPixels } from './support/fixtures';

interface Orbit {
  distance: number;
  position: [number, number, number];
  target: [number, number, number];
  projection: 'perspective' | 'orthographic';
  view: string | null;
  halfHeight: number;
}

async function orbit(page: Page): Promise<Orbit> {
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  return page.evaluate(() => (window as unknown as { cobwebOrbit: Orbit }).cobwebOrbit);
}

/** The unit vector from the target to the camera. */
function direction(o: Orbit): number[] {
  const d = o.position.map((p, i) => p - o.target[i]!);
  const length = Math.hypot(...d);
  return d.map((v) => v / length);
}

async function expectLookingFrom(page: Page, view: string, axis: [number, number, number]): Promise<void> {
  const o = await orbit(page);
  expect(o.view).toBe(view);
  const d = direction(o);
  d.forEach((v, i) => expect(v, `${view}: direction ${d.map((x) => x.toFixed(3))}`).toBeCloseTo(axis[i]!, 2));
  await expect(page.locator('canvas')).toHaveAttribute('data-view', view);
}

test('the number keys look at the model from the front, right and top, and Shift from the opposite sides', async ({ page }) => {
  await openViewer(page, '?testhooks');
  await page.locator('canvas').click({ position: { x: 5, y: 5 } });
  const before = await orbit(page);
  const cases: [string, string, [number, number, number]][] = [
    ['Digit1', 'front', [0, 0, 1]], ['Shift+Digit1', 'back', [0, 0, -1]],
    ['Digit3', 'right', [1, 0, 0]], ['Shift+Digit3', 'left', [-1, 0, 0]],
    ['Digit7', 'top', [0, 1, 0]], ['Shift+Digit7', 'bottom', [0, -1, 0]],
    ['Numpad1', 'front', [0, 0, 1]],
  ];
  for (const [key, view, axis] of cases) {
    await page.keyboard.press(key);
    await expectLookingFrom(page, view, axis);
    // The target and the distance stay: only the side changes.
    const o = await orbit(page);
    expect(o.distance).toBeCloseTo(before.distance, 3);
    o.target.forEach((v, i) => expect(v).toBeCloseTo(before.target[i]!, 5));
  }
});

test('5 and the toolbar button switch between perspective and orthographic, keeping the size on screen', async ({ page }) => {
  await openViewer(page, '?testhooks');
  await page.locator('canvas').click({ position: { x: 5, y: 5 } });
  const button = page.locator('[data-testid=projection]');
  await expect(button).toHaveAttribute('aria-pressed', 'false');
  const perspective = await orbit(page);
  expect(perspective.projection).toBe('perspective');

  await page.keyboard.press('Digit5');
  const ortho = await orbit(page);
  expect(ortho.projection).toBe('orthographic');
  await expect(page.locator('canvas')).toHaveAttribute('data-projection', 'orthographic');
  await expect(button).toHaveAttribute('aria-pressed', 'true');
  expect(ortho.halfHeight).toBeCloseTo(perspective.halfHeight, 3);
  direction(ortho).forEach((v, i) => expect(v).toBeCloseTo(direction(perspective)[i]!, 3));

  await button.click();
  const back = await orbit(page);
  expect(back.projection).toBe('perspective');
  await expect(page.locator('canvas')).toHaveAttribute('data-projection', 'perspective');
  expect(back.distance).toBeCloseTo(perspective.distance, 3);
});

test('in orthographic the standard views and framing keep the whole model in view', async ({ page }) => {
  await openViewer(page, '?testhooks');
  await dropFiles(page, fromCorpus('molecule.cob'));
  await settled(page);
  await hideGrid(page);
  await page.locator('canvas').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('Digit1');
  await page.keyboard.press('f');
  const seenInPerspective = await viewPixels(page);

  await page.keyboard.press('Digit5');
  await page.keyboard.press('f');
  const o = await orbit(page);
  expect(o.projection).toBe('orthographic');
  expect(o.view).toBe('front');
  const seenInOrtho = await viewPixels(page);
  expect(seenInOrtho.covered).toBeGreaterThan(0.02);
  // Framed alike: the model covers about as much of the view in both projections.
  const ratio = seenInOrtho.covered / seenInPerspective.covered;
  expect(ratio, `covered ${seenInOrtho.covered} vs ${seenInPerspective.covered}`).toBeGreaterThan(0.5);
  expect(ratio).toBeLessThan(2.5);

  // The view select does what the keys do.
  await page.locator('[data-testid=view-select]').selectOption('top');
  await expectLookingFrom(page, 'top', [0, 1, 0]);
  await expect(page.locator('[data-testid=view-select]')).toHaveValue('');
  const fromTop = await viewPixels(page);
  expect(fromTop.covered).toBeGreaterThan(0.02);
});

test('the view keys and the projection are named in the toolbar', async ({ page }) => {
  await openViewer(page);
  await expect(page.locator('[data-testid=view-select]')).toHaveAttribute('title', /1 front, 3 right, 7 top; Shift\+1.*5 toggles orthographic/);
  await expect(page.locator('[data-testid=projection]')).toHaveAttribute('title', /\(5\)/);
});
