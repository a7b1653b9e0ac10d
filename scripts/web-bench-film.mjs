#!/usr/bin/env node
// Browser benchmark of the distributed film on the page (reported, not a
// pass/fail test). For each configuration, fresh page loads with `film=reynolds` (and
// one with the lumped film for the field alone) read the worker's own times from the
// page's hooks once the curves and the pressure map are drawn:
//   - #status[data-primary-ms]: the primary curve in the worker (the 2-D curve with
//     film=reynolds), #status[data-worker-ms]: the whole answer (family, lumped
//     comparison curves, passive pad, lab);
//   - #chart-pressure[data-field-ms]: one 2-D field solve in the worker (0.25 mm cell);
//   - ms from navigation to the first drawn curves and to the first drawn map.
// Needs a release build in dist/ (trunk build --release) and Debian's chromium.
//   node scripts/web-bench-film.mjs [--port 8183] [--runs 5] [--json out.json]
import { join } from 'node:path';
import { arg, launchChromium, requireBuild, root, serve, stats, writeJson } from './bench-common.mjs';

const dist = join(root, 'dist');
const port = Number(arg('port', 8183));
const runs = Number(arg('runs', 5));
const jsonOut = arg('json', join(root, 'bench-results', 'web-bench-film.json'));

requireBuild(dist, 'web-bench-film');
const { base, stop } = await serve(dist, port);
const browser = await launchChromium();

// performance.now() of the first drawn curves and the first drawn map.
const probe = () => {
  const watch = () => {
    const obs = new MutationObserver(() => {
      if (window.__curvesMs === undefined && Number(document.body.dataset.curvesSeq) >= 1) {
        window.__curvesMs = performance.now();
      }
      const map = document.getElementById('chart-pressure');
      if (window.__mapMs === undefined && map && Number(map.dataset.fieldSeq) >= 1) {
        window.__mapMs = performance.now();
      }
    });
    obs.observe(document.documentElement, { attributes: true, subtree: true });
  };
  if (document.body) watch();
  else document.addEventListener('DOMContentLoaded', watch);
};

async function once(query) {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  await ctx.addInitScript(probe);
  const page = await ctx.newPage();
  await page.goto(base + query);
  await page.waitForFunction(() => {
    const map = document.getElementById('chart-pressure');
    return document.getElementById('charts').getAttribute('aria-busy') === 'false'
      && Number(map.dataset.fieldSeq) >= 1 && window.__mapMs !== undefined;
  }, null, { timeout: 120_000 });
  const r = await page.evaluate(() => {
    const st = document.getElementById('status');
    return {
      primary_ms: Number(st.dataset.primaryMs),
      worker_ms: Number(st.dataset.workerMs),
      field_ms: Number(document.getElementById('chart-pressure').dataset.fieldMs),
      first_curves_ms: window.__curvesMs,
      first_map_ms: window.__mapMs,
      status: st.textContent,
    };
  });
  await ctx.close();
  return r;
}

const configs = [
  ['default, film=reynolds', '?film=reynolds'],
  ['fig7 family, film=reynolds', '?film=reynolds&preset=fig7'],
  ['fig10 family, film=reynolds', '?film=reynolds&preset=fig10'],
  ['fig11 family, film=reynolds', '?film=reynolds&preset=fig11'],
  ['default, lumped film', '?'],
];
const out = { runs, results: {} };
try {
  for (const [name, query] of configs) {
    const rs = [];
    for (let i = 0; i < runs; i++) rs.push(await once(query));
    const pick = (k) => stats(rs.map((r) => r[k]));
    out.results[name] = {
      primary_ms: pick('primary_ms'),
      worker_ms: pick('worker_ms'),
      field_ms: pick('field_ms'),
      first_curves_ms: pick('first_curves_ms'),
      first_map_ms: pick('first_map_ms'),
      last_status: rs[rs.length - 1].status,
    };
    const s = out.results[name];
    const f = (x) => `${x.median.toFixed(1)} ms [${x.min.toFixed(1)}, ${x.max.toFixed(1)}]`;
    console.log(`${name}: primary curve ${f(s.primary_ms)}; whole answer ${f(s.worker_ms)}; `
      + `field ${f(s.field_ms)}; first curves at ${f(s.first_curves_ms)}, first map at ${f(s.first_map_ms)}`);
  }
  writeJson(jsonOut, out);
} finally {
  await browser.close();
  stop();
}
