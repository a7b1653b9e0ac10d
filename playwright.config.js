// Playwright runs the end-to-end tests (tests/e2e) in Debian's chromium, headless,
// against dist/ served by a plain static server, exactly as a user would open it.
// Build first: `trunk build --release` (scripts/e2e.sh does both).
import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS } from './tests/engines/local.js';

const PORT = Number(process.env.AEROPAD_E2E_PORT || 8080);

export default defineConfig({
  testDir: 'tests/e2e',
  // The benchmark is a separate script (scripts/web-bench.mjs), never a pass/fail test.
  testMatch: /.*\.spec\.js$/,
  timeout: 60_000,
  expect: { timeout: 15_000 },
  fullyParallel: false,
  workers: 1,
  retries: 0,
  forbidOnly: !!process.env.CI,
  reporter: process.env.CI ? [['list']] : [['list']],
  outputDir: 'test-results',
  use: {
    baseURL: `http://127.0.0.1:${PORT}`,
    headless: true,
    acceptDownloads: true,
    // Only tests/e2e/offline.spec.js's service-worker test allows them (test.use): a
    // service worker that serves from its cache would hide page.route() faults elsewhere.
    serviceWorkers: 'block',
    viewport: { width: 1280, height: 900 },
    launchOptions: {
      executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
      args: CHROMIUM_ARGS,
    },
    trace: 'off',
  },
  webServer: {
    command: `python3 -m http.server ${PORT} --bind 127.0.0.1 --directory dist`,
    url: `http://127.0.0.1:${PORT}/index.html`,
    reuseExistingServer: !process.env.CI,
    timeout: 20_000,
    stdout: 'ignore',
    stderr: 'ignore',
  },
});
