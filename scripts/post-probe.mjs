#!/usr/bin/env node
// How long the page's own `postMessage` calls to its workers block the main thread
// during a 1 s drag of #km at 60 inputs/s: every call is timed by wrapping
// `Worker.prototype.postMessage` (a test-only init script), in call order. A CPU profile
// of a drag (`scripts/profile-drag.mjs`) showed ~80 ms of `postMessage` self time.
// With --no-transfer the calls are made without their transfer list (the worker then
// gets a copy), to see whether the transfer is what costs.
// Reported (median, p95, how many over 1 ms, every call), never a pass/fail test.
//   node scripts/post-probe.mjs [--dist dist] [--port 8134] [--drags 3] [--throttle 1]
//        [--no-transfer] [--json bench-results/post-probe.json]
import { join } from 'node:path';
import { arg, pageOptions, chartsSettled, drag60Km, launchChromium, requireBuild, root, serve, stats, writeJson } from './bench-common.mjs';

const opt = {
  ...pageOptions(8134),
  drags: Number(arg('drags', 3)),
  noTransfer: process.argv.includes('--no-transfer'),
  json: arg('json', join(root, 'bench-results', 'post-probe.json')),
};
requireBuild(opt.dist, 'post-probe');

/** Time every Worker.postMessage of the page (ms), in `window.__posts`. */
const timePosts = (noTransfer) => {
  window.__posts = [];
  const post = Worker.prototype.postMessage;
  Worker.prototype.postMessage = function (message, transfer) {
    const t0 = performance.now();
    const r = noTransfer ? post.call(this, message) : post.call(this, message, transfer);
    window.__posts.push(performance.now() - t0);
    return r;
  };
};

/** One page load, then a 1 s drag; the drag's post times (ms). */
async function oneDrag(browser, base) {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 900 }, serviceWorkers: 'block' });
  try {
    const page = await ctx.newPage();
    await page.addInitScript(timePosts, opt.noTransfer);
    await page.goto(base);
    await chartsSettled(page, 60_000);
    await page.waitForTimeout(1500);
    const cdp = await ctx.newCDPSession(page);
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: opt.rate });
    await page.evaluate(() => { window.__posts = []; });
    await drag60Km(page);
    return await page.evaluate(() => window.__posts);
  } finally {
    await ctx.close();
  }
}

const { base, stop } = await serve(opt.dist, opt.port);
const browser = await launchChromium();
try {
  const drags = [];
  for (let k = 0; k < opt.drags; k++) drags.push(await oneDrag(browser, base));
  const all = drags.flat();
  const result = {
    date: new Date().toISOString(),
    chromium: browser.version(),
    cpu_throttle: opt.rate,
    transfer: !opt.noTransfer,
    posts: all.length,
    post_ms: stats(all),
    over_1ms: all.filter((ms) => ms > 1).length,
    drags: drags.map((d) => d.map((ms) => +ms.toFixed(1))),
  };
  const s = result.post_ms;
  console.log(`postMessage during ${opt.drags} drags at ${opt.rate}× CPU${opt.noTransfer ? ', no transfer list' : ''}: ${all.length} calls, median ${s.median.toFixed(1)} ms, p95 ${s.p95.toFixed(1)} ms, max ${s.max.toFixed(1)} ms; ${result.over_1ms} over 1 ms`);
  writeJson(opt.json, result);
} finally {
  await browser.close();
  stop();
}
