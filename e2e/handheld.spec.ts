// Phones and tablets (touch, both colour schemes): the view takes most of the screen, every
// control is on screen or one menu tap away and works, a tap picks, a pinch zooms, a double tap
// frames, the drawer, the menu and the splitter work with the keyboard, and the models look the
// same as on a desktop (their silhouettes; the screenshots are kept with the test results).
import { writeFileSync } from 'node:fs';
import type { Browser, Locator, Page, TestInfo } from '@playwright/test';
import { corpusFile, TEXTURES } from './support/codec';
import { expect, openViewer, settled, test } from './support/fixtures';
import { aspect, overlap, silhouetteOf, viewShot } from './support/silhouette';
import { doubleTap, gesture, pinch, tapOn, type Point } from './support/touch';

interface Size {
  name: string;
  width: number;
  height: number;
}

type Scheme = 'light' | 'dark';
const PHONE: Size = { name: 'phone', width: 390, height: 844 };
const TABLET: Size = { name: 'tablet', width: 768, height: 1024 };
const PHONE_ON_ITS_SIDE: Size = { name: 'phone on its side', width: 844, height: 390 };
const TABLET_ON_ITS_SIDE: Size = { name: 'tablet on its side', width: 1024, height: 768 };
/** A phone and a tablet upright in both colour schemes; on their side (another layout, the same
 *  colours) in one each: the control walk and the silhouettes take 10-13 s a test, and the two
 *  left out took a tenth of the browser suite's time. The silhouettes are compared in every
 *  scheme given (the background they are cut from is the scheme's); the control walk, whose
 *  checks do not depend on colours, runs in the one named `walk`: light on the phone, dark on
 *  the tablet, so that each scheme is walked upright and on its side. */
const CASES: { size: Size; schemes: Scheme[]; walk: Scheme }[] = [
  { size: PHONE, schemes: ['light', 'dark'], walk: 'light' },
  { size: PHONE_ON_ITS_SIDE, schemes: ['dark'], walk: 'dark' },
  { size: TABLET, schemes: ['light', 'dark'], walk: 'dark' },
  { size: TABLET_ON_ITS_SIDE, schemes: ['light'], walk: 'light' },
];

function handheld(size: Size, colorScheme: Scheme): void {
  test.use({ viewport: { width: size.width, height: size.height }, hasTouch: true, isMobile: true, colorScheme });
}

interface Orbit {
  distance: number;
  position: [number, number, number];
  target: [number, number, number];
}

async function orbit(page: Page): Promise<Orbit> {
  // Two frames: OrbitControls has applied the last move by then.
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  return page.evaluate(() => (window as unknown as { cobwebOrbit: Orbit }).cobwebOrbit);
}

function apart(a: readonly number[], b: readonly number[]): number {
  return Math.hypot(...a.map((v, i) => v - b[i]!));
}

/** Makes `control` visible (opening the menu if it is in the menu) and checks that all of it is on screen. */
async function reach(page: Page, control: Locator): Promise<void> {
  const menu = page.locator('#btn-menu');
  if (!(await control.isVisible()) && (await menu.isVisible()) && (await menu.getAttribute('aria-expanded')) !== 'true') {
    // Right after a gesture on the view, a loaded machine sometimes leaves the menu closed after
    // this tap (1 run in 60 with the taps stamped as a touchscreen does, e2e/support/touch.ts;
    // the cause is not found yet): tap once more then.
    await expect(async () => {
      if ((await menu.getAttribute('aria-expanded')) !== 'true') await tapOn(page, menu);
      await expect(menu).toHaveAttribute('aria-expanded', 'true', { timeout: 2_000 });
    }).toPass({ timeout: 30_000 });
  }
  await expect(control).toBeVisible();
  await control.scrollIntoViewIfNeeded();
  await expect(control).toBeInViewport({ ratio: 1 });
}

async function tapToDownload(page: Page, control: Locator): Promise<{ name: string; size: number }> {
  await reach(page, control);
  const [file] = await Promise.all([page.waitForEvent('download'), control.tap()]);
  const { statSync } = await import('node:fs');
  return { name: file.suggestedFilename(), size: statSync(await file.path()).size };
}

