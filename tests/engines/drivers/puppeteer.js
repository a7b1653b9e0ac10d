// The driver interface (see ../driver.js) over puppeteer-core: Debian's Chromium over
// the Chrome DevTools Protocol, Debian's Firefox ESR over WebDriver BiDi.
import puppeteer from 'puppeteer-core';
import { CHROMIUM_ARGS } from '../local.js';


/** Collect console errors and uncaught errors of `page` (and of its workers) in `errors`. */
function watchErrors(page, errors) {
  page.on('console', (msg) => {
    if (msg.type() === 'error') errors.push(`console: ${msg.text()}`);
  });
  page.on('pageerror', (err) => errors.push(`pageerror: ${err.message ?? err}`));
  page.on('workercreated', (worker) => {
    if (typeof worker.on === 'function') {
      worker.on('console', (msg) => {
        if (msg.type() === 'error') errors.push(`worker console: ${msg.text()}`);
      });
    }
  });
}

/**
 * Launch `browser` ('chrome' for Chromium, 'firefox' for Firefox ESR) from
 * `executablePath` and return a driver; `onPid` receives the browser's pid (so that a
 * caller can end it if this process is killed).
 */
export async function launchPuppeteer({ engine, browser, executablePath, onPid }) {
  const b = await puppeteer.launch({
    browser,
    executablePath,
    headless: true,
    protocol: browser === 'firefox' ? 'webDriverBiDi' : 'cdp',
    args: browser === 'chrome' ? [...CHROMIUM_ARGS, '--no-sandbox'] : [],
    defaultViewport: { width: 1280, height: 900 },
  });
  const proc = b.process();
  if (proc && onPid) onPid(proc.pid);
  const page = await b.newPage();
  const errors = [];
  watchErrors(page, errors);
  const version = await b.version();

  return {
    engine,
    version,
    async errors() {
      return errors.slice();
    },
    async goto(url) {
      errors.length = 0;
      await page.goto(url, { waitUntil: 'load', timeout: 60_000 });
    },
    eval(fn, ...args) {
      return page.evaluate(fn, ...args);
    },
    async resize(width, height) {
      await page.setViewport({ width, height });
    },
    async click(selector) {
      await page.click(selector);
    },
    async typeInto(selector, text) {
      await page.focus(selector);
      await page.keyboard.down('Control');
      await page.keyboard.press('KeyA');
      await page.keyboard.up('Control');
      await page.keyboard.press('Backspace');
      await page.keyboard.type(String(text));
      await page.keyboard.press('Enter');
    },
    async drag(points, stepMs) {
      const [first, ...rest] = points;
      await page.mouse.move(first.x, first.y);
      await page.mouse.down();
      for (const p of rest) {
        await page.mouse.move(p.x, p.y);
        await new Promise((r) => setTimeout(r, stepMs));
      }
      await page.mouse.up();
    },
    async close() {
      await b.close();
    },
  };
}
