#!/usr/bin/env node
// When the first paint comes on an unthrottled phone load, and what was in before it
// (reported, not a pass/fail test). For each of --loads visits at 412 × 823,
// served compressed, it prints when the CSS, the load chart's preview and the wasm were
// in, the long tasks, and the first paint (PerformanceObserver: resource, longtask,
// paint), all in ms from navigation start.
//   node scripts/first-paint-probe.mjs [--dist dist] [--port 8140] [--loads 5]
import { join } from 'node:path';
import { arg, launchChromium, requireBuild, root, serve } from './bench-common.mjs';

const dist = arg('dist', join(root, 'dist'));
const port = Number(arg('port', 8140));
const loads = Number(arg('loads', 5));
requireBuild(dist, 'first-paint-probe');

const probe = () => {
  window.__probe = [];
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.__probe.push(e);
  }).observe({ entryTypes: ['longtask', 'paint', 'resource'] });
};

const { base, stop } = await serve(dist, port, true);
const browser = await launchChromium();
try {
  for (let i = 0; i < loads; i++) {
    const ctx = await browser.newContext({ viewport: { width: 412, height: 823 }, serviceWorkers: 'block' });
    const page = await ctx.newPage();
    await page.addInitScript(probe);
    await page.goto(base);
    await page.waitForFunction(() => Number(document.body.dataset.curvesSeq || 0) > 0, null, { timeout: 30_000 });
    const seen = await page.evaluate(() => {
      const ms = (t) => Math.round(t);
      const done = (re) => window.__probe.filter((e) => e.entryType === 'resource' && re.test(e.name))
        .map((e) => ms(e.startTime + e.duration))[0];
      return {
        css_in: done(/style-.*\.css$/),
        preview_in: done(/preview\/load/),
        wasm_in: done(/_bg\.wasm$/),
        first_paint: window.__probe.filter((e) => e.name === 'first-paint').map((e) => ms(e.startTime))[0],
        long_tasks: window.__probe.filter((e) => e.entryType === 'longtask')
          .map((e) => `${ms(e.startTime)}+${ms(e.duration)}`).join(' '),
      };
    });
    console.log(JSON.stringify(seen));
    await ctx.close();
  }
} finally {
  await browser.close();
  stop();
}
