// `npm start`: set up what is missing, build, and serve the viewer (it opens on a built-in sample).
import { spawn } from 'node:child_process';
import { main, step } from './lib.mjs';
import { setupNodeInBackground, setupRust } from './setup.mjs';
import { buildSite, buildWasm } from './build.mjs';

main(async () => {
  setupRust();
  // npm's packages download while the WASM compiles.
  await buildWasm({ deps: setupNodeInBackground() });
  await buildSite();
  const port = process.env.PORT ?? '5173';
  step(`Serving the viewer at http://127.0.0.1:${port}/  (Ctrl+C to stop)`);
  const server = spawn('vite', ['preview', '--config', 'web/vite.config.ts', '--host', '127.0.0.1',
    '--port', port, '--strictPort'], { stdio: 'inherit' });
  await new Promise(() => server.on('exit', (code) => process.exit(code ?? 0)));
});
