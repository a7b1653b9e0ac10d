// One engine's run of the cross-engine suite under node's test runner: the core checks
// (checks.js) and the width sweep (sweep.js), the same code in every engine. Each
// engine file (chromium.test.js, firefox.test.js, webkit.test.js) calls `engineSuite`.
//
// The site is served from dist/ (build it first: scripts/e2e.sh or
// `trunk build --release && node scripts/postbuild.mjs`) by python3's http.server on a
// free port of 127.0.0.1, or taken from AEROPAD_ENGINES_URL. A check an engine cannot
// run is reported as a skip with its reason, never left out. At the end the engine's
// version and its counts are printed and written to test-results/engines/<engine>.json.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { mkdir, writeFile } from 'node:fs/promises';
import { freePort } from './local.js';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { CORE_CHECKS } from './checks.js';
import { SWEEP_STATES, describeFailures, sweep, sweepWidths } from './sweep.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const DIST = path.join(ROOT, 'dist');
const RESULTS = path.join(ROOT, 'test-results', 'engines');

/** Serve dist/ with python3's http.server; { base, stop }. */
async function serveDist() {
  if (process.env.AEROPAD_ENGINES_URL) return { base: process.env.AEROPAD_ENGINES_URL.replace(/\/$/, ''), stop() {} };
  if (!existsSync(path.join(DIST, 'index.html')) || !existsSync(path.join(DIST, 'aeropad-offline.html'))) {
    throw new Error('dist/ is not built: run `trunk build --release && node scripts/postbuild.mjs` (scripts/e2e.sh does)');
  }
  const port = await freePort();
  const server = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '--directory', DIST],
    { stdio: 'ignore' });
  const base = `http://127.0.0.1:${port}`;
  const end = Date.now() + 15_000;
  for (;;) {
    try {
      const res = await fetch(`${base}/index.html`);
      if (res.ok) break;
    } catch {
      // not up yet
    }
    if (Date.now() > end) throw new Error('the static server did not start');
    await new Promise((r) => setTimeout(r, 100));
  }
  return { base, stop: () => server.kill() };
}

/**
 * Register the suite of one engine. `config`: { engine (short name), title,
 * launch({ onPid }) → driver, skips: { [check name]: reason } for checks this engine
 * cannot run, extraSkips: [{ name, reason }] for parts of a check it cannot see }.
 */
export function engineSuite(config) {
  const counts = { run: 0, passed: 0, skipped: 0, failed: 0 };
  const sweepResults = {};
  const notes = {};
  const pids = [];
  let d;
  let server;

  // If the runner is stopped (a time limit), end the browser and the driver too.
  const killAll = () => {
    for (const pid of pids) {
      try { process.kill(-pid, 'SIGKILL'); } catch { /* not a group leader */ }
      try { process.kill(pid, 'SIGKILL'); } catch { /* gone */ }
    }
  };
  process.once('SIGTERM', () => { killAll(); process.exit(143); });
  process.once('SIGINT', () => { killAll(); process.exit(130); });

  /** A test that counts itself; `fn` may return a note for the summary. */
  const check = (name, timeout, fn) => test(name, { timeout }, async (t) => {
    const reason = config.skips?.[name];
    if (reason) {
      counts.skipped++;
      t.skip(reason);
      return;
    }
    if (!d) throw new Error(`${config.title} did not start`);
    counts.run++;
    try {
      const note = await fn(t);
      if (note) {
        notes[name] = note;
        t.diagnostic(note);
      }
      counts.passed++;
    } catch (err) {
      counts.failed++;
      throw err;
    }
  });

  describe(config.title, () => {
    before(async () => {
      server = await serveDist();
      d = await config.launch({ onPid: (pid) => pids.push(pid) });
      await d.resize(1280, 900);
      console.log(`[engines] ${config.title}: ${d.version}`);
    }, { timeout: 90_000 });

    after(async () => {
      if (d) await d.close().catch(() => {});
      killAll();
      if (server) server.stop();
      const summary = { engine: config.engine, title: config.title, version: d?.version ?? 'did not start', ...counts, sweep: sweepResults, notes };
      await mkdir(RESULTS, { recursive: true });
      await writeFile(path.join(RESULTS, `${config.engine}.json`), `${JSON.stringify(summary, null, 2)}\n`);
      console.log(`[engines] ${config.title} ${summary.version}: ${counts.run} checks run, ${counts.passed} passed, ${counts.failed} failed, ${counts.skipped} skipped`);
    });

    const ctx = () => ({ base: server.base, dist: DIST, assert });
    for (const c of CORE_CHECKS) {
      check(c.name, 200_000, () => c.run(d, ctx()));
    }
    for (const s of config.extraSkips ?? []) {
      test(s.name, (t) => {
        counts.skipped++;
        t.skip(s.reason);
      });
    }
    const widths = sweepWidths();
    for (const state of SWEEP_STATES) {
      check(`no sideways scroll at ${widths.length} widths (320–1920 px): ${state.name}`, 300_000, async () => {
        await d.resize(1280, 900);
        await state.open(d, server.base);
        const failures = await sweep(d, widths);
        sweepResults[state.name] = { widths: widths.length, scrolling: failures.map((f) => f.width) };
        const lines = describeFailures(failures);
        console.log(`[sweep] ${config.title}, ${state.name}: ${failures.length} of ${widths.length} widths scroll sideways`
          + lines.map((l) => `\n  ${l}`).join(''));
        assert.equal(failures.length, 0, `${failures.length} widths scroll sideways:\n${lines.join('\n')}`);
        return `0 of ${widths.length} widths scroll sideways`;
      });
    }
  });
}
