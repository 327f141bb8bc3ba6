// The viewer's build: a static site in web/dist that works from any static server at any
// sub-path (relative URLs), with the codec worker as an ES module and the WASM as an asset.
import { execFileSync } from 'node:child_process';
import { readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';

const root = fileURLToPath(new URL('.', import.meta.url));
const outDir = join(root, 'dist');

function listFiles(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    return entry.isDirectory() ? listFiles(path) : [path];
  });
}

/** Type-checks both realms (page: DOM; codec worker and service worker: WebWorker) before a build. */
function typecheck(): Plugin {
  return {
    name: 'cobweb-typecheck',
    apply: 'build',
    buildStart() {
      const tsc = join(root, '..', 'node_modules', 'typescript', 'bin', 'tsc');
      for (const project of ['tsconfig.json', 'tsconfig.worker.json']) {
        try {
          execFileSync(process.execPath, [tsc, '-p', join(root, project)], { stdio: 'pipe', encoding: 'utf8' });
        } catch (error) {
          const output = (error as { stdout?: string }).stdout ?? String(error);
          throw new Error(`type errors in web/${project}:\n${output}`);
        }
      }
    },
  };
}

/** Fills the service worker's precache list with every file of the finished site. */
function precacheManifest(): Plugin {
  return {
    name: 'cobweb-precache-manifest',
    apply: 'build',
    closeBundle() {
      const swPath = join(outDir, 'sw.js');
      const files = listFiles(outDir)
        .map((path) => relative(outDir, path).split('\\').join('/'))
        .filter((file) => file !== 'sw.js' && !file.endsWith('.map'));
      const list = ['./', ...files.map((file) => `./${file}`)];
      const version = files.filter((f) => f.startsWith('assets/')).sort().join('|');
      const code = readFileSync(swPath, 'utf8')
        .replace(/["'`]__PRECACHE_LIST__["'`]/, JSON.stringify(list))
        .replace(/["'`]__PRECACHE_VERSION__["'`]/, JSON.stringify(version));
      if (code.includes('__PRECACHE_')) throw new Error('sw.js: the precache placeholders were not filled in');
      writeFileSync(swPath, code);
    },
  };
}

export default defineConfig({
  root,
  base: './',
  publicDir: 'public',
  plugins: [typecheck(), precacheManifest()],
  worker: { format: 'es' },
  build: {
    outDir,
    emptyOutDir: true,
    target: 'es2022',
    assetsInlineLimit: 0,
    chunkSizeWarningLimit: 1500,
    rolldownOptions: {
      input: { main: join(root, 'index.html'), sw: join(root, 'src', 'sw.ts') },
      // The type check runs in buildStart and is meant to take its time.
      checks: { pluginTimings: false },
      output: {
        entryFileNames: (chunk) => (chunk.name === 'sw' ? 'sw.js' : 'assets/[name]-[hash].js'),
      },
    },
  },
  preview: { host: '127.0.0.1' },
});
