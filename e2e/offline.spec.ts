// Installable and offline: a web manifest with an icon, and a service worker that serves the
// whole viewer (WASM included) once the first visit is over.
import { expect, openViewer, settled, test } from './support/fixtures';

test.use({ serviceWorkers: 'allow' });

test('after the first visit the viewer works offline', async ({ page, context }) => {
  await openViewer(page);
  await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    if (!navigator.serviceWorker.controller) {
      await new Promise((resolve) => navigator.serviceWorker.addEventListener('controllerchange', resolve, { once: true }));
    }
  });
  await context.setOffline(true);
  await page.reload();
  await settled(page);
  await expect(page.locator('[data-testid=chunk]').first()).toBeVisible();
  await context.setOffline(false);
});

test('the web manifest names the app and has an icon', async ({ page }) => {
  await openViewer(page);
  const href = await page.locator('link[rel=manifest]').getAttribute('href');
  const manifest = await page.evaluate(async (url) => (await fetch(url!)).json() as Promise<{ name: string; start_url: string; icons: { src: string }[] }>, href);
  expect(manifest.name).toContain('cobweb');
  expect(manifest.icons.length).toBeGreaterThan(0);
  const status = await page.evaluate(async (src) => (await fetch(new URL(src, new URL('manifest.webmanifest', location.href)))).status, manifest.icons[0]!.src);
  expect(status).toBe(200);
});
