// What the browser benchmarks share: the built site (web/dist) served by `vite preview` on a free
// port, and the browser the tests drive (scripts/browser.mjs) with SwiftShader. The server goes
// with the script however it ends.
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { CHROMIUM } from '../../scripts/browser.mjs';

export const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../..');

function freePort() {
  return new Promise((ok) => {
    const s = createServer();
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => ok(port));
    });
  });
}

/** Serves web/dist; resolves to the viewer's URL (with BENCH_QUERY added, e.g. `&upload=plain`)
 *  once it answers. */
export async function serveSite() {
  const port = await freePort();
  const server = spawn(resolve(repo, 'node_modules/.bin/vite'), ['preview', '--config', 'web/vite.config.ts', '--host', '127.0.0.1',
    '--port', String(port), '--strictPort', '--bypass-lock'], { cwd: repo, stdio: 'ignore' });
  server.unref(); // the script ends when its work does; the server with it
  process.on('exit', () => server.kill());
  const url = `http://127.0.0.1:${port}/?autoplay=0&timeout=600000${process.env.BENCH_QUERY ?? ''}`;
  for (let i = 0; i < 100; i++) {
    if (await fetch(url).then((r) => r.ok, () => false)) break;
    await new Promise((ok) => setTimeout(ok, 200));
  }
  return url;
}

export function launchBrowser() {
  return chromium.launch({
    executablePath: CHROMIUM,
    args: ['--no-sandbox', '--disable-quic', '--disable-background-networking', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
}
