import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { preview } from 'vite';
import { describe, expect, it } from 'vitest';

describe('served by vite preview, the app may not be framed', () => {
  it("sends its Content Security Policy as a header, with frame-ancestors 'none' and form-action 'none'", async () => {
    // The server as vite.config.ts sets it up, serving a stand-in for the built app.
    const app = mkdtempSync(join(tmpdir(), 'apg-serve-'));
    writeFileSync(join(app, 'index.html'), '<!doctype html><title>app</title>');
    const server = await preview({ configFile: 'vite.config.ts', build: { outDir: app }, preview: { port: 0, strictPort: false }, logLevel: 'silent' });
    try {
      const url = server.resolvedUrls!.local[0]!;
      for (const path of ['', 'assets/missing.js']) {
        const response = await fetch(`${url}${path}`);
        const policy = response.headers.get('content-security-policy') ?? '';
        expect(policy.split('; ')).toEqual(expect.arrayContaining(["frame-ancestors 'none'", "form-action 'none'", "script-src 'self'"]));
        expect(policy).not.toMatch(/unsafe-eval|unsafe-inline/);
        expect(response.headers.get('x-frame-options')).toBe('DENY');
      }
    } finally {
      await server.close();
    }
  });
});