async function canvasShare(page: Page, size: Size): Promise<number> {
  const box = (await page.locator('canvas').boundingBox())!;
  const visibleWidth = Math.min(box.x + box.width, size.width) - Math.max(box.x, 0);
  const visibleHeight = Math.min(box.y + box.height, size.height) - Math.max(box.y, 0);
  return (visibleWidth * visibleHeight) / (size.width * size.height);
}

async function canvasCenter(page: Page): Promise<Point> {
  const box = (await page.locator('canvas').boundingBox())!;
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

async function hideGridByTouch(page: Page): Promise<void> {
  const grid = page.locator('#btn-grid');
  if ((await grid.getAttribute('aria-pressed')) === 'true') {
    await reach(page, grid);
    await grid.tap();
  }
  await expect(grid).toHaveAttribute('aria-pressed', 'false');
}

/** The toolbar's controls (whatever it holds), the ones hidden on purpose (no second model, no animation) left out. */
function toolbarControls(page: Page): Locator {
  return page.locator('#toolbar').locator(':is(button, a, select, input[type=radio], label.button):not([hidden])');
}

for (const { size, schemes, walk } of CASES) {
  for (const scheme of schemes) {
    test.describe(`${size.name} ${size.width}×${size.height}, ${scheme}`, () => {
      handheld(size, scheme);

      if (scheme === walk) test('the view covers most of the screen and every control is on screen or one menu tap away, named and working', async ({ page }) => {
        test.slow();
        await openViewer(page, '?testhooks&autoplay=1');
        expect(await canvasShare(page, size), 'share of the screen the 3D view covers').toBeGreaterThanOrEqual(0.6);
        expect(await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth), 'no sideways overflow').toBeLessThanOrEqual(0);

        // Every control, whatever the toolbar holds, can be reached and has a name.
        const count = await toolbarControls(page).count();
        expect(count).toBeGreaterThanOrEqual(10);
        for (let i = 0; i < count; i++) {
          const control = toolbarControls(page).nth(i);
          await reach(page, control);
          const named = (await control.evaluate((e) => e.matches('label'))) ? control.locator('input') : control;
          await expect(named).toHaveAccessibleName(/\S/);
        }
        for (const control of [page.locator('[data-testid=sidebar-toggle]'), page.locator('#btn-menu')]) {
          if (await control.isVisible()) await expect(control).toHaveAccessibleName(/\S/);
        }
        if (await page.locator('#btn-menu').isVisible()) {
          await page.keyboard.press('Escape');
          await expect(page.locator('#btn-menu')).toHaveAttribute('aria-expanded', 'false');
        }

        // And each of them works.
        const wireframe = page.locator('#btn-wireframe');
        await reach(page, wireframe);
        await wireframe.tap();
        await expect(wireframe).toHaveAttribute('aria-pressed', 'true');
        await reach(page, wireframe);
        await wireframe.tap();
        await expect(wireframe).toHaveAttribute('aria-pressed', 'false');
        await hideGridByTouch(page);
        const background = page.locator('#btn-background');
        await reach(page, background);
        await background.tap();
        await expect(background).not.toHaveText('Background: theme');

        const framed = await orbit(page);
        const center = await canvasCenter(page);
        await gesture(page, [center], [{ x: center.x + 90, y: center.y + 30 }]);
        expect(apart((await orbit(page)).position, framed.position), 'one finger orbits').toBeGreaterThan(framed.distance * 0.05);
        const frame = page.locator('#btn-frame');
        // As with the menu (see reach): right after a gesture a loaded machine sometimes loses
        // this tap (a clean-clone CI run, 2026-12-15, tablet 1024×768); tap once more then.
        await expect(async () => {
          await reach(page, frame);
          await tapOn(page, frame);
          await expect.poll(async () => apart((await orbit(page)).position, framed.position), { timeout: 5_000 }).toBeLessThan(framed.distance * 1e-3);
        }).toPass({ timeout: 30_000 });

        const shot = await tapToDownload(page, page.locator('#btn-screenshot'));
        expect(shot.name).toBe('sample.png');
        expect(shot.size).toBeGreaterThan(2000);

        const ascii = page.locator('[data-testid=flavour-ascii]');
        await reach(page, ascii);
        await ascii.tap();
        await expect(ascii).toBeChecked();
        await expect(page.locator('[data-testid=download-cob]')).toContainText('ascii');
        // Every download the sample offers (the imported-model zip shows only for an import).
        const downloads = page.locator('#toolbar [data-testid^=download-]:not([hidden])');
        for (let i = 0; i < (await downloads.count()); i++) {
          const link = downloads.nth(i);
          await expect(link).not.toHaveAttribute('aria-disabled', 'true');
          const file = await tapToDownload(page, link);
          // sample.cob, sample.glb, …, and the OBJ's zip sample_obj.zip.
          expect(file.name, await link.getAttribute('data-testid') ?? '').toMatch(/^sample[._]/);
          expect(file.size).toBeGreaterThan(0);
        }

        // Opening: the system picker, for models and images, several at once.
        const open = page.locator('#toolbar label.button', { has: page.locator('#file-input') });
        await reach(page, open);
        const [chooser] = await Promise.all([page.waitForEvent('filechooser'), open.tap()]);
        expect(chooser.isMultiple()).toBe(true);
        const accept = (await page.locator('#file-input').getAttribute('accept')) ?? '';
        for (const kind of ['.cob', '.scn', '.jpg', '.png']) expect(accept).toContain(kind);
        await chooser.setFiles([corpusFile('dwarf.cob'), ...TEXTURES.map(corpusFile)]);
        await settled(page);
        await expect(page.locator('[data-testid=sidebar-toggle]')).toContainText('dwarf.cob');

        const play = page.locator('#btn-play');
        await reach(page, play);
        await expect(play).toHaveAttribute('aria-pressed', 'true');
        await play.tap();
        await expect(play).toHaveAttribute('aria-pressed', 'false');
        const list = page.locator('#model-list');
        await reach(page, list);
        await list.selectOption({ label: 'sample.cob' });
        await settled(page);
        await expect(page.locator('[data-testid=sidebar-toggle]')).toContainText('sample.cob');
        if (await page.locator('#btn-menu').isVisible()) {
          await page.keyboard.press('Escape');
          await expect(page.locator('#toolbar')).toBeHidden();
        }

        // The chunks and details: beside the view, or in the drawer behind the file button.
        const toggle = page.locator('[data-testid=sidebar-toggle]');
        const tree = page.locator('[role=tree][data-testid=chunk-tree]');
        if (!(await tree.isVisible())) {
          await reach(page, toggle);
          await toggle.tap();
          await expect(toggle).toHaveAttribute('aria-expanded', 'true');
        }
        await expect(tree).toBeVisible();
        const row = tree.locator('[data-testid=chunk][data-type=PolH] .row').first();
        await reach(page, row);
        await row.tap();
        await expect(tree.locator('[data-testid=chunk][data-type=PolH]').first()).toHaveAttribute('aria-selected', 'true');
        await expect(page.locator('#details')).toContainText('PolH');
        await expect(page.locator('#details')).toBeInViewport();
        // The drawer's own close button (a drawer along the side covers the file button).
        const close = page.locator('#btn-sidebar-close');
        const closer = (await close.isVisible()) ? close : toggle;
        await reach(page, closer);
        await closer.tap();
        await expect(toggle).toHaveAttribute('aria-expanded', 'false');
        await expect(tree).toBeHidden();
        // The canvas takes the freed width on the next layout and frame, not in the same task
        // (a warm run on a loaded machine read 0.62 right after the drawer closed).
        await expect.poll(() => canvasShare(page, size), { message: 'without the sidebar the view has the whole width' }).toBeGreaterThanOrEqual(0.75);
      });

      test('the sample and the dwarf have the same silhouettes as on a desktop', async ({ page, browser, problems }, testInfo) => {
        test.slow();
        const smalls = await renderModels(page, tapControl);
        const desktops = await desktopRenders(browser, testInfo, scheme, problems);
        for (const model of MODELS) {
          const small = smalls.get(model)!;
          const desktop = desktops.get(model)!;
          keep(testInfo, `${model}-${size.width}x${size.height}-${scheme}.png`, small.theme);
          keep(testInfo, `${model}-desktop-1024x700-${scheme}.png`, desktop.theme);
          const a = await silhouetteOf(page, small.shots);
          const b = await silhouetteOf(page, desktop.shots);
          expect(a.box.width * a.box.height, `${model} is drawn at ${size.name} size`).toBeGreaterThan(0.04 * size.width * size.height);
          expect(Math.abs(aspect(a) / aspect(b) - 1), `${model}: aspect ratio of the silhouette's box`).toBeLessThan(0.1);
          // A narrow view frames from farther away: less perspective, so not quite the same shape
          // (the sample on a phone: 0.79; an object left out of the view: about 0.64).
          expect(overlap(a, b), `${model}: overlap of the silhouettes scaled to the same box`).toBeGreaterThan(0.75);
        }
      });
    });
  }

  test.describe(`${size.name} ${size.width}×${size.height}, touch`, () => {
    handheld(size, size === PHONE ? 'dark' : 'light');

    test('a tap picks, a pinch zooms, two fingers pan, a double tap frames, and the page itself holds still', async ({ page }) => {
      await openViewer(page, '?testhooks');
      await hideGridByTouch(page);
      const center = await canvasCenter(page);
      // The sample's sphere sits in the middle of the framed view.
      await page.touchscreen.tap(center.x, center.y);
      const selected = page.locator('[data-testid=chunk][aria-selected=true]');
      await expect(selected).toHaveCount(1);
      await expect(selected).toHaveAttribute('data-type', /PolH|Grou/);
      // The file button says what was selected (the drawer may be closed).
      await expect(page.locator('[data-testid=sidebar-toggle] .selection')).toHaveText(/^(PolH|Grou)\b/);

      const picked = await selected.getAttribute('data-index');
      const framed = await orbit(page);
      await pinch(page, center, 60, 240);
      const closer = await orbit(page);
      expect(closer.distance, 'spreading two fingers moves the camera closer').toBeLessThan(framed.distance * 0.85);
      await pinch(page, center, 240, 80);
      const farther = await orbit(page);
      expect(farther.distance, 'closing them moves it back').toBeGreaterThan(closer.distance * 1.3);
      expect(apart(farther.target, framed.target), 'a pinch on the spot does not pan').toBeLessThan(framed.distance * 0.01);

      const pan: Point[] = [{ x: center.x - 50, y: center.y }, { x: center.x + 50, y: center.y }];
      await gesture(page, pan, pan.map((p) => ({ x: p.x + 80, y: p.y + 40 })));
      const panned = await orbit(page);
      expect(apart(panned.target, framed.target), 'two fingers moving together pan').toBeGreaterThan(framed.distance * 0.02);
      // None of the gestures was taken for a tap: the chunk picked first is still the one selected.
      await expect(selected).toHaveCount(1);
      await expect(selected).toHaveAttribute('data-index', picked!);

      // The page did not zoom or scroll under the gestures.
      const still = await page.evaluate(() => ({ scale: window.visualViewport?.scale ?? 1, x: window.scrollX, y: window.scrollY }));
      expect(still).toEqual({ scale: 1, x: 0, y: 0 });

      // A double tap on nothing frames the whole model again; on an object, that object.
      const box = (await page.locator('canvas').boundingBox())!;
      await doubleTap(page, { x: box.x + box.width * 0.04, y: box.y + box.height * 0.96 });
      await expect.poll(async () => apart((await orbit(page)).position, framed.position), 'the model framed again').toBeLessThan(framed.distance * 1e-3);
      await expect(selected).toHaveCount(0);
      await expect(page.locator('[data-testid=sidebar-toggle] .selection')).toHaveText('');
      await doubleTap(page, center);
      await expect(selected).toHaveAttribute('data-index', picked!);
      await expect.poll(async () => (await orbit(page)).distance, 'the sphere framed').toBeLessThan(framed.distance * 0.7);
    });
  });
}

