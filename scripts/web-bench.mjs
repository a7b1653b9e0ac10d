#!/usr/bin/env node
// Browser benchmark of Aeropad's page (reported, not a pass/fail test):
//   - slider input → completed redraw (data-render-seq hook), median and p95 over
//     50 single moves of #km and #xn, plus the same to the next animation frame;
//   - a 1 s drag at 60 input events/s: how many redraws, and the last input → redraw;
//   - cold load (fresh browser context, no cache) → first drawn charts, 5 loads;
//   - gzip -9 size of dist's wasm + js.
// Needs a release build in dist/ (trunk build --release) and Debian's chromium.
//   node scripts/web-bench.mjs [--dist dist] [--port 8181] [--moves 50] [--loads 5] [--dpr 1] [--json out.json]
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { arg, launchChromium, requireBuild, root, serve, stats, writeJson } from './bench-common.mjs';

// --dist: bench another build (before/after in one run).
const dist = arg('dist', join(root, 'dist'));
const port = Number(arg('port', 8181));
const moves = Number(arg('moves', 50));
const loads = Number(arg('loads', 5));
const dpr = Number(arg('dpr', 1));
const jsonOut = arg('json', join(root, 'bench-results', 'web-bench.json'));

requireBuild(dist, 'web-bench');

const ms = (v) => `${v.toFixed(1)} ms`;

// --- Sizes -------------------------------------------------------------------------
const sizes = readdirSync(dist)
  .filter((f) => f.endsWith('.wasm') || f.endsWith('.js'))
  .map((f) => {
    const buf = readFileSync(join(dist, f));
    return { file: f, bytes: buf.length, gzip: gzipSync(buf, { level: 9 }).length };
  });
const gzipTotal = sizes.reduce((s, x) => s + x.gzip, 0);

const { base, stop } = await serve(dist, port);
const browser = await launchChromium();

// Records performance.now() (ms since navigation start) of the first completed redraw.
const firstDrawProbe = () => {
  const watch = () => {
    const obs = new MutationObserver(() => {
      if (Number(document.body.dataset.renderSeq) >= 1 && window.__firstDrawMs === undefined) {
        window.__firstDrawMs = performance.now();
        obs.disconnect();
      }
    });
    obs.observe(document.body, { attributes: true, attributeFilter: ['data-render-seq'] });
  };
  if (document.body) watch();
  else document.addEventListener('DOMContentLoaded', watch);
};

// One input on a range control; resolves with [ms to the redraw hook, ms to the next
// frame, ms until the whole state is drawn]. The page draws the curves first and the lab
// (step response, stability, K(ω)) after; `aria-busy="false"` on #charts marks the end.
async function move(page, id, value) {
  return page.evaluate(([id, value]) => new Promise((resolve) => {
    const el = document.getElementById(id);
    const charts = document.getElementById('charts');
    const seq0 = Number(document.body.dataset.renderSeq);
    let t0 = 0;
    let drawn = null;
    let framed = null;
    const done = () => {
      if (drawn !== null && framed !== null && charts.getAttribute('aria-busy') === 'false') {
        obs.disconnect();
        resolve([drawn, framed, performance.now() - t0]);
      }
    };
    const obs = new MutationObserver(() => {
      if (drawn === null && Number(document.body.dataset.renderSeq) > seq0) {
        drawn = performance.now() - t0;
        requestAnimationFrame(() => { framed = performance.now() - t0; done(); });
      }
      done();
    });
    obs.observe(document.body, { attributes: true, subtree: true, attributeFilter: ['data-render-seq', 'aria-busy'] });
    t0 = performance.now();
    el.value = String(value);
    el.dispatchEvent(new Event('input', { bubbles: true }));
  }), [id, value]);
}

