#!/usr/bin/env node
// Drag benchmark of Aeropad's page (reported, not a pass/fail test), at 1× and
// 4× CPU throttle (CDP Emulation.setCPUThrottlingRate):
//   - back-to-back drag: each move sent as soon as the previous move's curves are drawn
//     (the lab of the previous move may still be computing, as in a real drag);
//     input → curves redrawn, median and p95;
//   - a 1 s drag at 60 inputs/s: curve redraws, input → next curves redraw (median, p95),
//     last input → its curves drawn;
//   - long tasks (PerformanceObserver 'longtask') during each drag: count, longest, total;
//   - the worker and draw times the page reports in #status after each redraw.
// Redraws are counted by `data-curves-seq` on <body> when the page has it (only new
// steady answers), else by `data-render-seq` (every redraw, lab redraws included): the
// report says which.
// Needs a release build in dist/ (trunk build --release) and Debian's chromium.
//   node scripts/web-bench-drag.mjs [--port 8108] [--moves 40] [--throttle 1,4] [--dist dist]
//        [--compressed] [--viewport 1280x900] [--json bench-results/web-bench-drag.json]
// --viewport WxH: the window's size in CSS px (412x823: a phone, whose first screen
// shows the load chart only).
import { join } from 'node:path';
import { arg, chartsSettled, launchChromium, requireBuild, root, serve, stats, writeJson } from './bench-common.mjs';

// --dist: bench another build (e.g. the old main's dist, for before/after in one run).
const dist = arg('dist', join(root, 'dist'));
const port = Number(arg('port', 8108));
const moves = Number(arg('moves', 40));
const throttles = String(arg('throttle', '1,4')).split(',').map(Number);
const compressed = process.argv.includes('--compressed');
const [vw, vh] = String(arg('viewport', '1280x900')).split('x').map(Number);
const jsonOut = arg('json', join(root, 'bench-results', 'web-bench-drag.json'));

requireBuild(dist, 'web-bench-drag');

// Installed before the page's scripts: long tasks, redraw times and #status lines.
const probe = () => {
  window.__bench = { longtasks: [], redraws: [], status: [] };
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) window.__bench.longtasks.push([e.startTime, e.duration]);
    }).observe({ type: 'longtask', buffered: true });
  } catch { /* no longtask support: reported as null */ window.__bench.longtasks = null; }
  const watch = () => {
    const attr = () => (document.body.dataset.curvesSeq !== undefined ? 'curvesSeq' : 'renderSeq');
    let last = -1;
    new MutationObserver(() => {
      const seq = Number(document.body.dataset[attr()]);
      if (seq !== last) {
        last = seq;
        window.__bench.redraws.push(performance.now());
        const s = document.getElementById('status');
        window.__bench.status.push(s ? s.textContent : '');
      }
    }).observe(document.body, { attributes: true, attributeFilter: ['data-render-seq', 'data-curves-seq'] });
  };
  if (document.body) watch();
  else document.addEventListener('DOMContentLoaded', watch);
};

// "Model worker: 3.1 ms for 581 points (lab 0 ms) · charts drawn in 4.2 ms"
function parseStatus(lines) {
  const worker = [], lab = [], draw = [];
  for (const l of lines) {
    const w = /Model worker: ([\d.e+-]+) ms/.exec(l);
    const b = /lab ([\d.e+-]+) ms/.exec(l);
    const d = /drawn in ([\d.e+-]+) ms/.exec(l);
    if (w) worker.push(Number(w[1]));
    if (b) lab.push(Number(b[1]));
    if (d) draw.push(Number(d[1]));
  }
  return { worker_total_ms: stats(worker), worker_lab_ms: stats(lab), draw_ms: stats(draw) };
}

// Long tasks that started in [t0, t1] (page clock).
const longtasksIn = (lt, t0, t1) => {
  if (lt === null) return null;
  const d = lt.filter(([s]) => s >= t0 && s <= t1).map(([, dur]) => dur);
  return { count: d.length, longest_ms: d.length ? Math.max(...d) : 0, total_ms: d.reduce((a, b) => a + b, 0) };
};