async function tapControl(page: Page, control: Locator): Promise<void> {
  await reach(page, control);
  await control.tap();
}

async function clickControl(_page: Page, control: Locator): Promise<void> {
  await control.click();
}

interface Render {
  /** The view as the user sees it (the theme's background). */
  theme: Buffer;
  /** The same view on the theme's, the light and the dark background (for the silhouette). */
  shots: Buffer[];
}

/** The models the silhouettes compare: the sample, then the dwarf dropped on the same page. */
const MODELS = ['sample.cob', 'dwarf.cob'] as const;

/** Each of MODELS without the grid, on the theme's background and then on each other one; `use`
 *  presses a control. One page: the sample as the page opens, then the dwarf dropped on it. */
async function renderModels(page: Page, use: (page: Page, control: Locator) => Promise<void>): Promise<Map<string, Render>> {
  await openViewer(page, '?autoplay=0');
  const grid = page.locator('#btn-grid');
  await use(page, grid);
  await expect(grid).toHaveAttribute('aria-pressed', 'false');
  // The toolbar can wrap differently with each background's label: the view keeps its size.
  await page.locator('#viewport').evaluate((view) => {
    const { width, height } = view.getBoundingClientRect();
    Object.assign(view.style, { width: `${width}px`, height: `${height}px`, alignSelf: 'start' });
  });
  const background = page.locator('#btn-background');
  const renders = new Map<string, Render>();
  for (const model of MODELS) {
    if (model !== 'sample.cob') {
      // Back to the theme's background (the cycle goes on from dark), then the next model.
      await use(page, background);
      await expect(background).toHaveText('Background: theme');
      await page.setInputFiles('#file-input', corpusFile(model));
      await expect(page.locator('[data-file-name]').first()).toHaveText(model);
      await settled(page);
    }
    const theme = await viewShot(page);
    const shots = [theme];
    for (const next of ['light', 'dark']) {
      await use(page, background);
      await expect(background).toHaveText(`Background: ${next}`);
      shots.push(await viewShot(page));
    }
    renders.set(model, { theme, shots });
  }
  return renders;
}

