import { fileURLToPath } from 'node:url';
import react from '@vitejs/plugin-react';
import { defineConfig, type Plugin } from 'vite';

const here = (path: string) => fileURLToPath(new URL(path, import.meta.url));

/**
 * The Content Security Policy of the built app: scripts and styles only from the app itself, no eval, no inline
 * script. (The dev server needs an inline script for hot reloading, so the policy is added to builds only.)
 */
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self'",
  "img-src 'self' blob: data:",
  "connect-src 'self'",
  "worker-src 'self' blob:",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');

/**
 * The policy as an HTTP header, where the app is served: with frame-ancestors 'none', so that no other site can
 * frame the editor (clickjacking). Browsers ignore frame-ancestors in a meta tag, which stays for static hosting.
 */
export const CONTENT_SECURITY_POLICY_HEADER = `${CONTENT_SECURITY_POLICY}; frame-ancestors 'none'`;

function contentSecurityPolicy(): Plugin {
  return {
    name: 'content-security-policy',
    apply: 'build',
    transformIndexHtml: () => [
      { tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY }, injectTo: 'head-prepend' },
    ],
  };
}

export default defineConfig({
  plugins: [react(), contentSecurityPolicy()],
  server: { host: '127.0.0.1', port: 5173 },
  preview: {
    host: '127.0.0.1',
    port: 4173,
    // X-Frame-Options for browsers that predate frame-ancestors.
    headers: { 'Content-Security-Policy': CONTENT_SECURITY_POLICY_HEADER, 'X-Frame-Options': 'DENY' },
  },
  // The example page imports the package by its name, as a page of its own would; here that is the source.
  resolve: {
    alias: [
      { find: /^animation-playground\/three$/, replacement: here('src/three/index.ts') },
      { find: /^animation-playground$/, replacement: here('src/index.ts') },
    ],
  },
  build: {
    outDir: 'dist/app',
    emptyOutDir: true,
    chunkSizeWarningLimit: 1500,
    modulePreload: { polyfill: false },
    rollupOptions: { input: { editor: here('index.html'), render: here('render.html'), embed: here('examples/embed/index.html') } },
  },
});
