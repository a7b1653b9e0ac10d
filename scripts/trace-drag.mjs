#!/usr/bin/env node
// Where a drag's main-thread time goes outside JS and wasm: a Chrome trace of a
// 1 s drag of #km at 60 inputs/s, its renderer main-thread events summed by name (self
// time: an event's duration less its children's), e.g. style, layout, paint, and the
// compositor and raster threads' totals. What the CPU profile of profile-drag.mjs shows as
// "(program)".
//   node scripts/trace-drag.mjs [--dist dist] [--port 8110] [--throttle 1] [--top 25] [--css 'a { … }'] [--init 'js']
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { arg, chartsSettled, drag60Km, launchChromium, rendererMain, requireBuild, root, serve } from './bench-common.mjs';

const dist = arg('dist', join(root, 'dist'));
const port = Number(arg('port', 8110));
const rate = Number(arg('throttle', 1));
const top = Number(arg('top', 25));
// --css TEXT: a style sheet added before the drag, to try a rendering change without a build.
const css = arg('css', null);
// --init JS: a script run before the page's own (e.g. to try canvas context options).
const init = arg('init', null);
requireBuild(dist, 'trace-drag');

// Self time by event name on each thread of the page's renderer.
function summarise(events) {
  const names = new Map();
  for (const e of events) if (e.ph === 'M' && e.name === 'thread_name') names.set(`${e.pid}:${e.tid}`, e.args.name);
  const main = rendererMain(events);
  const pid = main && main.pid;
  const byThread = new Map();
  for (const e of events) {
    if (e.pid !== pid || e.ph !== 'X' || !e.dur) continue;
    const t = names.get(`${e.pid}:${e.tid}`) || String(e.tid);
    if (!byThread.has(t)) byThread.set(t, []);
    byThread.get(t).push(e);
  }
  const out = {};
  for (const [t, evs] of byThread) {
    evs.sort((a, b) => a.ts - b.ts || b.dur - a.dur);
    const self = new Map();
    const stack = [];
    for (const e of evs) {
      while (stack.length && stack[stack.length - 1].ts + stack[stack.length - 1].dur <= e.ts) stack.pop();
      if (stack.length) { const p = stack[stack.length - 1]; self.set(p.name, (self.get(p.name) || 0) - e.dur); }
      self.set(e.name, (self.get(e.name) || 0) + e.dur);
      stack.push(e);
    }
    out[t] = [...self].sort((a, b) => b[1] - a[1]).slice(0, top).map(([n, us]) => [n, +(us / 1000).toFixed(1)]);
  }
  return out;
}

const { base, stop } = await serve(dist, port);
const browser = await launchChromium();
try {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 900 }, bypassCSP: Boolean(css) });
  const page = await ctx.newPage();
  const cdp = await ctx.newCDPSession(page);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate });
  if (init) await page.addInitScript({ content: init });
  await page.goto(base);
  await chartsSettled(page, 60_000);
  if (css) await page.addStyleTag({ content: css });
  await page.waitForTimeout(1500);
  const path = join('/tmp', `trace-drag-${process.pid}.json`);
  await browser.startTracing(page, { path, categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'blink', 'cc', 'gpu', 'v8.execute'] });
  await drag60Km(page);
  await browser.stopTracing();
  const trace = JSON.parse(readFileSync(path, 'utf8'));
  const summary = summarise(trace.traceEvents || trace);
  const main = summary.CrRendererMain || [];
  console.log(`renderer main thread, top ${top} events: ${main.reduce((a, [, ms]) => a + ms, 0).toFixed(0)} ms`);
  for (const [t, rows] of Object.entries(summary)) {
    const sum = rows.reduce((a, [, ms]) => a + ms, 0);
    if (sum < 20) continue;
    console.log(`\n${t} (self ms, top ${top}):`);
    for (const [n, ms] of rows) console.log(`${String(ms).padStart(8)}  ${n}`);
  }
} finally {
  await browser.close();
  stop();
}
