#!/usr/bin/env node
// Screenshots of the built page (not a test): desktop 1280 px and phone 390 px (DPR 3),
// light and dark, default and the fig7 family with a picked point; and the README's
// overcompensation demo (fig11 at 120 N, the step-force lab paused mid-animation):
// `teaching-*.png`; the design map with a design run (`design-map.png`); a lesson step in
// presenter mode at 1920×1080 (`lesson-presenter.png`).
// Taken after the page signals a completed redraw (data-render-seq),
// never before the worker answered.
//   node tests/e2e/screenshots.mjs [OUTDIR=screenshots] [--port 8182] [--only teaching]
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';
import { mkdirSync, existsSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const dist = join(root, 'dist');
const out = process.argv[2] && !process.argv[2].startsWith('--') ? process.argv[2] : 'screenshots';
const pi = process.argv.indexOf('--port');
const port = pi > 0 ? Number(process.argv[pi + 1]) : 8182;
if (!existsSync(join(dist, 'index.html'))) {
  console.error('screenshots: build dist/ first (trunk build --release)');
  process.exit(2);
}
mkdirSync(out, { recursive: true });

const server = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '--directory', dist], { stdio: 'ignore' });
const base = `http://127.0.0.1:${port}/`;
for (let i = 0; i < 100; i++) {
  try { if ((await fetch(base)).ok) break; } catch { /* starting */ }
  await new Promise((r) => setTimeout(r, 100));
}
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync'],
});

const drawn = (page, after = 0) =>
  page.waitForFunction((n) => Number(document.body.dataset.renderSeq) > n, after);
const seq = (page) => page.evaluate(() => Number(document.body.dataset.renderSeq));

const shots = [
  { name: 'desktop', viewport: { width: 1280, height: 900 }, dpr: 1, scheme: 'light', path: '' },
  { name: 'desktop-fig7', viewport: { width: 1280, height: 900 }, dpr: 1, scheme: 'light', path: '?xn=-30&preset=fig7', pick: true },
  { name: 'desktop-dark-fig11', viewport: { width: 1280, height: 900 }, dpr: 1, scheme: 'dark', path: '?km=115000&xn=-17.5&preset=fig11', pick: true },
  { name: 'phone', viewport: { width: 390, height: 844 }, dpr: 3, scheme: 'light', path: '', full: true },
  // The overcompensation demo: the steady charts with the operating point, then the lab
  // paused at t ≈ 6 ms (mid-ringing), then the schematic and the dynamic stiffness.
  { name: 'teaching-overview', viewport: { width: 1280, height: 900 }, dpr: 1, scheme: 'light', path: '?preset=fig11&load=120&step=-20', lab: 6, scroll: null },
  { name: 'teaching-step-lab', viewport: { width: 1280, height: 900 }, dpr: 1, scheme: 'light', path: '?preset=fig11&load=120&step=-20', lab: 6, scroll: '#op-panel' },
  // A lesson step in presenter mode on a 1920×1080 projector, answer revealed.
  { name: 'lesson-presenter', viewport: { width: 1920, height: 1080 }, dpr: 1, scheme: 'light', path: '?lesson=overcompensation&step=1&presenter=1', lesson: true },
  { name: 'teaching-schematic', viewport: { width: 1280, height: 900 }, dpr: 1, scheme: 'light', path: '?preset=fig11&load=120&step=-20', lab: 6, scroll: '#lab .step-charts' },
  // The README's "Designing a valve": the map complete, the design for 150–250 N run.
  { name: 'design-map', viewport: { width: 1280, height: 1000 }, dpr: 1, scheme: 'light', path: '?map=1', design: true },
];
const oi = process.argv.indexOf('--only');
const only = oi > 0 ? process.argv[oi + 1] : null;
try {
  for (const s of shots.filter((x) => !only || x.name.startsWith(only))) {
    const ctx = await browser.newContext({ viewport: s.viewport, deviceScaleFactor: s.dpr, colorScheme: s.scheme });
    const page = await ctx.newPage();
    page.on('console', (m) => { if (m.type() === 'error') console.error(`${s.name}: console error: ${m.text()}`); });
    await page.goto(base + s.path);
    await drawn(page);
    if (s.pick) {
      const box = await page.locator('#chart-load').boundingBox();
      const n = await seq(page);
      await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.45);
      await drawn(page, n);
    }
    if (s.lesson) {
      // The worker's text for the step, then the step's own state drawn.
      await page.waitForSelector('#lesson-text[aria-busy="false"]', { timeout: 60_000 });
      await page.waitForFunction(() => document.getElementById('charts').getAttribute('aria-busy') === 'false', null, { timeout: 60_000 });
      const shown = page.locator('#lesson-show-answer');
      if (await shown.isVisible()) await shown.click();
      await page.waitForTimeout(500);
    }
    if (s.lab !== undefined) {
      // Slowest speed, restart, pause once the clock passes `lab` ms.
      await page.waitForFunction(() => document.getElementById('charts').getAttribute('aria-busy') === 'false');
      await page.selectOption('#step-speed', '0.001');
      await page.click('#step-restart');
      await page.waitForFunction((ms) => Number(document.getElementById('lab').dataset.stepT) >= ms, s.lab, { timeout: 30_000 });
      await page.click('#step-pause');
      if (s.scroll) {
        await page.locator(s.scroll).evaluate((el) => el.scrollIntoView({ block: 'start' }));
      } else {
        await page.evaluate(() => window.scrollTo(0, 0));
      }
      const n = await seq(page);
      await page.setViewportSize(s.viewport);
      await page.waitForTimeout(200);
      void n;
    }
    if (s.design) {
      await page.click('#design-run');
      await page.waitForFunction(() => document.getElementById('design-result').textContent.includes('gap spread'), null, { timeout: 60_000 });
      await page.waitForFunction(() => document.body.dataset.mapDoneMs !== undefined, null, { timeout: 60_000 });
      await page.waitForTimeout(300);
      await page.locator('#map-panel').evaluate((el) => el.scrollIntoView({ block: 'start' }));
    }
    const file = join(out, `${s.name}.png`);
    await page.screenshot({ path: file, fullPage: !!s.full });
    console.log(file);
    await ctx.close();
  }
} finally {
  await browser.close();
  server.kill();
}
