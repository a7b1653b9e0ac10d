// The cross-engine suite in Debian's Chromium, driven by puppeteer-core over the Chrome
// DevTools Protocol.
import { engineSuite } from './suite.js';
import { launchPuppeteer } from './drivers/puppeteer.js';

engineSuite({
  engine: 'chromium',
  title: 'Chromium',
  launch: ({ onPid }) => launchPuppeteer({
    engine: 'chromium', browser: 'chrome', executablePath: process.env.CHROMIUM || '/usr/bin/chromium', onPid,
  }),
});
