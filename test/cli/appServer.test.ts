import { mkdirSync, mkdtempSync, symlinkSync, writeFileSync } from 'node:fs';
import { connect } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { serveFolder } from '../../src/cli/appServer.js';

/** A raw HTTP request, as any local process may send one to the port: the status line of the answer. */
function rawRequest(url: string, target: string): Promise<string> {
  const { hostname, port } = new URL(url);
  return new Promise((resolve, reject) => {
    const socket = connect(Number(port), hostname, () => socket.write(`GET ${target} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n`));
    let answer = '';
    socket.on('data', (d) => (answer += d.toString()));
    socket.on('end', () => resolve(answer.split('\r\n')[0]!));
    socket.on('error', reject);
  });
}

describe("render's local server", () => {
  it('answers a request that is no path with 400 and goes on serving; never serves a link out of its folder', async () => {
    const root = mkdtempSync(join(tmpdir(), 'apg-served-'));
    mkdirSync(join(root, 'app'));
    writeFileSync(join(root, 'app', 'index.html'), '<!doctype html><title>app</title>');
    writeFileSync(join(root, 'secret.txt'), 'not for the page');
    symlinkSync(join(root, 'secret.txt'), join(root, 'app', 'leak.txt'));
    const server = await serveFolder(join(root, 'app'));
    try {
      expect(await rawRequest(server.url, '/%')).toBe('HTTP/1.1 400 Bad Request');
      expect(await rawRequest(server.url, 'http://a:99999/x')).toBe('HTTP/1.1 400 Bad Request');
      expect(await rawRequest(server.url, '/%E0%A4%A')).toBe('HTTP/1.1 400 Bad Request');
      expect(await rawRequest(server.url, '/leak.txt')).toBe('HTTP/1.1 403 Forbidden');
      expect(await rawRequest(server.url, '/../secret.txt')).toMatch(/^HTTP\/1.1 40[34]/);
      const page = await fetch(server.url);
      expect(page.status).toBe(200);
      expect(await page.text()).toContain('<title>app</title>');
      expect((await fetch(`${server.url}missing.js`)).status).toBe(404);
    } finally {
      await server.stop();
    }
  });
});
