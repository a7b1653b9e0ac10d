// End-to-end tests of Aeropad's hardening: the number fields enforce the key
// table's ranges; a worker that panics or hangs is replaced and the charts redrawn;
// hostile links are reported by key, use defaults, execute nothing and never hang;
// the Content-Security-Policy holds (no violation) while the page is used.
import { test, expect } from '@playwright/test';
import { readFile } from 'node:fs/promises';
import {
  watchErrors, renderSeq, waitForRender, openApp, sampleCanvas, expectChartsDrawn,
  downloadCsv, typeValue, waitIdle,
} from './helpers.js';

// Console errors the current test expects (each a RegExp); all others fail the test.
let errors;
let allowed;
test.beforeEach(async ({ page }) => {
  errors = watchErrors(page);
  allowed = [];
});
test.afterEach(async () => {
  const unexpected = errors.filter((e) => !allowed.some((re) => re.test(e)));
  expect(unexpected, 'no unexpected console errors').toEqual([]);
});

/** Values of every parameter's number field, by key. */
async function fieldValues(page) {
  return page.evaluate(() => Object.fromEntries(
    [...document.querySelectorAll('.param[data-key]')].map((row) => [
      row.dataset.key, row.querySelector('.param-number').value,
    ]),
  ));
}

test.describe('ranges', () => {
  test('a typed value outside the range is refused at the field and never computed', async ({ page }) => {
    await openApp(page);
    await waitIdle(page);
    const before = await sampleCanvas(page, 'chart-load');
    const seq = await renderSeq(page);
    const field = page.locator('#km-num');
    const err = page.locator('#km-err');

    await field.fill('5');
    await expect(err).toBeVisible();
    await expect(err).toHaveText('`km` = 5 N/m is outside the allowed range 10000 … 10000000 N/m.');
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    // Nothing was sent to the worker: a request would have set aria-busy synchronously.
    await expect(page.locator('#charts')).toHaveAttribute('aria-busy', 'false');
    await field.fill('20000000');
    await expect(err).toContainText('`km` = 20000000 N/m is outside the allowed range 10000 … 10000000 N/m');
    await field.fill('');
    await expect(err).toHaveText('`km`: enter a number in 10000 … 10000000 N/m.');
    await expect(page.locator('#charts')).toHaveAttribute('aria-busy', 'false');
    // Give a wrongly sent request time to come back: still no redraw, same pixels, same URL.
    await page.waitForTimeout(400);
    expect(await renderSeq(page)).toBe(seq);
    expect((await sampleCanvas(page, 'chart-load')).hash).toBe(before.hash);
    expect(await page.evaluate(() => location.search)).toBe('');
    // Leaving the field shows the value in force (the last valid one).
    await field.press('Enter');
    await expect(field).toHaveValue('180000');
    await expect(err).toBeHidden();
    await expect(field).not.toHaveAttribute('aria-invalid', 'true');

    // A valid value is computed and drawn.
    await typeValue(page, 'km', '250000');
    await waitForRender(page, seq);
    await waitIdle(page);
    await expect(page).toHaveURL(/\?km=250000$/);
    await expect(page.locator('#km')).toHaveValue('250000');
    expect((await sampleCanvas(page, 'chart-load')).hash).not.toBe(before.hash);
  });

  test('every slider and field stays inside the allowed range of its key', async ({ page }) => {
    await openApp(page);
    const rows = await page.evaluate(() => [...document.querySelectorAll('.param[data-key]')].map((row) => {
      const range = row.querySelector('.param-range');
      const num = row.querySelector('.param-number');
      return {
        key: row.dataset.key,
        rangeMin: Number(range.min), rangeMax: Number(range.max),
        min: Number(num.min), max: Number(num.max),
        hint: row.querySelector(`[id="${row.dataset.key}-range"]`).textContent,
      };
    }));
    expect(rows.length).toBeGreaterThan(20);
    for (const r of rows) {
      expect(r.min, r.key).toBeLessThan(r.max);
      expect(r.rangeMin, r.key).toBeGreaterThanOrEqual(r.min);
      expect(r.rangeMax, r.key).toBeLessThanOrEqual(r.max);
      expect(r.hint, r.key).toContain(`allowed ${r.min} to ${r.max}`);
    }
    // The slider cannot leave the table's range either: the browser clamps to min/max.
    const clamped = await page.evaluate(() => {
      const km = document.getElementById('km');
      km.value = '1e9';
      return Number(km.value) <= Number(document.getElementById('km-num').max);
    });
    expect(clamped).toBe(true);
  });
});

