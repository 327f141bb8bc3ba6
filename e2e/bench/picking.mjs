// Benchmark (not a test): how long a click in the view takes to find the object under it on the
// main thread (goal: under 16 ms on the 1M-triangle sphere, with the BVH of viewer/bvh.ts), and
// how long after the first frame the BVH is ready. Runs the built site (web/dist) in the tests'
// browser (scripts/browser.mjs); each click's pick is the page's own `cobweb:pick` measure.
//
//   node e2e/bench/picking.mjs [file.cob] [clicks]
//
// Without a file it writes the benchmark sphere (700×700 segments and rings, 978,600 triangles)
// with the project's writer, `cobweb synth-sphere`. BENCH_QUERY=&picking=plain measures three.js's
// own raycast instead. Prints one JSON line: {"file", "triangles", "picking", "bvhReadyMs",
// "pickMs": [...], "medianMs", "maxMs", "hits"}.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launchBrowser, repo, serveSite } from './site.mjs';

const [fileArg, clicksArg] = process.argv.slice(2);
const clicks = Number(clicksArg ?? 24);

function sphere() {
  const path = join(mkdtempSync(join(tmpdir(), 'cobweb-pick-')), 'sphere-700x700-binary.cob');
  const args = ['synth-sphere', '--segments', '700', '--rings', '700', '--flavour', 'binary', path];
  const built = ['release', 'debug'].map((p) => join(repo, 'rust/target', p, 'cobweb')).find((b) => existsSync(b));
  if (built) execFileSync(built, args, { stdio: 'inherit' });
  else execFileSync('cargo', ['run', '--quiet', '--release', '-p', 'cobweb-cli', '--', ...args], { cwd: join(repo, 'rust'), stdio: 'inherit' });
  return path;
}
const file = fileArg ?? sphere();

const url = await serveSite();
const browser = await launchBrowser();
let result;
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.state === 'ready', null, { timeout: 120_000 });
  await page.evaluate(() => performance.clearMarks());
  await page.setInputFiles('input[type=file]', file);
  await page.waitForFunction(() => document.body.dataset.state !== 'loading' && performance.getEntriesByName('cobweb:first-frame').length > 0,
    null, { timeout: 600_000 });
  const state = await page.evaluate(() => document.body.dataset.state);
  if (state !== 'ready') throw new Error(await page.locator('[data-testid=error]').textContent());
  const triangles = await page.locator('[data-stat=triangles]').textContent();
  // The BVH (unless ?picking=plain): built in its worker after the first frame.
  await page.waitForFunction(() => ['bvh', 'plain'].includes(document.querySelector('canvas')?.dataset.picking ?? ''), null, { timeout: 600_000 });
  const bvhReadyMs = await page.evaluate(() => performance.now() - performance.getEntriesByName('cobweb:first-frame')[0].startTime);
  const picking = await page.evaluate(() => document.querySelector('canvas').dataset.picking);
  await page.evaluate(() => performance.clearMeasures('cobweb:pick'));
  const box = await page.locator('canvas').boundingBox();
  const hits = [];
  for (let i = 0; i < clicks; i++) {
    // Points on a spiral over the middle of the view: most on the sphere, some beside it.
    const angle = i * 2.4;
    const r = (0.45 * (i + 1)) / clicks;
    await page.mouse.click(box.x + box.width * (0.5 + r * Math.cos(angle)), box.y + box.height * (0.5 + r * Math.sin(angle)));
    // Apart in time, so that no two clicks make a double click (which frames).
    await page.waitForTimeout(450);
    hits.push(await page.evaluate(() => document.querySelector('#selection-label')?.textContent ?? ''));
  }
  const pickMs = await page.evaluate(() => performance.getEntriesByName('cobweb:pick').map((m) => Math.round(m.duration * 100) / 100));
  const sorted = [...pickMs].sort((a, b) => a - b);
  result = {
    file, triangles, picking, bvhReadyMs: Math.round(bvhReadyMs), pickMs,
    medianMs: sorted[Math.floor(sorted.length / 2)] ?? null, maxMs: sorted.at(-1) ?? null,
    hits: hits.filter((h) => h !== '').length,
  };
} finally {
  await browser.close();
}
console.log(JSON.stringify(result));