// The desktop renders in a scheme are the same whichever handheld size they are compared with:
// each worker makes them once per scheme.
const desktopRendersByScheme = new Map<Scheme, Promise<Map<string, Render>>>();

/** MODELS in `colorScheme` at the desktop size (the config's default viewport). */
function desktopRenders(browser: Browser, testInfo: TestInfo, colorScheme: Scheme, problems: string[]): Promise<Map<string, Render>> {
  let renders = desktopRendersByScheme.get(colorScheme);
  if (!renders) {
    renders = freshDesktopRenders(browser, testInfo, colorScheme, problems);
    desktopRendersByScheme.set(colorScheme, renders);
    // Failed renders are not kept: the next test makes its own (and reports its own failure).
    renders.catch(() => desktopRendersByScheme.delete(colorScheme));
  }
  return renders;
}

async function freshDesktopRenders(browser: Browser, testInfo: TestInfo, colorScheme: Scheme, problems: string[]): Promise<Map<string, Render>> {
  const { baseURL } = testInfo.project.use;
  const context = await browser.newContext({ baseURL, serviceWorkers: 'block', viewport: { width: 1024, height: 700 }, colorScheme });
  try {
    const page = await context.newPage();
    page.on('pageerror', (error) => problems.push(`desktop page error: ${error.message}`));
    page.on('console', (message) => {
      if (message.type() === 'error') problems.push(`desktop console error: ${message.text()}`);
    });
    return await renderModels(page, clickControl);
  } finally {
    await context.close();
  }
}

