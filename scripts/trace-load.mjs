#!/usr/bin/env node
// Where the page's start-up goes on the main thread: a Chrome trace of one
// load at a CPU throttle (served compressed, a phone viewport, until the first answer's
// lab is drawn and 3 s more), with V8's wasm categories. Prints every renderer main-
// thread task longer than --min ms: its start and duration, its largest events (self and
// children summed by name), and the wasm functions compiled lazily inside it (how many,
// bytes of body, ms of `wasm.CompileBaseline`), then the main thread's total compile and
// the style and layout (`RunStyleAndLayoutLifecyclePhases`) before the first contentful
// paint and in the whole load.
// Reported, never a pass/fail test.
//   node scripts/trace-load.mjs [--dist dist] [--port 8126] [--throttle 4] [--min 60] [--top 8] [--init 'js']
import { readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { arg, pageOptions, chartsSettled, launchChromium, rendererMain, requireBuild, root, serve } from './bench-common.mjs';

const opt = {
  ...pageOptions(8126, 4),
  minMs: Number(arg('min', 60)),
  top: Number(arg('top', 8)),
  // A script run before the page's own (e.g. to try a change without a build).
  init: arg('init', null),
};
requireBuild(opt.dist, 'trace-load');

const CATEGORIES = ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'blink', 'v8.execute',
  'v8', 'v8.wasm', 'disabled-by-default-v8.wasm.detailed', 'loading'];

/** The trace's events of the renderer main thread, in time order. */
async function traceLoad(path) {
  const { base, stop } = await serve(opt.dist, opt.port, true);
  const browser = await launchChromium();
  try {
    const ctx = await browser.newContext({ viewport: { width: 412, height: 823 }, deviceScaleFactor: 1.75 });
    const page = await ctx.newPage();
    if (opt.init) await page.addInitScript({ content: opt.init });
    const cdp = await ctx.newCDPSession(page);
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: opt.rate });
    await browser.startTracing(page, { path, categories: CATEGORIES });
    await page.goto(base);
    await chartsSettled(page, 60_000);
    await page.waitForTimeout(3000);
    await browser.stopTracing();
  } finally {
    await browser.close();
    stop();
  }
  const events = JSON.parse(readFileSync(path, 'utf8')).traceEvents;
  const main = rendererMain(events);
  const fcp = events.find((e) => e.name === 'firstContentfulPaint' && e.pid === main.pid);
  const mainEvents = events.filter((e) => e.pid === main.pid && e.tid === main.tid && e.ph === 'X' && e.dur)
    .sort((a, b) => a.ts - b.ts);
  return { events: mainEvents, fcpTs: fcp ? fcp.ts : null };
}

const ms = (us) => (us / 1000).toFixed(0);
const { events, fcpTs } = await traceLoad(join(tmpdir(), `trace-load-${process.pid}.json`));
const t0 = events[0].ts;
const compiles = events.filter((e) => e.name === 'wasm.CompileBaseline');
const inside = (t) => (e) => e !== t && e.ts >= t.ts && e.ts + e.dur <= t.ts + t.dur;
console.log(`load at ${opt.rate}× CPU: main-thread tasks over ${opt.minMs} ms (start, duration :: largest events; lazy wasm compilation)`);
for (const task of events.filter((e) => e.name === 'RunTask' && e.dur > opt.minMs * 1000)) {
  const byName = new Map();
  for (const e of events.filter(inside(task))) byName.set(e.name, (byName.get(e.name) || 0) + e.dur);
  const largest = [...byName].sort((a, b) => b[1] - a[1]).slice(0, opt.top).map(([n, us]) => `${n} ${ms(us)}`).join(' | ');
  const compiled = compiles.filter(inside(task));
  const body = compiled.reduce((s, e) => s + (e.args.bodySize || 0), 0);
  const compileUs = compiled.reduce((s, e) => s + e.dur, 0);
  console.log(`${ms(task.ts - t0).padStart(6)} ms ${ms(task.dur).padStart(5)} ms :: ${largest}`);
  if (compiled.length) console.log(`${''.padStart(16)}wasm: ${compiled.length} functions, ${body} bytes of body, ${ms(compileUs)} ms`);
}
const total = compiles.reduce((s, e) => s + e.dur, 0);
console.log(`main thread: ${compiles.length} wasm functions compiled lazily, ${ms(total)} ms`);
// The style and layout the first paint waited for, and those of the whole load.
const styleAndLayout = (until) => events
  .filter((e) => e.name === 'LocalFrameView::RunStyleAndLayoutLifecyclePhases' && e.ts < until)
  .reduce((s, e) => s + e.dur, 0);
if (fcpTs !== null) {
  console.log(`first contentful paint at ${ms(fcpTs - t0)} ms; style and layout before it ${ms(styleAndLayout(fcpTs))} ms, ` +
    `in the whole load ${ms(styleAndLayout(Infinity))} ms`);
}
