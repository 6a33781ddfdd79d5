import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['test/**/*.test.ts'],
    setupFiles: ['test/support/fastCheckSetup.ts'],
    // The browser tests start their own server and Chromium; give them room on a slow machine.
    hookTimeout: 120_000,
    testTimeout: 120_000,
  },
});
