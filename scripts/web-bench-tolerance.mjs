#!/usr/bin/env node
// A tolerance study in the page against the same study natively (reported, never a
// pass/fail test). In turn, --runs times: the page (a fresh load of `--query`, then
// **Run** in the Tolerances panel; the study's time in its worker from
// #tolerance-panel[data-tol-ms], and click → result) and the release CLI on one thread
// (`RAYON_NUM_THREADS=1 aeropad tolerance …`: the page runs a study in one worker).
// Both: 2 000 parts with the Saltelli design over 150–250 N, k_m ±5 %, x_n ±1 µm,
// d_n ±0.01 mm, uniform, seed 1, spec 0.6 µm. Prints medians and the median ratio.
// Needs dist/ (trunk build --release) and target/release/aeropad
// (cargo build --release -p aeropad-cli).
//   node scripts/web-bench-tolerance.mjs [--port 8184] [--runs 3]
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { arg, launchChromium, pageOptions, requireBuild, root, serve, stats } from './bench-common.mjs';

const opt = { ...pageOptions(8184), runs: Number(arg('runs', 3)) };
const QUERY = '?tol=km:5%25&tol=xn:1&tol=dn:0.01&tspec=0.6';
const CLI = join(root, 'target', 'release', 'aeropad');
const CLI_ARGS = ['tolerance', '--tol', 'km=5%', '--tol', 'xn=1', '--tol', 'dn=0.01',
  '--load-min', '150', '--load-max', '250', '--spec-um', '0.6', '--samples', '2000', '--seed', '1'];

requireBuild(opt.dist, 'web-bench-tolerance');
if (!existsSync(CLI)) {
  console.error(`web-bench-tolerance: ${CLI} is missing (cargo build --release -p aeropad-cli)`);
  process.exit(1);
}
const { base, stop } = await serve(opt.dist, opt.port);
const browser = await launchChromium();

/** One study in the page: [worker ms, click → result ms]. */
async function inPage() {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  await page.goto(base + QUERY);
  await page.waitForFunction(() => document.getElementById('charts').getAttribute('aria-busy') === 'false');
  const t0 = Date.now();
  await page.locator('#tol-run').click();
  await page.waitForFunction(() => document.getElementById('tolerance-panel').dataset.tolState === 'done',
    null, { timeout: 300_000 });
  const wall = Date.now() - t0;
  const worker = Number(await page.locator('#tolerance-panel').getAttribute('data-tol-ms'));
  await page.close();
  return [worker, wall];
}

/** One study by the CLI on one thread, whole process [ms]. */
function native() {
  const t0 = process.hrtime.bigint();
  execFileSync(CLI, CLI_ARGS, { env: { ...process.env, RAYON_NUM_THREADS: '1' }, stdio: ['ignore', 'ignore', 'inherit'] });
  return Number(process.hrtime.bigint() - t0) / 1e6;
}

const rows = [];
try {
  for (let i = 0; i < opt.runs; i++) {
    const [worker, wall] = await inPage();
    const cli = native();
    rows.push({ worker, wall, cli, ratio: worker / cli });
    console.log(`run ${i + 1}: page worker ${worker.toFixed(0)} ms (click → result ${wall} ms), CLI 1 thread ${cli.toFixed(0)} ms`);
  }
} finally {
  await browser.close();
  stop();
}
const med = (k) => stats(rows.map((r) => r[k])).median;
console.log(`median: page worker ${med('worker').toFixed(0)} ms, click → result ${med('wall').toFixed(0)} ms, `
  + `CLI on one thread ${med('cli').toFixed(0)} ms; page / native ${med('ratio').toFixed(2)}× (median of the runs' ratios)`);
