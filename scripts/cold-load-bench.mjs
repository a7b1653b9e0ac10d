#!/usr/bin/env node
// A first visit on a slow line, reported, never a pass/fail test: a fresh
// browser context (no cache, service workers allowed, as a real first visit), served
// compressed (scripts/serve-compressed.py), CDP network emulation of Lighthouse's slow
// 4G (150 ms round trip, 1.6 Mbit/s down, 750 kbit/s up) and 4× CPU throttling, a
// 412 × 823 phone viewport. Per load: time from navigation to the first drawn curves
// (`data-curves-seq` > 0) and to the first answer's lab drawn (`#charts` not busy), and
// the browser's own paint timings: first contentful paint, largest contentful paint (and
// what it was), the layout shift summed over the load.
// Several builds are loaded in turn, ROUNDS times, so that they share the machine's load.
//   node scripts/cold-load-bench.mjs --dist A [--dist B …] [--rounds 4] [--port 8170]
//        [--json bench-results/cold-load-bench.json]
import { join } from 'node:path';
import { arg, launchChromium, requireBuild, root, serve, stats, writeJson } from './bench-common.mjs';

const dists = process.argv.flatMap((a, i) => (a === '--dist' ? [process.argv[i + 1]] : []));
if (dists.length === 0) dists.push(join(root, 'dist'));
const rounds = Number(arg('rounds', 4));
const port = Number(arg('port', 8170));
const jsonOut = arg('json', join(root, 'bench-results', 'cold-load-bench.json'));
for (const d of dists) requireBuild(d, 'cold-load-bench');

const SLOW_4G = { offline: false, latency: 150, downloadThroughput: 1.6e6 / 8, uploadThroughput: 750e3 / 8 };

async function coldLoad(browser, base) {
  const ctx = await browser.newContext({ viewport: { width: 412, height: 823 }, serviceWorkers: 'allow' });
  try {
    const page = await ctx.newPage();
    const cdp = await ctx.newCDPSession(page);
    await cdp.send('Network.enable');
    await cdp.send('Network.emulateNetworkConditions', SLOW_4G);
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: 4 });
    await page.addInitScript(() => {
      const seen = (window.__paint = { lcp: 0, lcpWhat: '', shift: 0 });
      new PerformanceObserver((l) => {
        for (const e of l.getEntries()) {
          seen.lcp = e.startTime;
          seen.lcpWhat = e.element ? `${e.element.tagName.toLowerCase()}${e.element.id ? '#' + e.element.id : ''}.${e.element.className}` : '';
        }
      }).observe({ type: 'largest-contentful-paint', buffered: true });
      new PerformanceObserver((l) => { for (const e of l.getEntries()) seen.shift += e.value; })
        .observe({ type: 'layout-shift', buffered: true });
    });
    const t0 = Date.now();
    await page.goto(base, { waitUntil: 'commit' });
    const wait = (fn) => page.waitForFunction(fn, null, { timeout: 60_000, polling: 20 });
    await wait(() => Number(document.body?.dataset.curvesSeq || 0) > 0);
    const curves = Date.now() - t0;
    await wait(() => document.getElementById('charts')?.getAttribute('aria-busy') === 'false');
    const lab = Date.now() - t0;
    const paint = await page.evaluate(() => ({
      ...window.__paint,
      fcp: performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? 0,
    }));
    return {
      curves, lab,
      fcp: Math.round(paint.fcp), lcp: Math.round(paint.lcp), lcp_what: paint.lcpWhat,
      shift: +paint.shift.toFixed(3),
    };
  } finally {
    await ctx.close();
  }
}

const browser = await launchChromium();
const loads = new Map(dists.map((d) => [d, []]));
try {
  for (let r = 0; r < rounds; r++) {
    for (const [i, dist] of dists.entries()) {
      const { base, stop } = await serve(dist, port + i, true);
      try {
        loads.get(dist).push(await coldLoad(browser, base));
      } finally {
        stop();
      }
    }
  }
} finally {
  await browser.close();
}
const result = {
  date: new Date().toISOString(),
  network: 'CDP slow 4G (150 ms, 1.6 Mbit/s), 4× CPU, served compressed, service workers allowed',
  builds: dists.map((d) => ({
    dist: d,
    first_curves_ms: stats(loads.get(d).map((l) => l.curves)),
    first_lab_ms: stats(loads.get(d).map((l) => l.lab)),
    first_contentful_paint_ms: stats(loads.get(d).map((l) => l.fcp)),
    largest_contentful_paint_ms: stats(loads.get(d).map((l) => l.lcp)),
    largest_contentful_paint_was: [...new Set(loads.get(d).map((l) => l.lcp_what))],
    layout_shift: stats(loads.get(d).map((l) => l.shift)),
    all: loads.get(d),
  })),
};
for (const b of result.builds) {
  console.log(`${b.dist}: first curves median ${b.first_curves_ms.median} ms, lab ${b.first_lab_ms.median} ms (${b.all.map((l) => l.curves).join(', ')}); `
    + `largest paint ${b.largest_contentful_paint_ms.median} ms (${b.largest_contentful_paint_was.join(', ')}), layout shift ${b.layout_shift.median}`);
}
writeJson(jsonOut, result);