// Each move sent once the previous move's curves are drawn.
async function backToBack(page, n) {
  return page.evaluate((n) => new Promise((resolve) => {
    const attr = document.body.dataset.curvesSeq !== undefined ? 'curvesSeq' : 'renderSeq';
    const el = document.getElementById('km');
    const lat = [];
    const s0 = window.__bench.status.length;
    const t0 = performance.now();
    let i = 0, seq = Number(document.body.dataset[attr]), tIn = 0;
    const next = () => {
      if (i === n) {
        obs.disconnect();
        resolve({ counter: attr, latencies: lat, t0, t1: performance.now(), status: window.__bench.status.slice(s0) });
        return;
      }
      el.value = String(100000 + 4000 * (i % 50) + (i % 2) * 1000);
      tIn = performance.now();
      el.dispatchEvent(new Event('input', { bubbles: true }));
      i++;
    };
    const obs = new MutationObserver(() => {
      const s = Number(document.body.dataset[attr]);
      if (s > seq) {
        seq = s;
        lat.push(performance.now() - tIn);
        next();
      }
    });
    obs.observe(document.body, { attributes: true, attributeFilter: ['data-render-seq', 'data-curves-seq'] });
    next();
  }), n);
}

// 60 inputs in 1 s; then wait until the last input's curves are drawn.
async function drag60(page) {
  return page.evaluate(() => new Promise((resolve) => {
    const attr = document.body.dataset.curvesSeq !== undefined ? 'curvesSeq' : 'renderSeq';
    const el = document.getElementById('km');
    const seq0 = Number(document.body.dataset[attr]);
    const r0 = window.__bench.redraws.length;
    const s0 = window.__bench.status.length;
    const inputs = [];
    const t0 = performance.now();
    const timer = setInterval(() => {
      el.value = String(120000 + 3000 * inputs.length);
      el.dispatchEvent(new Event('input', { bubbles: true }));
      inputs.push(performance.now());
      if (inputs.length === 60) {
        clearInterval(timer);
        const want = el.value;
        const last = inputs[59];
        const check = () => {
          const redraws = window.__bench.redraws.slice(r0);
          const after = redraws.filter((t) => t > last);
          const busy = document.getElementById('charts')?.getAttribute('aria-busy');
          if (new URLSearchParams(location.search).get('km') === want && after.length > 0 && busy !== 'true') {
            // Input → the first redraw after it (what the user sees change).
            const toNext = inputs.map((t) => redraws.find((r) => r > t)).map((r, k) => r - inputs[k]);
            resolve({
              counter: attr, inputs: inputs.length, t0, t1: performance.now(),
              redraws: Number(document.body.dataset[attr]) - seq0,
              redraws_during_drag: redraws.filter((t) => t <= last + 1000 / 60).length,
              input_to_next_redraw: toNext,
              last_input_to_drawn_ms: Math.min(...after) - last,
              status: window.__bench.status.slice(s0),
            });
          } else setTimeout(check, 5);
        };
        check();
      }
    }, 1000 / 60);
  }));
}

const { base, stop } = await serve(dist, port, compressed);
const browser = await launchChromium();
const errors = [];
const runs = [];
try {
  for (const rate of throttles) {
    // No service worker: its install (the precache download) would run beside the drags.
    const ctx = await browser.newContext({ viewport: { width: vw, height: vh }, serviceWorkers: 'block' });
    const page = await ctx.newPage();
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    const cdp = await ctx.newCDPSession(page);
    await cdp.send('Emulation.setCPUThrottlingRate', { rate });
    await page.addInitScript(probe);
    await page.goto(base);
    await page.waitForFunction(() => Number(document.body.dataset.renderSeq) >= 1, null, { timeout: 60_000 });
    await chartsSettled(page);
    await backToBack(page, 5); // warm-up
    const b2b = await backToBack(page, moves);
    await chartsSettled(page);
    const d60 = await drag60(page);
    const lt = await page.evaluate(() => window.__bench.longtasks);
    runs.push({
      cpu_throttle: rate,
      counter: b2b.counter === 'curvesSeq' ? 'data-curves-seq' : 'data-render-seq',
      back_to_back: {
        moves,
        input_to_curves_redrawn_ms: stats(b2b.latencies),
        longtasks: longtasksIn(lt, b2b.t0, b2b.t1),
        page_status: parseStatus(b2b.status),
      },
      drag_60_per_s: {
        inputs: d60.inputs,
        redraws: d60.redraws,
        redraws_during_drag: d60.redraws_during_drag,
        input_to_next_redraw_ms: stats(d60.input_to_next_redraw),
        last_input_to_drawn_ms: d60.last_input_to_drawn_ms,
        longtasks: longtasksIn(lt, d60.t0, d60.t1),
        page_status: parseStatus(d60.status),
      },
    });
    await ctx.close();
  }
  const result = {
    date: new Date().toISOString(),
    chromium: browser.version(),
    served: compressed ? 'scripts/serve-compressed.py' : 'python3 -m http.server',
    viewport: { width: vw, height: vh },
    runs,
    console_errors: errors,
  };
  console.log(JSON.stringify(result, null, 2));
  writeJson(jsonOut, result);
} finally {
  await browser.close();
  stop();
}