test.describe('worker failure', () => {
  // The panic is logged by the worker's panic hook on purpose.
  const PANIC_LOG = /aeropad test fault: the page asked the worker to panic/;

  test('a worker that panics is restarted and the charts are redrawn', async ({ page }) => {
    allowed = [PANIC_LOG];
    await page.addInitScript(() => { window.__aeropadTest = { faults: true }; });
    await openApp(page);
    await waitIdle(page);
    await expect(page.locator('body')).toHaveAttribute('data-worker-gen', '1');
    const seq = await renderSeq(page);

    await page.evaluate(() => window.__aeropadTest.panicWorker());
    const alert = page.locator('#worker-alert');
    await expect(alert).toBeVisible();
    await expect(alert).toHaveAttribute('role', 'alert');
    await expect(alert).toContainText('The model worker crashed (it panicked');
    await expect(alert).toContainText('the page asked the worker to panic');
    await expect(page.locator('body')).toHaveAttribute('data-worker-gen', '2');
    await waitForRender(page, seq);
    await expect(alert).toContainText('It was restarted and the charts redrawn.');
    await waitIdle(page);
    await expectChartsDrawn(page);
    expect(errors.some((e) => PANIC_LOG.test(e)), 'the panic was logged').toBe(true);

    // The new worker works; the next answer clears the alert.
    const seq2 = await renderSeq(page);
    await page.locator('#km').focus();
    await page.keyboard.press('ArrowRight');
    await waitForRender(page, seq2);
    await expect(alert).toBeHidden();
    await expect(page.locator('body')).toHaveAttribute('data-worker-gen', '2');
  });

  test('a worker that stops answering is replaced after the timeout', async ({ page }) => {
    await page.addInitScript(() => { window.__aeropadTest = { faults: true, workerTimeoutMs: 1500 }; });
    await openApp(page);
    await waitIdle(page);
    const seq = await renderSeq(page);
    const t0 = Date.now();

    // The worker spins for 60 s; a request is queued behind the hang.
    await page.evaluate(() => window.__aeropadTest.hangWorker(60_000));
    await expect(page.locator('#charts')).toHaveAttribute('aria-busy', 'true');
    const alert = page.locator('#worker-alert');
    await expect(alert).toContainText(/did not answer request \d+ within 1\.5 s \(it hung\)/);
    expect(Date.now() - t0).toBeGreaterThanOrEqual(1400);
    await expect(page.locator('body')).toHaveAttribute('data-worker-gen', '2');
    await waitForRender(page, seq);
    await expect(alert).toContainText('It was restarted and the charts redrawn.');
    await waitIdle(page);
    await expectChartsDrawn(page);
    expect(Date.now() - t0, 'recovered long before the hang would have ended').toBeLessThan(15_000);

    // The new worker answers normally.
    const seq2 = await renderSeq(page);
    await typeValue(page, 'xn', '-25');
    await waitForRender(page, seq2);
    await expect(alert).toBeHidden();
  });

  test('without the test hook there are no fault functions', async ({ page }) => {
    await page.addInitScript(() => { window.__aeropadTest = { faults: false }; });
    await openApp(page);
    expect(await page.evaluate(() => typeof window.__aeropadTest.panicWorker)).toBe('undefined');
    await page.goto('/?faults=true&debug_crash=1');
    await waitForRender(page, 0);
    // A link cannot switch them on: the query keys are only reported as unknown.
    expect(await page.evaluate(() => typeof window.__aeropadTest.panicWorker)).toBe('undefined');
    await expect(page.locator('#link-alerts [role="alert"]')).toHaveCount(2);
  });
});

