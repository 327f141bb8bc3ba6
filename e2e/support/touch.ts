// Touch gestures as a finger makes them: Chromium's own touch input through CDP (touch events
// and the pointer events the page listens to), with touch emulation on (hasTouch).
import type { CDPSession, Locator, Page } from '@playwright/test';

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

/** Sends one touch event; `at` (seconds since the epoch) is when the finger did it. Without
 *  `at`, Chromium stamps the event when CDP delivers it: each delivery waits for the page to
 *  take the last one, so on a loaded machine two quick taps are stamped 400+ ms apart (no
 *  longer a double tap) and a tap's press lasts long enough to be a long press (no click).
 *  A touchscreen stamps its events when the finger moves, however busy the page is. */
async function touch(page: Page, type: 'touchStart' | 'touchMove' | 'touchEnd', points: Point[], at?: number): Promise<void> {
  const cdp = await session(page);
  await cdp.send('Input.dispatchTouchEvent', {
    type,
    touchPoints: points.map((p, id) => ({ x: Math.round(p.x), y: Math.round(p.y), id, radiusX: 4, radiusY: 4, force: 1 })),
    ...(at === undefined ? {} : { timestamp: at }),
  });
}

/** A finger's quick tap at `at`, stamped as a touchscreen does: down, and up 40 ms later. */
export async function tapAt(page: Page, at: Point): Promise<void> {
  const start = Date.now() / 1000;
  await touch(page, 'touchStart', [at], start);
  await touch(page, 'touchEnd', [], start + 0.04);
}

/** A tap on the middle of `control` (scrolled into view first, as Playwright's tap does). */
export async function tapOn(page: Page, control: Locator): Promise<void> {
  await control.scrollIntoViewIfNeeded();
  const box = await control.boundingBox();
  if (!box) throw new Error(`nothing to tap: ${String(control)}`);
  await tapAt(page, { x: box.x + box.width / 2, y: box.y + box.height / 2 });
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

/** Two quick taps at one point, 120 ms apart as the touchscreen stamps them. */
export async function doubleTap(page: Page, at: Point): Promise<void> {
  const start = Date.now() / 1000;
  for (let i = 0; i < 2; i++) {
    await touch(page, 'touchStart', [at], start + i * 0.12);
    await touch(page, 'touchEnd', [], start + i * 0.12 + 0.04);
  }
}
