// What a first visit shows before the page's wasm has arrived and answered.
// The parameter controls are in index.html (from the key table); a visit with no query
// shows the default page's four charts (web/preview/, drawn by the charts' own code from
// the page's first answer) behind the canvases, which cover them once drawn; on a phone
// the three below the load chart only once they come within half a screen. A link with
// a query (another state) fetches no preview. Nothing moves when the rest of the file
// arrives (on a phone, no first paint before the load chart's figure is parsed). The
// panels below the charts are laid out only when they come near, and all when printed.
import { test, expect } from '@playwright/test';
import http from 'node:http';
import path from 'node:path';
import { readFile } from 'node:fs/promises';
import { CHART_IDS, openApp, sampleCanvas, showCanvas, waitIdle } from './helpers.js';

const NAMES = ['load', 'flow', 'membrane', 'stiffness'];

/** Open `path` with the wasm never answered: the page as the slowest line shows it. */
async function openWithoutWasm(page, path) {
  const previews = [];
  page.on('response', (r) => {
    if (r.url().includes('/preview/')) previews.push([r.url().split('/preview/')[1], r.status()]);
  });
  await page.route(/\.wasm$/, () => {}); // never fulfilled
  await page.goto(path);
  return previews;
}

const backgrounds = (page) => page.evaluate(() =>
  [...document.querySelectorAll('.plot[data-preview]')].map((p) => getComputedStyle(p).backgroundImage));

test('a_first_visit_shows_the_controls_and_the_default_charts_before_the_wasm', async ({ page }) => {
  const previews = await openWithoutWasm(page, '/');
  await expect(page.locator('#km')).toHaveValue('180000');
  await expect(page.locator('#xn-num')).toHaveValue('-20');
  // Every control of the key table is there, whole: slider, field, reset, error line.
  const parts = await page.evaluate(() => [...document.querySelectorAll('.param[data-key]')].map((p) => {
    const k = p.dataset.key;
    return ['', '-num', '-reset', '-err'].every((s) => document.getElementById(k + s));
  }));
  expect(parts.length).toBeGreaterThan(20);
  expect(parts.every(Boolean)).toBe(true);
  await expect.poll(() => previews.length).toBe(4);
  expect(previews.map(([f, s]) => `${f} ${s}`).sort()).toEqual(NAMES.map((n) => `${n}-light.svg 200`).sort());
  const bg = await backgrounds(page);
  NAMES.forEach((n, i) => expect(bg[i]).toContain(`/preview/${n}-light.svg`));
  // The preview is drawn: its image has decoded at the box's size.
  const size = await page.evaluate(async () => {
    const img = new Image();
    img.src = 'preview/load-light.svg';
    await img.decode();
    return [img.naturalWidth, img.naturalHeight];
  });
  expect(size).toEqual([400, 330]);
  await expect(page.locator('#charts')).toHaveAttribute('aria-busy', 'true');
});

test('a_link_with_a_query_fetches_no_preview', async ({ page }) => {
  const previews = await openWithoutWasm(page, '/?km=150000');
  await expect(page.locator('#km')).toBeAttached();
  await page.waitForTimeout(500);
  expect(previews).toEqual([]);
  expect(await backgrounds(page)).toEqual(NAMES.map(() => 'none'));
});

test.describe('phone, dark', () => {
  test.use({ viewport: { width: 390, height: 844 }, colorScheme: 'dark' });
  test('a_phone_gets_the_flatter_load_preview_and_dark_ones_in_the_dark', async ({ page }) => {
    const previews = await openWithoutWasm(page, '/');
    await expect.poll(() => previews.length).toBe(1);
    expect(previews[0][0]).toBe('load-phone-dark.svg');
    // The three charts below are more than half a screen away: no preview until they
    // come near.
    await page.waitForTimeout(500);
    expect(previews).toHaveLength(1);
    expect((await backgrounds(page)).slice(1)).toEqual(['none', 'none', 'none']);
    await page.locator('.plot[data-preview="stiffness"]').scrollIntoViewIfNeeded();
    await expect.poll(() => previews.length).toBe(4);
    const bg = await backgrounds(page);
    expect(bg[0]).toContain('/preview/load-phone-dark.svg');
    expect(bg.slice(1).map((b) => b.split('/preview/')[1])).toEqual(['flow-dark.svg")', 'membrane-dark.svg")', 'stiffness-dark.svg")']);
  });
});

