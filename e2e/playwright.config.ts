// Playwright over the built site (web/dist) in Debian's chromium-headless-shell (why:
// scripts/browser.mjs; COBWEB_CHROMIUM=/usr/bin/chromium runs the full browser). The config
// starts its own static server on a free port; workers inherit the port through the environment.
import { execFileSync } from 'node:child_process';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { defineConfig } from '@playwright/test';
import { CHROMIUM } from '../scripts/browser.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const repo = resolve(here, '..');

function freePort(): string {
  const script = "const s=require('net').createServer();s.listen(0,'127.0.0.1',()=>{process.stdout.write(String(s.address().port));s.close()})";
  return execFileSync(process.execPath, ['-e', script], { encoding: 'utf8' }).trim();
}

process.env.COBWEB_E2E_PORT ??= freePort();
const port = process.env.COBWEB_E2E_PORT;
const baseURL = `http://127.0.0.1:${port}/`;

const LAUNCH = {
  executablePath: CHROMIUM,
  args: ['--no-sandbox', '--disable-quic', '--disable-background-networking', '--disable-component-update',
    '--disable-sync', '--no-first-run', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
};
const STRESS = ['**/stress.spec.ts', '**/memory-cap.spec.ts'];

export default defineConfig({
  testDir: here,
  testMatch: '**/*.spec.ts',
  outputDir: resolve(repo, 'test-results'),
  fullyParallel: true,
  workers: 2,
  retries: 0,
  timeout: 90_000,
  expect: { timeout: 30_000 },
  reporter: process.env.CI ? [['list'], ['github']] : [['list']],
  // The stress tests measure the main thread's longest task: on a 2-core machine a test beside
  // them would count in their tasks, so they run alone, one at a time, after the others.
  projects: [
    // Software compositing, as Chromium does where no GPU is usable, while WebGL still draws
    // through SwiftShader: compositing every frame through SwiftShader's GL as well cost the
    // suite a fifth of its time (two specs, 24 tests: 60-64 s against 52 s; all 103: 4.6 min
    // against 5.3-5.9). The stress tests keep GPU compositing: with software compositing each
    // frame is read back, and the main thread waits for SwiftShader to finish drawing it (a
    // 1.2 s task for the 300 MB file).
    { name: 'e2e', testIgnore: STRESS, use: { launchOptions: { ...LAUNCH, args: [...LAUNCH.args, '--disable-gpu-compositing'] } } },
    // Shaders compile in the background (KHR_parallel_shader_compile), as with a GPU's driver:
    // SwiftShader alone lacks it, and then each new material blocks a first frame for 100+ ms.
    { name: 'stress', testMatch: STRESS, dependencies: ['e2e'], workers: 1,
      use: { launchOptions: { ...LAUNCH, args: [...LAUNCH.args, '--enable-angle-features=enableParallelCompileAndLink'] } } },
  ],
  use: {
    baseURL,
    viewport: { width: 1024, height: 700 },
    // Most tests must not be served by a cache; the offline test turns the service worker on.
    serviceWorkers: 'block',
    acceptDownloads: true,
    launchOptions: LAUNCH,
  },
  webServer: {
    command: `npx vite preview --config web/vite.config.ts --host 127.0.0.1 --port ${port} --strictPort --bypass-lock`,
    cwd: repo,
    url: baseURL,
    reuseExistingServer: false,
    timeout: 60_000,
    stdout: 'ignore',
    stderr: 'pipe',
  },
});
