#!/usr/bin/env node
// What one redraw of the four steady charts costs, without the worker and without the
// frame timing of a drag: hover moves across the load chart, each redrawing
// the four charts at the next animation frame with the same curves. Per redraw:
//   - js: the page's own time for the four charts ("charts drawn in … ms" in #status);
//   - raster: what the canvases then take to turn the drawing calls into pixels, forced
//     by a 1-pixel `getImageData` on each canvas right after the frame;
//   - calls: canvas calls and property writes of one redraw (counted by wrapping
//     CanvasRenderingContext2D's methods, in a separate page load).
// Reported (medians over the redraws; --throttle for a slow laptop), never a pass/fail test.
//   node scripts/draw-bench.mjs [--dist dist] [--port 8111] [--redraws 40] [--throttle 1]
//        [--query '?preset=fig10'] [--json bench-results/draw-bench.json]
import { join } from 'node:path';
import { arg, pageOptions, chartsSettled, launchChromium, requireBuild, root, serve, stats, writeJson } from './bench-common.mjs';

// The command line's options, with their defaults.
const opt = {
  ...pageOptions(8111),
  redraws: Number(arg('redraws', 40)),
  query: arg('query', ''),
  json: arg('json', join(root, 'bench-results', 'draw-bench.json')),
};
requireBuild(opt.dist, 'draw-bench');

const CHARTS = ['chart-load', 'chart-flow', 'chart-membrane', 'chart-stiffness'];

/** Count every canvas method call and property write of the page (test-only wrapper). */
const countCalls = () => {
  window.__canvasCalls = {};
  const proto = CanvasRenderingContext2D.prototype;
  const bump = (k) => { window.__canvasCalls[k] = (window.__canvasCalls[k] || 0) + 1; };
  for (const k of Object.getOwnPropertyNames(proto)) {
    const d = Object.getOwnPropertyDescriptor(proto, k);
    if (typeof d.value === 'function' && k !== 'constructor') {
      const f = d.value;
      proto[k] = function (...a) { bump(k); return f.apply(this, a); };
    } else if (d.set) {
      const set = d.set;
      Object.defineProperty(proto, k, { ...d, set(v) { bump(`set ${k}`); set.call(this, v); } });
    }
  }
};

/** Hover `n` times across the load chart; per redraw [js ms, raster ms]. */
const hoverRedraws = (page, n) => page.evaluate(async ({ n, ids }) => {
  const contexts = ids.map((id) => document.getElementById(id).getContext('2d'));
  const target = document.getElementById('chart-load');
  const out = [];
  for (let k = 0; k < n; k++) {
    const seq = Number(document.body.dataset.renderSeq);
    const r = target.getBoundingClientRect();
    const x = r.left + r.width * (0.3 + 0.4 * (k % 2));
    target.dispatchEvent(new PointerEvent('pointermove', { bubbles: true, clientX: x, clientY: r.top + r.height / 2 }));
    await new Promise((res) => requestAnimationFrame(res));
    const t0 = performance.now();
    for (const c of contexts) c.getImageData(0, 0, 1, 1);
    const raster = performance.now() - t0;
    const js = /charts drawn in ([0-9.]+) ms/.exec(document.getElementById('status').textContent);
    if (Number(document.body.dataset.renderSeq) > seq && js) out.push([Number(js[1]), raster]);
    await new Promise((res) => setTimeout(res, 20));
  }
  return out;
}, { n, ids: CHARTS });

async function open(browser, base, init) {
  // No service worker: its install (the precache download) would run beside the redraws.
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 900 }, serviceWorkers: 'block' });
  const page = await ctx.newPage();
  if (init) await page.addInitScript(init);
  await page.goto(base + opt.query);
  await chartsSettled(page, 60_000);
  await page.waitForTimeout(1000);
  const cdp = await ctx.newCDPSession(page);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: opt.rate });
  return { ctx, page };
}

const { base, stop } = await serve(opt.dist, opt.port);
const browser = await launchChromium();
try {
  const timed = await open(browser, base);
  const samples = await hoverRedraws(timed.page, opt.redraws);
  await timed.ctx.close();
  const counted = await open(browser, base, countCalls);
  await counted.page.evaluate(() => { window.__canvasCalls = {}; });
  const counts = await hoverRedraws(counted.page, 10).then(async (done) => {
    const calls = await counted.page.evaluate(() => window.__canvasCalls);
    return Object.fromEntries(Object.entries(calls).map(([k, c]) => [k, c / done.length]).sort((a, b) => b[1] - a[1]));
  });
  await counted.ctx.close();
  const result = {
    date: new Date().toISOString(),
    chromium: browser.version(),
    cpu_throttle: opt.rate,
    query: opt.query,
    redraws: samples.length,
    js_ms: stats(samples.map((s) => s[0])),
    raster_ms: stats(samples.map((s) => s[1])),
    canvas_calls_per_redraw: Object.values(counts).reduce((a, b) => a + b, 0),
    strokes_per_redraw: counts.stroke ?? 0,
    calls_per_redraw: counts,
  };
  const [js, raster] = [result.js_ms.median, result.raster_ms.median];
  console.log(`one redraw of the four charts at ${opt.rate}× CPU (median of ${result.redraws}): page ${js.toFixed(1)} ms, rasterising ${raster.toFixed(1)} ms; ${Math.round(result.canvas_calls_per_redraw)} canvas calls, ${Math.round(result.strokes_per_redraw)} strokes`);
  writeJson(opt.json, result);
} finally {
  await browser.close();
  stop();
}