function keep(testInfo: TestInfo, name: string, png: Buffer): void {
  const path = testInfo.outputPath(name);
  writeFileSync(path, png);
  void testInfo.attach(name, { path, contentType: 'image/png' });
}

test.describe('phone keyboard', () => {
  handheld(PHONE, 'dark');

  test('on a phone the drawer and the menu open with the keyboard, show their focus and close with Escape', async ({ page }) => {
    await openViewer(page);
    const toggle = page.locator('[data-testid=sidebar-toggle]');
    const menu = page.locator('#btn-menu');
    const focusRing = () => page.evaluate(() => {
      const style = getComputedStyle(document.activeElement!);
      return style.outlineStyle !== 'none' && parseFloat(style.outlineWidth) >= 2;
    });

    await page.keyboard.press('Tab');
    await expect(toggle).toBeFocused();
    expect(await focusRing(), 'the focus is visible').toBe(true);
    await page.keyboard.press('Enter');
    await expect(toggle).toHaveAttribute('aria-expanded', 'true');
    const tree = page.locator('[role=tree][data-testid=chunk-tree]');
    await expect(tree).toBeVisible();
    const first = tree.locator('[role=treeitem]').first();
    await expect(first).toBeFocused();
    await page.keyboard.press('ArrowDown');
    await expect(tree.locator('[role=treeitem]').nth(1)).toBeFocused();
    await expect(tree.locator('[role=treeitem]').nth(1)).toHaveAttribute('aria-selected', 'true');
    await expect(page.locator('#details')).not.toContainText('Select a chunk');
    await page.keyboard.press('Escape');
    await expect(tree).toBeHidden();
    await expect(toggle).toBeFocused();
    await expect(toggle).toHaveAttribute('aria-expanded', 'false');

    await page.keyboard.press('Tab');
    await expect(menu).toBeFocused();
    await page.keyboard.press('Enter');
    await expect(menu).toHaveAttribute('aria-expanded', 'true');
    const toolbar = page.locator('#toolbar');
    await expect(toolbar).toBeVisible();
    expect(await page.evaluate(() => document.getElementById('toolbar')!.contains(document.activeElement)), 'the focus is in the menu').toBe(true);
    expect(await focusRing()).toBe(true);
    // Tab walks the menu's controls to the wireframe toggle; Enter uses it and closes the menu.
    for (let i = 0; i < 20 && !(await page.locator('#btn-wireframe').evaluate((e) => e === document.activeElement)); i++) {
      await page.keyboard.press('Tab');
      await expect(toolbar).toBeVisible();
    }
    await expect(page.locator('#btn-wireframe')).toBeFocused();
    expect(await focusRing()).toBe(true);
    await page.keyboard.press('Enter');
    await expect(page.locator('#btn-wireframe')).toHaveAttribute('aria-pressed', 'true');
    await expect(toolbar).toBeHidden();
    await expect(menu).toBeFocused();
    await page.keyboard.press('Enter');
    await expect(toolbar).toBeVisible();
    await page.keyboard.press('Escape');
    await expect(toolbar).toBeHidden();
    await expect(menu).toBeFocused();
    await expect(menu).toHaveAttribute('aria-expanded', 'false');

    // A tap outside closes the menu too; opening the drawer closes it.
    await menu.tap();
    await expect(toolbar).toBeVisible();
    await toggle.tap();
    await expect(toolbar).toBeHidden();
    await expect(tree).toBeVisible();
    await page.locator('#btn-sidebar-close').tap();
    await expect(tree).toBeHidden();
  });
});

