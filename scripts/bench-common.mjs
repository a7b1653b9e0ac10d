// What the page benchmarks share (web-bench.mjs, web-bench-drag.mjs, web-bench-film.mjs,
// design-bench.mjs): flags, quantiles, a static server for a dist/ folder, Debian's
// headless Chromium and the JSON result file.
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

/** The repository root. */
export const root = join(dirname(fileURLToPath(import.meta.url)), '..');

/** The value after `--name` on the command line, else `dflt`. */
export function arg(name, dflt) {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 && process.argv[i + 1] !== undefined ? process.argv[i + 1] : dflt;
}

/** The options every page script takes: `--dist` (the build to serve), `--port` (where
 * to serve it; each script has its own default, so two can run at once) and `--throttle`
 * (Chrome's CPU slow-down, as `rate`). */
export function pageOptions(port, throttle = 1) {
  return {
    dist: arg('dist', join(root, 'dist')),
    port: Number(arg('port', port)),
    rate: Number(arg('throttle', throttle)),
  };
}

/** Linear-interpolated quantile `q` of `xs` (null when empty). */
export function quantile(xs, q) {
  if (xs.length === 0) return null;
  const s = [...xs].sort((a, b) => a - b);
  const pos = (s.length - 1) * q;
  const lo = Math.floor(pos), hi = Math.ceil(pos);
  return s[lo] + (s[hi] - s[lo]) * (pos - lo);
}

/** n, median, p95, min and max of `xs`. */
export function stats(xs) {
  return {
    n: xs.length,
    median: quantile(xs, 0.5),
    p95: quantile(xs, 0.95),
    min: xs.length ? Math.min(...xs) : null,
    max: xs.length ? Math.max(...xs) : null,
  };
}

/** Exit 2 with a message unless `dist` holds a built page. */
export function requireBuild(dist, script) {
  if (!existsSync(join(dist, 'index.html'))) {
    console.error(`${script}: ${dist}/index.html is missing: run \`trunk build --release\` first`);
    process.exit(2);
  }
}

/**
 * Serve `dist` on 127.0.0.1:`port` — `python3 -m http.server` (no compression) or, with
 * `compressed`, scripts/serve-compressed.py (gzip/br, as static hosts serve) — and wait
 * until it answers. Refuses a port something already answers on (a server left over by
 * a run that died would serve another build). Returns `{ base, stop }`.
 */
export async function serve(dist, port, compressed = false) {
  const args = compressed
    ? [join(root, 'scripts', 'serve-compressed.py'), '--port', String(port), '--dir', dist]
    : ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '--directory', dist];
  const base = `http://127.0.0.1:${port}/`;
  // A server left over on the port (a run that died without stopping its own) would
  // answer for this one and serve another build: refuse instead of measuring that.
  // (A server that was just stopped may answer for a few ms more: ask for up to 1 s.)
  let stale = true;
  for (let i = 0; i < 10 && stale; i++) {
    stale = await fetch(base).then(() => true, () => false);
    if (stale) await new Promise((r) => setTimeout(r, 100));
  }
  if (stale) throw new Error(`something already serves ${base}: stop it, or pick another --port`);
  const server = spawn('python3', args, { stdio: 'ignore' });
  // Up to 60 s: the compressing server compresses dist/ before it listens (~10 s the
  // first time after a build, then from its disk cache).
  for (let i = 0; i < 600; i++) {
    try {
      if ((await fetch(base + 'index.html')).ok) return { base, stop: () => server.kill() };
    } catch { /* not up yet */ }
    await new Promise((r) => setTimeout(r, 100));
  }
  server.kill();
  throw new Error(`static server on ${base} did not start`);
}

/** Write `value` as indented JSON to `path` (creating its folder) and say where. */
export function writeJson(path, value) {
  mkdirSync(dirname(path), { recursive: true });
  writeFileSync(path, JSON.stringify(value, null, 2) + '\n');
  console.log(`  (written to ${path})`);
}

/**
 * The page's renderer main thread in a Chrome trace's events: the first `CrRendererMain`
 * whose process ran script (a trace may name other renderers' threads too). Its
 * `thread_name` event, whose `pid` and `tid` pick the thread's events.
 */
export function rendererMain(events) {
  const ranScript = new Set(events.filter((e) => e.name === 'FunctionCall').map((e) => e.pid));
  return events.find((e) => e.ph === 'M' && e.name === 'thread_name' && e.args.name === 'CrRendererMain' &&
    ranScript.has(e.pid));
}

/** Debian's Chromium, headless (CHROMIUM overrides the path). */
export function launchChromium() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
}

/**
 * Resolve once the steady charts show the newest answer: `aria-busy="false"` on #charts
 * (every script waits for this after a load or a drag). `timeout` in ms, as Playwright's.
 */
export const chartsSettled = (page, timeout = 30_000) => page.waitForFunction(
  () => document.getElementById('charts')?.getAttribute('aria-busy') === 'false', null, { timeout });

/** 60 inputs of #km in 1 s (a drag), then 500 ms for the last answers. */
export const drag60Km = (page) => page.evaluate(() => new Promise((resolve) => {
  const el = document.getElementById('km');
  let n = 0;
  const t = setInterval(() => {
    el.value = String(120000 + 3000 * n);
    el.dispatchEvent(new Event('input', { bubbles: true }));
    if (++n === 60) { clearInterval(t); setTimeout(resolve, 500); }
  }, 1000 / 60);
}));
