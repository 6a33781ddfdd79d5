import { type ChildProcess, spawn } from 'node:child_process';
import { existsSync } from 'node:fs';

/**
 * The browser and the served app for the end-to-end tests: Debian's Chromium (never a downloaded one), launched
 * as the command-line renderer launches it, and the built editor served by `vite preview`.
 */
export { CHROMIUM, CHROMIUM_FLAGS, launchChromium as launchBrowser } from '../../src/cli/chromium.js';

/** Serves dist/app (built by `npm run build`) and resolves with its address once it answers. */
export async function serveApp(port: number): Promise<{ url: string; stop: () => void }> {
  if (!existsSync('dist/app/index.html')) throw new Error('dist/app is missing: run npm run build (npm test does)');
  const server: ChildProcess = spawn(process.execPath, ['node_modules/vite/bin/vite.js', 'preview', '--port', String(port), '--strictPort'], {
    stdio: 'ignore',
  });
  const url = `http://127.0.0.1:${port}/`;
  let exit: string | null = null;
  server.on('exit', (code, signal) => (exit = `exited with ${signal ?? `code ${code}`} (is port ${port} in use?)`));
  // Up to 30 s: on a loaded two-core machine, with other test files starting browsers, startup can be slow.
  for (let i = 0; i < 300 && exit === null; i++) {
    try {
      if ((await fetch(url)).ok) return { url, stop: () => server.kill() };
    } catch {
      // not up yet
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  server.kill();
  throw new Error(`the app server did not start on ${url}${exit ? `: it ${exit}` : ' within 30 s'}`);
}