test.describe('phone banner', () => {
  handheld(PHONE, 'light');

  test('on a phone an error banner pushes the buttons down and the menu still opens under its button', async ({ page }) => {
    await openViewer(page);
    await page.setInputFiles('#file-input', { name: 'notes.cob', mimeType: 'application/octet-stream', buffer: Buffer.from('just some text, not Caligari at all\n') });
    await settled(page, 'error');
    const banner = (await page.locator('[data-testid=error]').boundingBox())!;
    const menu = page.locator('#btn-menu');
    const button = (await menu.boundingBox())!;
    expect(button.y, 'the menu button is below the banner').toBeGreaterThanOrEqual(banner.y + banner.height);
    await menu.tap();
    const panel = (await page.locator('#toolbar').boundingBox())!;
    expect(panel.y, 'the menu opens under its button').toBeGreaterThanOrEqual(button.y + button.height);
    expect(panel.y + panel.height, 'and ends on screen').toBeLessThanOrEqual(PHONE.height);
    await expect(page.locator('#btn-screenshot')).toBeInViewport({ ratio: 1 });
  });
});

test.describe('phone notes', () => {
  handheld(PHONE, 'dark');

  test('on a phone the missing textures and the warnings sit at the foot of the view, clear of its buttons, stats and each other', async ({ page }) => {
    await openViewer(page);
    // The damaged dwarf: its two textures are not dropped with it, and its repairs are warned of.
    await page.setInputFiles('#file-input', corpusFile('history/dwarf.broken-pre-a50b94d.cob'));
    await settled(page);
    const boxes: Record<string, string> = {
      'missing textures': '[data-testid=missing-textures]', warnings: '[data-testid=warnings]',
      'file button': '#btn-sidebar', 'menu button': '#btn-menu', stats: '[data-testid=stats]', thumbnail: '#thumbnail',
    };
    const at: Record<string, { x: number; y: number; width: number; height: number }> = {};
    for (const [name, selector] of Object.entries(boxes)) {
      await expect(page.locator(selector), name).toBeInViewport({ ratio: 1 });
      at[name] = (await page.locator(selector).boundingBox())!;
    }
    const names = Object.keys(at);
    for (const [i, a] of names.entries()) {
      for (const b of names.slice(i + 1)) {
        const p = at[a]!, q = at[b]!;
        const apart = p.x + p.width <= q.x || q.x + q.width <= p.x || p.y + p.height <= q.y || q.y + q.height <= p.y;
        expect(apart, `${a} and ${b} do not overlap`).toBe(true);
      }
    }
    await expect(page.locator('[data-testid=missing-textures] li')).toHaveText(['axe.jpg', 'dwarf.jpg']);
  });
});

