// Touch gestures as a finger makes them: Chromium's own touch input through CDP (touch events
// and the pointer events the page listens to), with touch emulation on (hasTouch).
import type { CDPSession, Page } from '@playwright/test';

export interface Point {
  x: number;
  y: number;
}

const sessions = new WeakMap<Page, CDPSession>();

async function session(page: Page): Promise<CDPSession> {
  let cdp = sessions.get(page);
  if (!cdp) {
    cdp = await page.context().newCDPSession(page);
    sessions.set(page, cdp);
  }
  return cdp;
}

async function touch(page: Page, type: 'touchStart' | 'touchMove' | 'touchEnd', points: Point[]): Promise<void> {
  const cdp = await session(page);
  await cdp.send('Input.dispatchTouchEvent', {
    type,
    touchPoints: points.map((p, id) => ({ x: Math.round(p.x), y: Math.round(p.y), id, radiusX: 4, radiusY: 4, force: 1 })),
  });
}

/** Fingers go down at `from`, move in `steps` steps to `to` (one point each) and lift. */
export async function gesture(page: Page, from: Point[], to: Point[], steps = 10): Promise<void> {
  await touch(page, 'touchStart', from);
  for (let step = 1; step <= steps; step++) {
    const t = step / steps;
    await touch(page, 'touchMove', from.map((p, i) => ({ x: p.x + (to[i]!.x - p.x) * t, y: p.y + (to[i]!.y - p.y) * t })));
    // A frame between moves, as a real finger gives (OrbitControls reads each move).
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(resolve)));
  }
  await touch(page, 'touchEnd', []);
}

/** Two fingers `gap` apart around `center` spread (or close) to `gapAfter` apart. */
export async function pinch(page: Page, center: Point, gap: number, gapAfter: number): Promise<void> {
  const at = (g: number): Point[] => [{ x: center.x - g / 2, y: center.y }, { x: center.x + g / 2, y: center.y }];
  await gesture(page, at(gap), at(gapAfter));
}

/** Two quick taps at one point (no round trip to the page between them). */
export async function doubleTap(page: Page, at: Point): Promise<void> {
  for (let i = 0; i < 2; i++) {
    await touch(page, 'touchStart', [at]);
    await touch(page, 'touchEnd', []);
  }
}