const errors = [];
try {

  // --- Cold loads ------------------------------------------------------------------
  const cold = [];
  for (let i = 0; i < loads; i++) {
    const ctx = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: dpr });
    const page = await ctx.newPage();
    await page.addInitScript(firstDrawProbe);
    await page.goto(base);
    await page.waitForFunction(() => window.__firstDrawMs !== undefined, null, { timeout: 30_000 });
    cold.push(await page.evaluate(() => window.__firstDrawMs));
    await ctx.close();
  }

  // --- Slider moves ----------------------------------------------------------------
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: dpr });
  const page = await ctx.newPage();
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(base);
  await page.waitForFunction(() => Number(document.body.dataset.renderSeq) >= 1);
  for (let i = 0; i < 5; i++) await move(page, 'km', 170000 + 1000 * i); // warm-up
  const drawn = [], framed = [], complete = [];
  for (let i = 0; i < moves; i++) {
    // Alternate the two main sliders over their usual span.
    const [a, b, c] = i % 2 === 0
      ? await move(page, 'km', 100000 + 5000 * (i % 40))
      : await move(page, 'xn', -35 + 0.5 * (i % 50));
    drawn.push(a);
    framed.push(b);
    complete.push(c);
  }
  const status = await page.locator('#status').textContent();

  // --- A drag: 60 inputs in 1 s ----------------------------------------------------
  const drag = await page.evaluate(() => new Promise((resolve) => {
    const el = document.getElementById('km');
    const seq0 = Number(document.body.dataset.renderSeq);
    let sent = 0, lastInput = 0;
    const timer = setInterval(() => {
      el.value = String(120000 + 3000 * sent);
      el.dispatchEvent(new Event('input', { bubbles: true }));
      lastInput = performance.now();
      sent++;
      if (sent === 60) {
        clearInterval(timer);
        const want = Number(el.value);
        const check = () => {
          // Done when the URL (written from the state) and a redraw after the last input agree.
          if (new URLSearchParams(location.search).get('km') === String(want)
            && Number(document.body.dataset.renderSeq) > seq0 && window.__lastDrawAt > lastInput) {
            resolve({ inputs: sent, redraws: Number(document.body.dataset.renderSeq) - seq0,
              lastInputToDraw: window.__lastDrawAt - lastInput });
          } else setTimeout(check, 5);
        };
        check();
      }
    }, 1000 / 60);
    const obs = new MutationObserver(() => { window.__lastDrawAt = performance.now(); });
    obs.observe(document.body, { attributes: true, attributeFilter: ['data-render-seq'] });
  }));
  await ctx.close();

  const result = {
    date: new Date().toISOString(),
    chromium: browser.version(),
    dpr,
    slider_to_redraw_ms: stats(drawn),
    slider_to_next_frame_ms: stats(framed),
    slider_to_complete_ms: stats(complete),
    drag_60_inputs_per_s: drag,
    cold_load_to_first_chart_ms: { ...stats(cold), all: cold },
    sizes,
    gzip_total_bytes: gzipTotal,
    last_status: status,
    console_errors: errors,
  };

  console.log(`Aeropad web benchmark (headless ${browser.version()}, devicePixelRatio ${dpr})`);
  console.log(`  slider input → redraw      median ${ms(result.slider_to_redraw_ms.median)}, p95 ${ms(result.slider_to_redraw_ms.p95)}  (${moves} moves of #km/#xn; max ${ms(result.slider_to_redraw_ms.max)})`);
  console.log(`  slider input → next frame  median ${ms(result.slider_to_next_frame_ms.median)}, p95 ${ms(result.slider_to_next_frame_ms.p95)}`);
  console.log(`  slider input → all drawn  median ${ms(result.slider_to_complete_ms.median)}, p95 ${ms(result.slider_to_complete_ms.p95)}  (curves, then the step/stability lab)`);
  console.log(`  1 s drag at 60 inputs/s     ${drag.redraws} redraws for ${drag.inputs} inputs; last input → redraw ${ms(drag.lastInputToDraw)}`);
  console.log(`  cold load → first chart     median ${ms(result.cold_load_to_first_chart_ms.median)} (${cold.map((c) => c.toFixed(0)).join(', ')} ms)`);
  console.log(`  wasm + js gzip -9           ${(gzipTotal / 1024).toFixed(1)} KiB`);
  for (const s of sizes) console.log(`    ${s.file.padEnd(40)} ${(s.bytes / 1024).toFixed(1).padStart(7)} KiB  gzip ${(s.gzip / 1024).toFixed(1).padStart(6)} KiB`);
  console.log(`  status line: ${status}`);
  if (errors.length) console.log(`  console errors: ${errors.join(' | ')}`);
  writeJson(jsonOut, result);
} finally {
  await browser.close();
  stop();
}
