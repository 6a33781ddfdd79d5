import { realpathSync } from 'node:fs';
import { readFile, realpath } from 'node:fs/promises';
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, join, normalize, sep } from 'node:path';

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.wasm': 'application/wasm',
  '.xml': 'application/xml',
};

/** The decoded path of a request's target, or null when it is none (a broken escape, a port out of range). */
function requestPath(target: string | undefined): string | null {
  try {
    return decodeURIComponent(new URL(target ?? '/', 'http://127.0.0.1').pathname);
  } catch {
    return null;
  }
}

/**
 * Serves the built app's folder on a free port of 127.0.0.1, for the headless browser of the renderer only: a page
 * from 127.0.0.1 is a secure context, where WebCodecs encodes video. Resolves with its address and a stop function.
 */
export async function serveFolder(root: string): Promise<{ url: string; stop: () => Promise<void> }> {
  // The folder as the kernel resolves it: a file is served only when its own real path lies inside.
  const inside = `${realpathSync.native(root).replace(/\/$/, '')}${sep}`;
  const server = createServer((request, response) => {
    // Any local process can reach the port: a request that is no path (GET /%, GET http://a:99999/x) is answered
    // 400 and the render goes on.
    const path = requestPath(request.url);
    if (path === null) {
      response.writeHead(400).end();
      return;
    }
    const file = normalize(join(root, path.endsWith('/') ? `${path}index.html` : path));
    realpath(file)
      .then((real) => {
        // Not out of the folder, by its text or through a symbolic link.
        if (!real.startsWith(inside)) return void response.writeHead(403).end();
        return readFile(real).then((body) => void response.writeHead(200, { 'Content-Type': TYPES[extname(real)] ?? 'application/octet-stream' }).end(body));
      })
      .catch(() => {
        if (!response.headersSent) response.writeHead(404).end();
      });
  });
  // A connection that breaks mid-request is the client's business, not the render's.
  server.on('clientError', (_error, socket) => socket.destroy());
  await new Promise<void>((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', resolve);
  });
  const { port } = server.address() as AddressInfo;
  return {
    url: `http://127.0.0.1:${port}/`,
    stop: () => new Promise((resolve) => server.close(() => resolve())),
  };
}
