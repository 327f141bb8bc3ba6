// What the stress tests need: inputs written by the project's own writer (`cobweb synth-sphere`)
// into the test's temporary folder, the page's long tasks, and a drop of files from disk.
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { expect, type Page } from '@playwright/test';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../..');

/** Writes a UV sphere of `segments`×`rings` in `flavour` to `path` (a built CLI, else cargo's). */
export function synthSphere(path: string, segments: number, rings: number, flavour: 'ascii' | 'binary'): string {
  const args = ['synth-sphere', '--quiet', '--segments', String(segments), '--rings', String(rings), '--flavour', flavour, path];
  const built = ['release', 'debug'].map((p) => join(repo, 'rust/target', p, 'cobweb')).find((b) => existsSync(b));
  if (built) execFileSync(built, args, { stdio: 'inherit' });
  else execFileSync('cargo', ['run', '--quiet', '--release', '-p', 'cobweb-cli', '--', ...args], { cwd: join(repo, 'rust'), stdio: 'inherit' });
  return path;
}

/** Starts recording the main thread's long tasks (over 50 ms, what Chromium reports). */
export async function watchLongTasks(page: Page): Promise<void> {
  await page.evaluate(() => {
    const tasks: number[] = [];
    (window as unknown as { longTasks: number[] }).longTasks = tasks;
    new PerformanceObserver((list) => {
      for (const entry of list.getEntries()) tasks.push(Math.round(entry.duration));
    }).observe({ type: 'longtask' });
  });
}

/** The long tasks since `watchLongTasks`, longest first. */
export async function longTasks(page: Page): Promise<number[]> {
  return page.evaluate(() => [...(window as unknown as { longTasks: number[] }).longTasks].sort((a, b) => b - a));
}

/** A DataTransfer of `files` made in the page (before a measurement: building it is the test's
 *  work, not the page's), and its drop on the drop zone. */
export async function prepareDrop(page: Page, files: { name: string; bytes: Uint8Array }[]): Promise<() => Promise<void>> {
  const dataTransfer = await page.evaluateHandle((list) => {
    const dt = new DataTransfer();
    for (const { name, data } of list) dt.items.add(new File([Uint8Array.from(atob(data), (c) => c.charCodeAt(0))], name));
    return dt;
  }, files.map((f) => ({ name: f.name, data: Buffer.from(f.bytes).toString('base64') })));
  return () => page.dispatchEvent('[data-testid=drop-zone]', 'drop', { dataTransfer });
}

/** The longest main-thread task a responsive page may have (the 100 ms). A long task is
 *  wall time: on a machine whose cores other jobs hold, the page's tasks take longer than its
 *  work, so a loaded runner may set COBWEB_LONGEST_MS, visibly, in its environment. */
export const LONGEST_MS = Number(process.env.COBWEB_LONGEST_MS) || 100;

/** Fails with the long tasks seen if one of them blocked the page for longer than LONGEST_MS. */
export async function responsive(page: Page): Promise<void> {
  const tasks = await longTasks(page);
  expect(tasks[0] ?? 0, `no main-thread task over ${LONGEST_MS} ms (long tasks: ${tasks.join(', ') || 'none'})`).toBeLessThanOrEqual(LONGEST_MS);
}
