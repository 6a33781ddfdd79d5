import { type ChildProcess, spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { type Browser, chromium } from 'playwright-core';

/**
 * The browser and the served app for the end-to-end tests: Debian's Chromium (never a downloaded one), launched
 * with the flags that keep it off the closed network, and the built editor served by `vite preview`.
 */
export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

/** Flags for headless Chromium here: software WebGL, and nothing that reaches for the network. */
export const CHROMIUM_FLAGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
];

export async function launchBrowser(): Promise<Browser> {
  if (!existsSync(CHROMIUM)) {
    throw new Error(`no Chromium at ${CHROMIUM}: install Debian's chromium (apt-get install chromium) or set CHROMIUM_PATH`);
  }
  return chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_FLAGS });
}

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