test.describe('hostile links', () => {
  let defaults;
  let dialogs;
  test.beforeEach(async ({ page }) => {
    dialogs = [];
    page.on('dialog', async (d) => {
      dialogs.push(d.message());
      await d.dismiss();
    });
    if (!defaults) {
      await openApp(page);
      defaults = await fieldValues(page);
    }
  });
  test.afterEach(async () => {
    expect(dialogs, 'no dialog ever opens').toEqual([]);
  });

  /** Open a link, timing the first drawn charts; check what every hostile link must. */
  async function openHostile(page, path, { keys = [], changed = {} } = {}) {
    const t0 = Date.now();
    await page.goto(path);
    await waitForRender(page, 0);
    const firstDraw = Date.now() - t0;
    expect(firstDraw, `${path.slice(0, 80)}: first draw`).toBeLessThan(5_000);
    const alerts = page.locator('#link-alerts [role="alert"]');
    const n = await alerts.count();
    expect(n, 'at least one named alert').toBeGreaterThan(0);
    expect(n, 'a bounded number of alerts').toBeLessThanOrEqual(21);
    const text = (await alerts.allTextContents()).join('\n');
    for (const k of keys) expect(text, `alert names ${k}`).toContain(k);
    // Defaults everywhere except what the link set validly.
    expect(await fieldValues(page)).toEqual({ ...defaults, ...changed });
    // Nothing from the link became markup or ran.
    const dom = await page.evaluate(() => ({
      img: document.querySelector('img[src=x]') === null,
      scripts: [...document.scripts].map((s) => s.getAttribute('src')),
      alertElements: [...document.querySelectorAll('#link-alerts [role="alert"] *')]
        .map((e) => e.tagName).filter((t) => t !== 'BUTTON'),
      xss: window.__xss === undefined,
    }));
    expect(dom.img).toBe(true);
    expect(dom.scripts).toEqual(['watchdog.js', './boot.js']);
    expect(dom.alertElements, 'alerts hold text and a close button only').toEqual([]);
    expect(dom.xss).toBe(true);
    await expectChartsDrawn(page);
    return { alerts, text, firstDraw };
  }

  test('script and HTML in values and keys stay text', async ({ page }) => {
    const { text } = await openHostile(page, '/?km=<script>alert(1)</script>', { keys: ['km'] });
    expect(text).toContain('<script>alert(1)</script>');
    const html = await page.locator('#link-alerts').innerHTML();
    expect(html).toContain('&lt;script&gt;alert(1)&lt;/script&gt;');
    expect(html).not.toContain('<script');

    await openHostile(page, '/?<img src=x onerror=alert(1)>=1', { keys: ['<img src'] });
    await openHostile(page, '/?xn=%3Cimg%20src%3Dx%20onerror%3D%22window.__xss%3D1%22%3E&%3Csvg%20onload%3Dalert(1)%3E=2',
      { keys: ['xn', '<svg onload=alert(1)>'] });
    await openHostile(page, '/?preset=%3Cb%3Efig7%3C%2Fb%3E%22%27', { keys: ['preset', '<b>fig7</b>'] });
  });

  test('number syntax the table does not allow is named and the default kept', async ({ page }) => {
    const { alerts } = await openHostile(page, '/?km=1e400&ps=NaN&pa=Infinity&dn=0x10&dm=&v1=-0&xn=-0&mu=1,5&n=2.5',
      { keys: ['km', 'ps', 'pa', 'dn', 'dm', 'v1', 'mu', 'n'], changed: { xn: '0' } });
    await expect(alerts).toHaveCount(8);
    await expect(alerts.first()).toHaveText(/`km` must be finite/);
  });

  test('repeated keys, empty entries and percent-encoding garbage', async ({ page }) => {
    await openHostile(page, '/?xn=-25&xn=-30&km=200000&km=200000', { keys: ['xn', 'km'] });
    await openHostile(page, '/?&&=&km&=1&xn=&&', { keys: ['km', 'xn'] });
    await openHostile(page, '/?%=1&%zz=2&%E0%A4%A=3&km=%&xn=%2', { keys: ['%', '%zz', 'km', 'xn'] });
    // A valid entry among garbage is still taken.
    await openHostile(page, '/?%ff%fe=1&xn=-25&km=%%%', { keys: ['km'], changed: { xn: '-25' } });
  });

  test('a 100 kB query is bounded: 20 named alerts and a count of the rest', async ({ page }) => {
    // Python's http.server refuses request lines over 64 kB (as many servers do): serve
    // the page itself for this URL from dist/, the other files from the server.
    const html = await readFile('dist/index.html');
    await page.route((url) => url.search.length > 50_000, (route) =>
      route.fulfill({ status: 200, contentType: 'text/html; charset=utf-8', body: html }));
    const unit = 'km=1e400&zz=1&xn=%zz&<b>=<i>&ps=&';
    const query = unit.repeat(Math.ceil(100_000 / unit.length));
    expect(query.length).toBeGreaterThanOrEqual(100_000);
    const { alerts, firstDraw } = await openHostile(page, `/index.html?${query}`, { keys: ['km', 'zz', 'xn', 'ps'] });
    await expect(alerts).toHaveCount(21);
    await expect(alerts.last()).toHaveText(/^Link: and \d+ more problems, not listed/);
    const more = Number((await alerts.last().textContent()).match(/and (\d+) more/)[1]);
    // Every repetition of `zz` and `<b>` is an unknown key; km, xn, ps count once as repeated.
    expect(more).toBeGreaterThan(2 * (query.length / unit.length) - 30);
    expect(await page.evaluate(() => location.search.length)).toBeGreaterThan(100_000);
    expect(firstDraw).toBeLessThan(5_000);
    // The page keeps working.
    const seq = await renderSeq(page);
    await typeValue(page, 'km', '250000');
    await waitForRender(page, seq);
  });
});

