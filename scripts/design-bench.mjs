#!/usr/bin/env node
// Browser benchmark of the design map (reported, not a pass/fail test):
//   - time from "show the map" to its first picture and to all 48 × 48 cells
//     (the page's own clock: data-map-first-ms, data-map-done-ms), over --loads page loads;
//   - one design for a load range, click → result (data-design-ms), over five ranges;
//   - slider (#km) input → curves redrawn (data-render-seq), with the map off and while
//     the map computes (a fresh map per page load, moves taken only while it is < 100 %).
// Needs a release build in dist/ and Debian's chromium.
//   node scripts/design-bench.mjs [--port 8182] [--loads 5] [--dist dist] [--json out.json]
import { join } from 'node:path';
import os from 'node:os';
import { arg, chartsSettled, launchChromium, quantile, requireBuild, root, serve, writeJson } from './bench-common.mjs';

const dist = arg('dist', join(root, 'dist'));
const port = Number(arg('port', 8182));
const loads = Number(arg('loads', 5));
const jsonOut = arg('json', join(root, 'bench-results', 'design-bench.json'));
requireBuild(dist, 'design-bench');

const median = (xs) => quantile(xs, 0.5);
const p95 = (xs) => quantile(xs, 0.95);
const summary = (xs) => ({ n: xs.length, median: median(xs), p95: p95(xs), all: xs });
const fmt = (s) => `median ${s.median.toFixed(0)} ms, p95 ${s.p95.toFixed(0)} ms (n = ${s.n})`;

const { base, stop } = await serve(dist, port);
const browser = await launchChromium();

/** Open `path` in a fresh context; wait for the first drawn charts and an idle page. */
async function open(path) {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await ctx.newPage();
  await page.goto(base + path);
  await page.waitForFunction(() => Number(document.body.dataset.renderSeq) >= 1);
  await chartsSettled(page);
  return { ctx, page };
}

/** One #km input → ms until data-render-seq moves (the curves redrawn). */
const moveKm = (page, value) => page.evaluate((value) => new Promise((resolve) => {
  const seq0 = Number(document.body.dataset.renderSeq);
  const obs = new MutationObserver(() => {
    if (Number(document.body.dataset.renderSeq) > seq0) { obs.disconnect(); resolve(performance.now() - t0); }
  });
  obs.observe(document.body, { attributes: true, attributeFilter: ['data-render-seq'] });
  const el = document.getElementById('km');
  const t0 = performance.now();
  el.value = String(value);
  el.dispatchEvent(new Event('input', { bubbles: true }));
}), value);

const mapPercent = (page) => page.evaluate(() => Number(document.getElementById('map-progress').getAttribute('aria-valuenow')));

const first = [], done = [], designs = [], idle = [], busy = [];
try {
  for (let i = 0; i < loads; i++) {
    // Map off: slider → curves.
    const a = await open('');
    for (let k = 0; k < 8; k++) idle.push(await moveKm(a.page, 150000 + 10000 * k));
    await a.ctx.close();
    // Map on (a different supply pressure each load: nothing cached): moves while it computes.
    const b = await open(`?ps=${(0.5 + 0.005 * i).toFixed(3)}`);
    await b.page.locator('#map-show').check();
    for (let k = 0; k < 40 && (await mapPercent(b.page)) < 100; k++) {
      const t = await moveKm(b.page, 150000 + 10000 * (k % 10));
      if ((await mapPercent(b.page)) < 100) busy.push(t);
    }
    await b.page.waitForFunction(() => document.body.dataset.mapDoneMs !== undefined, null, { timeout: 60_000 });
    first.push(Number(await b.page.evaluate(() => document.body.dataset.mapFirstMs)));
    done.push(Number(await b.page.evaluate(() => document.body.dataset.mapDoneMs)));
    await b.ctx.close();
  }
  const c = await open('');
  for (const [lo, hi] of [[150, 250], [100, 200], [50, 150], [200, 300], [120, 180]]) {
    await c.page.locator('#design-lo').fill(String(lo));
    await c.page.locator('#design-hi').fill(String(hi));
    const before = await c.page.evaluate(() => document.body.dataset.designMs);
    await c.page.locator('#design-run').click();
    await c.page.waitForFunction((b) => document.body.dataset.designMs !== undefined
      && document.body.dataset.designMs !== b && !document.getElementById('design-run').disabled, before);
    designs.push(Number(await c.page.evaluate(() => document.body.dataset.designMs)));
  }
  await c.ctx.close();

  const result = {
    date: new Date().toISOString(),
    chromium: browser.version(),
    cores: os.cpus().length,
    load_average_at_start: os.loadavg(),
    map_first_picture_ms: summary(first),
    map_complete_48x48_ms: summary(done),
    design_click_to_result_ms: summary(designs),
    slider_to_curves_map_off_ms: summary(idle),
    slider_to_curves_map_computing_ms: summary(busy),
  };
  console.log(`Aeropad design-map benchmark (headless ${browser.version()}, ${os.cpus().length} cores, load average ${os.loadavg().map((x) => x.toFixed(1)).join(' ')})`);
  console.log(`  map: first picture            ${fmt(result.map_first_picture_ms)}`);
  console.log(`  map: all 48 × 48 cells        ${fmt(result.map_complete_48x48_ms)}`);
  console.log(`  one design (click → result)   ${fmt(result.design_click_to_result_ms)}`);
  console.log(`  #km → curves, map off         ${fmt(result.slider_to_curves_map_off_ms)}`);
  console.log(`  #km → curves, map computing   ${fmt(result.slider_to_curves_map_computing_ms)}`);
  writeJson(jsonOut, result);
} finally {
  await browser.close();
  stop();
}
