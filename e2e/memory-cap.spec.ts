// A file that runs the codec worker out of memory: the page says so for that file, replaces the
// worker, and the next file opens. V8's cap on a WASM memory is lowered for this file's browser
// so that a 28 MB sphere (written by the project's writer) exhausts it as a file of several GB
// would exhaust the real 4 GB: memory.grow fails inside the codec, a real out-of-memory. The cap,
// 1200 pages (75 MiB), holds the file and its decoded mesh (about 58 MB) but not its conversion
// (89 MB at the peak), with room for the converter to get leaner (at 1600 pages it fit once the
// converter needed 97 MB instead of 108).
import config from './playwright.config';
import { expect, fromCorpus, openViewer, settled, test } from './support/fixtures';
import { prepareDrop, responsive, synthSphere, watchLongTasks } from './support/stress';

const launch = config.projects?.find((p) => p.name === 'stress')?.use?.launchOptions ?? config.use?.launchOptions ?? {};
test.use({ launchOptions: { ...launch, args: [...(launch.args ?? []), '--js-flags=--wasm-max-mem-pages=1200'] } });

test('a file that runs the worker out of memory says so, and the next file opens', async ({ page }, info) => {
  test.setTimeout(120_000);
  const path = synthSphere(info.outputPath('sphere-700.cob'), 700, 700, 'binary');
  await openViewer(page);
  const next = await prepareDrop(page, fromCorpus('spider_6_6.cob'));
  await watchLongTasks(page);
  await page.setInputFiles('input[type=file]', path);
  await settled(page, 'error');
  const banner = page.locator('[data-testid=error]');
  await expect(banner).toHaveAttribute('data-code', 'out-of-memory');
  await expect(banner).toContainText('sphere-700.cob');
  await expect(banner).toContainText('ran out of memory');
  await next();
  await settled(page);
  await expect(banner).toBeHidden();
  await expect(page.locator('.file-name[data-file-name]')).toHaveText('spider_6_6.cob');
  await responsive(page);
});
