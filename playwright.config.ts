// Playwright: browser tests in Debian's Chromium (software WebGL through SwiftShader).
import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from './scripts/chromium.mjs';

// PW_PORT lets two checkouts run their browser tests at once without sharing a server.
const port = Number(process.env.PW_PORT ?? 4174);

export default defineConfig({
  testDir: 'tests/browser',
  timeout: 90000,
  workers: 1,
  reporter: 'list',
  webServer: {
    command: `node_modules/.bin/vite preview --port ${port} --strictPort`,
    url: `http://127.0.0.1:${port}/`,
    reuseExistingServer: false,
    timeout: 60000,
  },
  use: {
    baseURL: `http://127.0.0.1:${port}/`,
    viewport: { width: 960, height: 600 },
    launchOptions: {
      executablePath: CHROMIUM_PATH,
      args: CHROMIUM_ARGS,
    },
  },
});