test.describe('phone, canvases far below', () => {
  test.use({ viewport: { width: 412, height: 823 } });
  const LAB = ['chart-step-gap', 'chart-step-p1', 'chart-step-x', 'chart-step-flow', 'schematic', 'chart-dynstiff'];
  const stale = (page) => page.evaluate(() =>
    [...document.querySelectorAll('canvas[data-stale]')].map((c) => c.id).sort());
  // In the page: print (`beforeprint`) and read the canvases in the same task, as the
  // browser prints the page once the handlers return. Which chart canvases are stale,
  // and which are laid out but blank (the design map draws on its own; the pressure map
  // is blank until its first field arrives: `data-field-seq` 0).
  const printNow = () => {
    window.dispatchEvent(new Event('beforeprint'));
    const blank = (c) => {
      const px = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      for (let i = 3; i < px.length; i += 4) if (px[i] !== 0) return false;
      return true;
    };
    const canvases = [...document.querySelectorAll('canvas:not(#chart-map)')];
    return {
      stale: canvases.filter((c) => c.hasAttribute('data-stale')).map((c) => c.id),
      blank: canvases.filter((c) => c.id !== 'chart-pressure' || c.dataset.fieldSeq !== '0')
        .filter((c) => c.width > 0 && c.getClientRects().length > 0 && blank(c)).map((c) => c.id),
    };
  };

  test('a_canvas_far_below_is_drawn_when_it_comes_near', async ({ page }) => {
    await openApp(page, '/');
    await waitIdle(page);
    // The first screen shows the load chart; the charts more than half a screen
    // below are not painted yet, and say so.
    await expect.poll(async () => {
      const now = await stale(page);
      return [...LAB, 'chart-stiffness'].every((id) => now.includes(id)) && !now.includes('chart-load');
    }).toBe(true);
    expect((await sampleCanvas(page, 'chart-load')).colours).toBeGreaterThan(12);
    // Scrolled to, each is drawn with the page's newest answer.
    const seq = await page.evaluate(() => document.body.dataset.curvesSeq);
    for (const id of ['chart-stiffness', ...LAB]) {
      const s = await sampleCanvas(page, id);
      expect(s.differingFraction, `${id} drawn pixels`).toBeGreaterThan(0.02);
    }
    expect(await page.evaluate(() => document.body.dataset.curvesSeq)).toBe(seq);
    // Scrolled back up, a new state redraws only what is near; the rest is stale again.
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.click('#preset-fig10');
    await expect(page.locator('#chart-step-gap')).toHaveAttribute('data-stale', '');
    await waitIdle(page);
    expect((await sampleCanvas(page, 'chart-step-gap')).differingFraction).toBeGreaterThan(0.02);
  });

  // Whether the browser skips rendering canvas `id` (its panel is `content-visibility:
  // auto` and far from the viewport).
  const skipped = (page, id) => page.evaluate((i) =>
    !document.getElementById(i).checkVisibility({ contentVisibilityAuto: true }), id);

  test('the_panels_below_are_laid_out_when_near_and_drawn_at_their_size', async ({ page }) => {
    await page.addInitScript(() => {
      window.__shifts = [];
      new PerformanceObserver((l) => { for (const e of l.getEntries()) window.__shifts.push(e.value); })
        .observe({ type: 'layout-shift', buffered: true });
    });
    await openApp(page, '/');
    await waitIdle(page);
    // The first rendering skipped the lab's and the dynamic stiffness panels' content.
    expect(await skipped(page, 'chart-load')).toBe(false);
    for (const id of LAB) expect(await skipped(page, id), id).toBe(true);
    // Scrolled to, each is laid out and drawn at its laid-out size.
    for (const id of LAB) {
      const s = await sampleCanvas(page, id);
      expect(await skipped(page, id), id).toBe(false);
      expect([s.width, s.height], `${id} backing store`)
        .toEqual([Math.round(s.cssWidth * s.dpr), Math.round(s.cssHeight * s.dpr)]);
      expect(s.differingFraction, `${id} drawn pixels`).toBeGreaterThan(0.02);
    }
    // Nothing on screen moved while the panels took their real heights.
    expect(await page.evaluate(() => window.__shifts.reduce((a, b) => a + b, 0))).toBeLessThan(0.01);
  });

  test('a_printed_page_lays_out_every_panel', async ({ page }) => {
    await openApp(page, '/');
    await waitIdle(page);
    expect(await skipped(page, 'chart-dynstiff')).toBe(true);
    await page.emulateMedia({ media: 'print' });
    await expect.poll(() => skipped(page, 'chart-dynstiff')).toBe(false);
  });

  test('printing_paints_every_canvas', async ({ page }) => {
    await openApp(page, '/');
    await waitIdle(page);
    await expect.poll(async () => (await stale(page)).length).toBeGreaterThan(4);
    expect(await page.evaluate(printNow)).toEqual({ stale: [], blank: [] });
  });

  test('printing_at_the_first_answer_paints_what_is_left_for_later_frames', async ({ page }) => {
    // Printed in the task that shows the first answer, while the lab's canvases still
    // wait for their frames: they are painted too, not left blank.
    await page.addInitScript(`(${(print) => {
      const watch = new MutationObserver(() => {
        if (document.body.dataset.curvesSeq === '1') {
          watch.disconnect();
          window.__printed = print();
        }
      });
      document.addEventListener('DOMContentLoaded', () =>
        watch.observe(document.body, { attributes: true, attributeFilter: ['data-curves-seq'] }));
    }})(${printNow})`);
    await openApp(page, '/');
    await expect.poll(() => page.evaluate(() => window.__printed)).toEqual({ stale: [], blank: [] });
  });
});