test.describe('content security policy', () => {
  test('a strict CSP holds while the page loads and is used', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await page.addInitScript(() => {
      window.__cspViolations = [];
      document.addEventListener('securitypolicyviolation', (e) => {
        window.__cspViolations.push(`${e.violatedDirective} ${e.blockedURI} ${e.sourceFile}:${e.lineNumber}`);
      });
    });
    await openApp(page);
    const csp = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
    const directives = Object.fromEntries(csp.split(';').map((d) => d.trim().split(/\s+/)).map(([k, ...v]) => [k, v]));
    expect(directives['default-src']).toEqual(["'self'"]);
    expect(directives['script-src']).toEqual(["'self'", "'wasm-unsafe-eval'"]);
    expect(directives['style-src']).toEqual(["'self'"]);
    expect(directives['object-src']).toEqual(["'none'"]);
    expect(directives['base-uri']).toEqual(["'none'"]);
    expect(directives['worker-src']).toEqual(["'self'"]);
    for (const v of Object.values(directives).flat()) {
      expect(["'unsafe-inline'", "'unsafe-eval'"]).not.toContain(v);
    }
    // The served HTML has no inline script, no <style> and no style attribute.
    const served = await (await page.request.get('/index.html')).text();
    expect(served).not.toMatch(/<script(?![^>]*\bsrc=)[^>]*>/i);
    expect(served).not.toMatch(/<style[\s>]/i);
    expect(served).not.toMatch(/\sstyle\s*=/i);
    // The policy is the first thing in <head>, before any script or stylesheet.
    expect(served.indexOf('Content-Security-Policy')).toBeLessThan(served.indexOf('<link'));
    await expectChartsDrawn(page);

    // Use everything: sliders, presets, readout, exports, copy link.
    let seq = await renderSeq(page);
    await page.locator('#km').focus();
    await page.keyboard.press('ArrowRight');
    seq = await waitForRender(page, seq);
    await page.click('#preset-fig7');
    seq = await waitForRender(page, seq);
    const box = await page.locator('#chart-load').boundingBox();
    await page.locator('#chart-load').hover({ position: { x: box.width * 0.3, y: box.height * 0.4 } });
    await downloadCsv(page);
    const [png] = await Promise.all([page.waitForEvent('download'), page.click('#png-flow')]);
    expect(png.suggestedFilename()).toBe('aeropad-flow.png');
    await page.click('#copy-link');
    await expect(page.locator('#share-msg')).toHaveText('Link copied to the clipboard.');
    await page.locator('#advanced > summary').click();
    await typeValue(page, 'ps', '0.6');
    await waitIdle(page);
    expect(await page.evaluate(() => window.__cspViolations)).toEqual([]);

    // The policy is in force: an inline script inserted now is blocked and reported.
    allowed = [/Content Security Policy/];
    const ran = await page.evaluate(() => {
      const s = document.createElement('script');
      s.textContent = 'window.__inlineRan = true;';
      document.head.append(s);
      return window.__inlineRan === true;
    });
    expect(ran).toBe(false);
    await expect.poll(() => page.evaluate(() => window.__cspViolations.length)).toBe(1);
    expect((await page.evaluate(() => window.__cspViolations))[0]).toMatch(/^script-src/);
  });
});
