// The classroom package. The single file aeropad-offline.html works from
// file:// alone; the hosted copy works offline after one visit (service worker); a page
// that cannot start says so in plain words; the phone layout shows the load chart and
// the k_m / x_n sliders on the first screen.
import { test, expect } from '@playwright/test';
import { copyFile, mkdtemp, readdir, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { pathToFileURL, fileURLToPath } from 'node:url';
import {
  CHART_IDS, expectChartsDrawn, renderSeq, sampleCanvas, waitForRender, waitIdle, watchErrors,
} from './helpers.js';

const dist = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..', 'dist');

/** Hashes of the four steady charts' pixels. */
async function chartHashes(page) {
  const out = [];
  for (const id of CHART_IDS) out.push((await sampleCanvas(page, id)).hash);
  return out;
}

/** One ArrowRight on #km and the redraw it causes. */
async function nudgeKm(page) {
  await waitIdle(page);
  const seq = await renderSeq(page);
  await page.locator('#km').focus();
  await page.keyboard.press('ArrowRight');
  await waitForRender(page, seq);
  await waitIdle(page);
}

test.describe('single offline file', () => {
  let dir;
  test.beforeEach(async () => {
    dir = await mkdtemp(path.join(tmpdir(), 'aeropad-offline-'));
    await copyFile(path.join(dist, 'aeropad-offline.html'), path.join(dir, 'aeropad-offline.html'));
  });
  test.afterEach(async () => {
    await rm(dir, { recursive: true, force: true });
  });

  test('aeropad-offline.html alone in a folder, opened from file://, draws and redraws', async ({ page }) => {
    expect(await readdir(dir)).toEqual(['aeropad-offline.html']);
    const errors = watchErrors(page);
    const requests = [];
    page.on('request', (req) => requests.push(req.url()));
    const url = pathToFileURL(path.join(dir, 'aeropad-offline.html')).href;
    await page.goto(url);
    await waitForRender(page, 0);
    await waitIdle(page);
    await expectChartsDrawn(page);
    await expect(page.locator('#boot-alert')).toBeHidden();
    await expect(page.locator('#offline-link')).toBeHidden();

    const before = await chartHashes(page);
    await nudgeKm(page);
    const after = await chartHashes(page);
    for (let i = 0; i < CHART_IDS.length; i++) {
      expect(after[i], `${CHART_IDS[i]} redrawn after #km moved`).not.toBe(before[i]);
    }
    await expect(page.locator('#km-num')).toHaveValue('181000');
    // Nothing but the file itself (and blob: URLs it made) was requested.
    const foreign = requests.filter((u) => u !== url && !u.startsWith('blob:') && !u.startsWith('data:'));
    expect(foreign).toEqual([]);
    expect(errors).toEqual([]);
  });

  test('the offline file keeps the strict CSP: hashes, no unsafe-inline', async () => {
    const html = await readFile(path.join(dir, 'aeropad-offline.html'), 'utf8');
    const csp = html.match(/<meta http-equiv="Content-Security-Policy" content="([^"]*)">/)[1];
    expect(csp).not.toContain('unsafe-inline');
    expect(csp).not.toContain("'unsafe-eval'");
    expect(csp).toMatch(/script-src 'sha256-[^']+' 'sha256-[^']+' 'wasm-unsafe-eval'/);
    expect(csp).toContain('worker-src blob:');
    // Every executed script is inline (no src) and classic (no type, or a data block).
    for (const tag of html.match(/<script[^>]*>/g)) {
      expect(tag).not.toMatch(/\bsrc=|type="module"/);
    }
  });
});

test.describe('a page that cannot start says so', () => {
  /** The plain boot message is shown saying `says`, and the status line stops loading. */
  async function bootAlert(page, says) {
    const alert = page.locator('#boot-alert');
    await expect(alert).toBeVisible();
    await expect(alert).toContainText(says);
    await expect(page.locator('#status')).not.toHaveText('Loading…');
    return alert;
  }

  test('dist/index.html opened from file:// shows the plain message', async ({ page }) => {
    await page.goto(pathToFileURL(path.join(dist, 'index.html')).href);
    const alert = await bootAlert(page, 'opened as a file');
    await expect(alert.locator('a[href="aeropad-offline.html"]')).toBeVisible();
    await expect(alert).toContainText('python3 -m http.server');
  });

  for (const [what, blocked, says] of [
    ['a page whose wasm cannot load', '**/*.wasm', 'WebAssembly could not be loaded'],
    ['a blocked boot module', '**/boot.js', 'start-up script'],
  ]) {
    test(`${what} shows the message`, async ({ page }) => {
      await page.route(blocked, (route) => route.abort());
      await page.goto('/');
      await bootAlert(page, says);
    });
  }
});

test.describe('service worker', () => {
  test.use({ serviceWorkers: 'allow' });

  test('after one visit the page reloads and draws with the network off', async ({ page, context }) => {
    // A cache of an older build, made on a page of the origin that registers no worker
    // (before this build's worker exists, so its activation must delete it; made after
    // the first visit instead, it raced the activation and could outlive it).
    await page.goto('/sw.js');
    await page.evaluate(() => caches.open('aeropad-0000000000000000').then((c) => c.put('/old', new Response('old'))));
    await page.goto('/');
    await waitForRender(page, 0);
    await page.waitForFunction(() => navigator.serviceWorker && navigator.serviceWorker.controller !== null);
    const sw = await (await context.request.get('/sw.js')).text();
    const build = sw.match(/const BUILD = "([0-9a-f]{16})";/)[1];
    await expect.poll(() => page.evaluate(() => caches.keys())).toEqual([`aeropad-${build}`]);

    await context.setOffline(true);
    await page.reload();
    await waitForRender(page, 0);
    await waitIdle(page);
    await expectChartsDrawn(page);
    await nudgeKm(page);
    await expect(page.locator('#boot-alert')).toBeHidden();
    // A link with a query (the state) also opens offline.
    await page.goto('/index.html?preset=fig11&load=120');
    await waitForRender(page, 0);
    await expect(page.locator('#load-num')).toHaveValue('120');
    await context.setOffline(false);
  });
});

test.describe('phone layout', () => {
  test.use({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true });

  test('at 390x844 #km, #xn and #chart-load lie inside the first viewport', async ({ page }) => {
    await page.goto('/');
    await waitForRender(page, 0);
    await waitIdle(page);
    for (const id of ['km', 'xn', 'chart-load']) {
      const box = await page.locator(`#${id}`).boundingBox();
      expect(box, `#${id} is laid out`).not.toBeNull();
      expect(box.y, `#${id} top`).toBeGreaterThanOrEqual(0);
      expect(box.y + box.height, `#${id} bottom`).toBeLessThanOrEqual(844);
      expect(box.x, `#${id} left`).toBeGreaterThanOrEqual(0);
      expect(box.x + box.width, `#${id} right`).toBeLessThanOrEqual(390);
    }
    await expectChartsDrawn(page);
  });
});