test('the_drawn_canvases_cover_their_previews', async ({ page }) => {
  await openApp(page, '/');
  await waitIdle(page);
  // Every pixel of a drawn chart is opaque: nothing of the preview behind shows through.
  for (const id of CHART_IDS) {
    await showCanvas(page, id);
    const transparent = await page.evaluate((cid) => {
      const c = document.getElementById(cid);
      const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 3; i < data.length; i += 4) if (data[i] < 255) n++;
      return n;
    }, id);
    expect(transparent, `${id}: transparent pixels`).toBe(0);
  }
});

/**
 * dist/ served with index.html in two parts, 600 ms apart, cut where the results column
 * begins: the controls arrive first, the charts (the phone's first screen) later.
 */
async function serveInTwoParts() {
  const dist = path.resolve('dist');
  const types = { html: 'text/html', js: 'text/javascript', css: 'text/css', wasm: 'application/wasm', svg: 'image/svg+xml' };
  const server = http.createServer(async (req, res) => {
    const name = new URL(req.url, 'http://x').pathname.slice(1) || 'index.html';
    let body;
    try {
      body = await readFile(path.join(dist, decodeURIComponent(name)));
    } catch {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'content-type': types[name.split('.').pop()] || 'application/octet-stream' });
    if (name !== 'index.html') return res.end(body);
    const cut = body.indexOf('<div class="results">');
    res.write(body.subarray(0, cut));
    await new Promise((r) => setTimeout(r, 600));
    server.secondPartAt = Date.now();
    res.end(body.subarray(cut));
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  return server;
}

/** The first contentful paint, in ms since the epoch (the server's clock, same machine). */
const firstPaintAt = (page) => page.evaluate(() =>
  performance.timeOrigin + performance.getEntriesByName('first-contentful-paint')[0].startTime);

test('nothing_moves_while_the_page_arrives', async ({ page }) => {
  // A phone: the load chart comes first on screen but after the controls in the file.
  // Before, a paint of the first part showed the controls at the top, and the chart
  // pushed them down by its height when the rest arrived (a shift of 0.43).
  await page.setViewportSize({ width: 412, height: 823 });
  const server = await serveInTwoParts();
  try {
    await page.addInitScript(() => {
      window.__shifts = [];
      new PerformanceObserver((l) => { for (const e of l.getEntries()) window.__shifts.push(e.value); })
        .observe({ type: 'layout-shift', buffered: true });
    });
    await page.goto(`http://127.0.0.1:${server.address().port}/`);
    await waitIdle(page);
    const shift = await page.evaluate(() => window.__shifts.reduce((a, b) => a + b, 0));
    expect(shift, 'cumulative layout shift').toBeLessThan(0.01);
    expect(await firstPaintAt(page), 'the phone waits for its first chart').toBeGreaterThan(server.secondPartAt);
  } finally {
    server.close();
  }
});

test('a_wide_screen_paints_before_the_charts_part_of_the_file_arrives', async ({ page }) => {
  // Beside or below the controls, the charts move nothing when they arrive: only a
  // phone holds its first paint for them (index.html's `<link rel="expect" media>`).
  const server = await serveInTwoParts();
  try {
    await page.goto(`http://127.0.0.1:${server.address().port}/`);
    await waitIdle(page);
    expect(await firstPaintAt(page)).toBeLessThan(server.secondPartAt);
  } finally {
    server.close();
  }
});