test.describe('tablet splitter', () => {
  handheld(TABLET, 'light');

  test('on a tablet the sidebar is resized by a finger or the arrow keys and hidden with Enter', async ({ page }) => {
    await openViewer(page);
    const sidebar = page.locator('#sidebar');
    const splitter = page.locator('#splitter');
    const width = async () => (await sidebar.boundingBox())!.width;
    const start = await width();
    await expect(splitter).toHaveAccessibleName(/\S/);
    await expect(splitter).toHaveAttribute('aria-valuenow', String(Math.round(start)));

    await splitter.focus();
    await page.keyboard.press('ArrowRight');
    expect(await width()).toBeCloseTo(start + 16, 0);
    await expect(splitter).toHaveAttribute('aria-valuenow', String(Math.round(start + 16)));
    const box = (await splitter.boundingBox())!;
    const grip = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
    await gesture(page, [grip], [{ x: grip.x + 60, y: grip.y }]);
    await expect.poll(width).toBeGreaterThan(start + 16 + 50);
    const canvasBefore = (await page.locator('canvas').boundingBox())!.width;
    expect(canvasBefore + (await width())).toBeCloseTo(TABLET.width, -1);

    await splitter.focus();
    await page.keyboard.press('Enter');
    await expect(sidebar).toBeHidden();
    const toggle = page.locator('[data-testid=sidebar-toggle]');
    await expect(toggle).toBeFocused();
    await expect(toggle).toHaveAttribute('aria-expanded', 'false');
    await expect.poll(async () => (await page.locator('canvas').boundingBox())!.width).toBe(TABLET.width);
    await toggle.tap();
    await expect(sidebar).toBeVisible();
    await expect(toggle).toHaveAttribute('aria-expanded', 'true');
    expect(await width()).toBeGreaterThan(start + 16 + 50);

    // End: as wide as the view allows; a narrower window narrows it again.
    await splitter.focus();
    await page.keyboard.press('End');
    await expect.poll(width).toBeCloseTo(TABLET.width - 320, 0);
    await page.setViewportSize({ width: 730, height: TABLET.height });
    await expect.poll(width).toBeLessThanOrEqual(730 - 320);
    await expect.poll(async () => (await page.locator('canvas').boundingBox())!.width).toBeGreaterThanOrEqual(320);
  });
});
