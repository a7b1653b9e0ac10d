#!/usr/bin/env node
// Where a back-to-back drag move's time goes on the main thread (reported, never
// a pass/fail test). A Chrome trace of --moves moves of #km, each sent as soon as the
// previous move's curves are drawn (as `web-bench-drag.mjs` does), with a user-timing
// mark at each input and at each `data-curves-seq` step. For each move after the first
// five it prints its latency and the main-thread tasks between the two marks: start
// (ms from the input), duration, and what each is (a worker's message, a frame, a timer),
// then, for three moves, the events inside the task that holds the input.
//   node scripts/trace-b2b.mjs [--dist dist] [--port 8127] [--throttle 1] [--moves 30]
//        [--viewport 1280x900]
import { readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { arg, pageOptions, chartsSettled, launchChromium, rendererMain, requireBuild, root, serve } from './bench-common.mjs';

const opt = {
  ...pageOptions(8127),
  moves: Number(arg('moves', 30)),
  viewport: arg('viewport', '1280x900').split('x').map(Number),
};
requireBuild(opt.dist, 'trace-b2b');

const CATEGORIES = ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'blink.user_timing',
  'toplevel', 'v8.execute', 'blink'];

/** In the page: the moves, marked `in<i>` at each input and `out<i>` when its curves show. */
const backToBack = (n) => new Promise((resolve) => {
  const el = document.getElementById('km');
  let i = 0, seq = Number(document.body.dataset.curvesSeq);
  const next = () => {
    if (i === n) { obs.disconnect(); resolve(); return; }
    el.value = String(100000 + 4000 * (i % 50) + (i % 2) * 1000);
    performance.mark(`in${i}`);
    el.dispatchEvent(new Event('input', { bubbles: true }));
    i++;
  };
  const obs = new MutationObserver(() => {
    const s = Number(document.body.dataset.curvesSeq);
    if (s > seq) { seq = s; performance.mark(`out${i - 1}`); next(); }
  });
  obs.observe(document.body, { attributes: true, attributeFilter: ['data-curves-seq'] });
  next();
});

async function trace(path) {
  const { base, stop } = await serve(opt.dist, opt.port, true);
  const browser = await launchChromium();
  try {
    const [width, height] = opt.viewport;
    const ctx = await browser.newContext({ viewport: { width, height }, serviceWorkers: 'block' });
    const page = await ctx.newPage();
    await page.goto(base);
    await chartsSettled(page);
    await page.waitForTimeout(2000);
    const cdp = await ctx.newCDPSession(page);
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: opt.rate });
    await browser.startTracing(page, { path, categories: CATEGORIES });
    await page.evaluate(backToBack, opt.moves);
    await browser.stopTracing();
  } finally {
    await browser.close();
    stop();
  }
  return JSON.parse(readFileSync(path, 'utf8')).traceEvents;
}

const events = await trace(join(tmpdir(), `trace-b2b-${process.pid}.json`));
const page = rendererMain(events);
const main = events.filter((e) => e.pid === page.pid && e.tid === page.tid && e.ph === 'X' && e.dur)
  .sort((a, b) => a.ts - b.ts);
const mark = (name) => events.find((e) => e.name === name && e.cat.includes('blink.user_timing'))?.ts;
const tasks = main.filter((e) => e.name === 'RunTask' && e.dur > 300);
const within = (t) => (e) => e !== t && e.ts >= t.ts && e.ts + e.dur <= t.ts + t.dur;
const KINDS = { HandlePostMessage: 'message', 'WebFrameWidgetImpl::BeginMainFrame': 'frame', TimerFire: 'timer' };
const kind = (t) => [...new Set(main.filter(within(t)).map((e) => KINDS[e.name]).filter(Boolean))].join(',') || '-';
const ms = (us) => (us / 1000).toFixed(1);

console.log(`${opt.moves} back-to-back moves at ${opt.rate}× CPU: latency :: tasks between input and curves (start from the input +duration [kind])`);
for (let i = 5; i < opt.moves; i++) {
  const a = mark(`in${i}`), b = mark(`out${i}`);
  if (a === undefined || b === undefined) continue;
  const parts = tasks.filter((t) => t.ts + t.dur > a && t.ts < b).map((t) => `@${ms(t.ts - a)} +${ms(t.dur)} [${kind(t)}]`);
  console.log(`move ${i}: ${ms(b - a)} ms :: ${parts.join(' ')}`);
}
for (const i of [10, 15, 20].filter((i) => i < opt.moves)) {
  const a = mark(`in${i}`);
  const task = tasks.find((t) => t.ts <= a && t.ts + t.dur >= a);
  if (!task) continue;
  console.log(`move ${i}: the task holding its input, ${ms(task.ts - a)} to ${ms(task.ts + task.dur - a)} ms from the input:`);
  for (const e of main.filter(within(task)).filter((e) => e.dur > 200)) {
    const what = e.args?.data?.type || '';
    console.log(`  ${ms(e.ts - a).padStart(7)} +${ms(e.dur).padStart(5)} ${e.name} ${what}`);
  }
}
