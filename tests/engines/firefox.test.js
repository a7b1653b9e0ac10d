// The cross-engine suite in Debian's Firefox ESR, driven by puppeteer-core over WebDriver
// BiDi (Playwright's Firefox is a patched build; Debian's is not patched for it).
import { engineSuite } from './suite.js';
import { launchPuppeteer } from './drivers/puppeteer.js';

engineSuite({
  engine: 'firefox',
  title: 'Firefox ESR',
  launch: ({ onPid }) => launchPuppeteer({
    engine: 'firefox', browser: 'firefox', executablePath: process.env.FIREFOX || '/usr/bin/firefox-esr', onPid,
  }),
});
