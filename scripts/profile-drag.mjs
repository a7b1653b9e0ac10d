#!/usr/bin/env node
// Where a drag's main-thread time goes: a CDP CPU profile of the page during a
// 1 s drag of #km at 60 inputs/s, summed by function (self time and total time), plus the
// long tasks seen. With `--phase load`: the same for the page load instead (navigation
// until the first curves are drawn and 2 s more), what Lighthouse's blocking time counts. Wasm functions have names only in a build whose name section survives
// (wasm-opt off), e.g. `sed 's/data-wasm-opt="[z3]"/data-wasm-opt="0"/' index.html >
// prof.html && trunk build prof.html --release --dist /tmp/prof-dist`.
//   node scripts/profile-drag.mjs [--dist /tmp/prof-dist] [--port 8109] [--throttle 1] [--phase drag|load]
//        [--top 40] [--children app::start] [--json bench-results/profile-drag.json]
import { join } from 'node:path';
import { arg, chartsSettled, drag60Km, launchChromium, requireBuild, root, serve, writeJson } from './bench-common.mjs';

const dist = arg('dist', join(root, 'dist'));
const port = Number(arg('port', 8109));
const rate = Number(arg('throttle', 1));
const top = Number(arg('top', 40));
const phase = arg('phase', 'drag');
// --children NAME: also the time of the direct callees of every function whose name
// contains NAME (e.g. `app::start`), to see inside one entry point.
const childrenOf = arg('children', null);
const jsonOut = arg('json', join(root, 'bench-results', 'profile-drag.json'));
requireBuild(dist, 'profile-drag');

const probe = () => {
  window.__lt = [];
  new PerformanceObserver((l) => { for (const e of l.getEntries()) window.__lt.push(e.duration); })
    .observe({ type: 'longtask', buffered: true });
};

// Self and total time per function name from a CDP profile.
function summarise(profile) {
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const parent = new Map();
  for (const n of profile.nodes) for (const c of n.children || []) parent.set(c, n.id);
  const dt = new Map();
  profile.samples.forEach((id, i) => dt.set(id, (dt.get(id) || 0) + (profile.timeDeltas[i] || 0)));
  const self = new Map(), total = new Map();
  const name = (n) => `${n.callFrame.functionName || '(anonymous)'} ${n.callFrame.url.split('/').pop()}`;
  for (const [id, us] of dt) {
    const n = byId.get(id);
    self.set(name(n), (self.get(name(n)) || 0) + us);
    const seen = new Set();
    for (let k = id; k !== undefined; k = parent.get(k)) {
      const nm = name(byId.get(k));
      if (!seen.has(nm)) { seen.add(nm); total.set(nm, (total.get(nm) || 0) + us); }
    }
  }
  const rows = (m) => [...m].sort((a, b) => b[1] - a[1]).slice(0, top).map(([f, us]) => [f, +(us / 1000).toFixed(1)]);
  // Time under each direct callee of the nodes named like `childrenOf`.
  const under = new Map();
  const subtree = new Map();
  const timeOf = (id) => {
    if (!subtree.has(id)) {
      const n = byId.get(id);
      subtree.set(id, (dt.get(id) || 0) + (n.children || []).reduce((a, c) => a + timeOf(c), 0));
    }
    return subtree.get(id);
  };
  if (childrenOf) {
    for (const n of profile.nodes) {
      if (!name(n).includes(childrenOf)) continue;
      for (const c of n.children || []) under.set(name(byId.get(c)), (under.get(name(byId.get(c))) || 0) + timeOf(c));
    }
  }
  return { self_ms: rows(self), total_ms: rows(total), children_ms: childrenOf ? rows(under) : undefined };
}

const { base, stop } = await serve(dist, port);
const browser = await launchChromium();
try {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await ctx.newPage();
  const cdp = await ctx.newCDPSession(page);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate });
  await page.addInitScript(probe);
  const drawn = () => chartsSettled(page, 60_000);
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
  if (phase === 'load') {
    await cdp.send('Profiler.start');
    await page.goto(base);
    await drawn();
    await page.waitForTimeout(2000);
  } else {
    await page.goto(base);
    await drawn();
    await page.waitForTimeout(1500);
    await page.evaluate(() => { window.__lt = []; });
    await cdp.send('Profiler.start');
    await drag60Km(page);
  }
  const { profile } = await cdp.send('Profiler.stop');
  const longtasks = await page.evaluate(() => window.__lt.map((d) => Math.round(d)));
  const result = { phase, cpu_throttle: rate, longtasks_ms: longtasks, ...summarise(profile) };
  writeJson(jsonOut, result);
  console.log(`long tasks (ms): ${longtasks.join(' ')}`);
  console.log('\nself time (ms):');
  for (const [f, ms] of result.self_ms) console.log(`${String(ms).padStart(8)}  ${f}`);
  console.log('\ntotal time (ms):');
  for (const [f, ms] of result.total_ms) console.log(`${String(ms).padStart(8)}  ${f}`);
  if (result.children_ms) {
    console.log(`\nunder ${childrenOf} (ms):`);
    for (const [f, ms] of result.children_ms) console.log(`${String(ms).padStart(8)}  ${f}`);
  }
} finally {
  await browser.close();
  stop();
}
