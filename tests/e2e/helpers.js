// Shared helpers of the end-to-end tests: console-error collection, the
// data-render-seq test hook, canvas pixel sampling, CSV downloads and axe-core.
import { expect } from '@playwright/test';
import AxeBuilder from '@axe-core/playwright';
import { readFile } from 'node:fs/promises';

/**
 * The page's axe-core violations as short lines (rule, impact, targets), for readable
 * failures: `expect(await axeViolations(page)).toEqual([])`. The wrapper injects axe
 * past the page's strict CSP itself.
 */
export async function axeViolations(page) {
  const results = await new AxeBuilder({ page }).analyze();
  return results.violations.map((v) => `${v.id} (${v.impact}): ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
}

/** Collect console errors and uncaught page errors (from the page and its worker). */
export function watchErrors(page) {
  const errors = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') errors.push(`console: ${msg.text()}`);
  });
  page.on('pageerror', (err) => errors.push(`pageerror: ${err.message}`));
  page.on('worker', (worker) => {
    worker.on('console', (msg) => {
      if (msg.type() === 'error') errors.push(`worker console: ${msg.text()}`);
    });
  });
  return errors;
}

/** The value of the `data-render-seq` test hook on <body>. */
export async function renderSeq(page) {
  return page.evaluate(() => Number(document.body.dataset.renderSeq || 0));
}

/** Wait until the page has completed a redraw after `after` (default: any redraw). */
export async function waitForRender(page, after = 0) {
  await page.waitForFunction((n) => Number(document.body.dataset.renderSeq || 0) > n, after);
  return renderSeq(page);
}

/** Wait until no request is in flight or pending: the drawn charts are the current state's. */
export async function waitIdle(page) {
  await expect(page.locator('#charts')).toHaveAttribute('aria-busy', 'false');
}

/** Open `path` and wait for the first drawn charts. */
export async function openApp(page, path = '/') {
  await page.goto(path);
  await waitForRender(page, 0);
}

/**
 * Bring canvas `id` near the screen, as a reader scrolling to it does, and wait until it
 * shows the newest state: a canvas far from the screen is drawn only when it comes
 * within half a screen, and carries `data-stale` until then.
 */
export async function showCanvas(page, id) {
  const canvas = page.locator(`#${id}`);
  await canvas.scrollIntoViewIfNeeded();
  await expect(canvas).not.toHaveAttribute('data-stale');
}

/**
 * Sample a canvas (brought near the screen first: `showCanvas`): backing size, CSS size,
 * how many pixels differ from the corner (background) colour, and how many distinct
 * colours there are (4-bit per channel).
 */
export async function sampleCanvas(page, id) {
  await showCanvas(page, id);
  return page.evaluate((canvasId) => {
    const c = document.getElementById(canvasId);
    const ctx = c.getContext('2d');
    const { width, height } = c;
    const data = ctx.getImageData(0, 0, width, height).data;
    const bg = [data[0], data[1], data[2]];
    let differing = 0;
    const colours = new Set();
    let hash = 0;
    for (let i = 0; i < data.length; i += 4) {
      const r = data[i], g = data[i + 1], b = data[i + 2];
      if (Math.abs(r - bg[0]) + Math.abs(g - bg[1]) + Math.abs(b - bg[2]) > 24) differing++;
      colours.add(((r >> 4) << 8) | ((g >> 4) << 4) | (b >> 4));
      hash = (hash * 31 + r * 7 + g * 3 + b) >>> 0;
    }
    const rect = c.getBoundingClientRect();
    return {
      width, height,
      cssWidth: rect.width, cssHeight: rect.height, left: rect.left, top: rect.top,
      dpr: window.devicePixelRatio,
      differingFraction: differing / (width * height),
      colours: colours.size,
      hash,
    };
  }, id);
}

export const CHART_IDS = ['chart-load', 'chart-flow', 'chart-membrane', 'chart-stiffness'];

/** Every chart has real content: many colours and a fair share of non-background pixels. */
export async function expectChartsDrawn(page) {
  for (const id of CHART_IDS) {
    const s = await sampleCanvas(page, id);
    expect(s.width, `${id} backing width`).toBeGreaterThan(100);
    expect(s.colours, `${id} colours`).toBeGreaterThan(12);
    expect(s.differingFraction, `${id} drawn pixels`).toBeGreaterThan(0.03);
  }
}

/** Click "CSV" (once the newest answer is drawn) and return the downloaded text. */
export async function downloadCsv(page) {
  await waitIdle(page);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
  expect(download.suggestedFilename()).toBe('aeropad-curves.csv');
  const path = await download.path();
  return readFile(path, 'utf8');
}

/** Distinct values of the `series` column (the last one) of a CSV export. */
export function csvSeries(csv) {
  const lines = csv.trim().split('\n');
  const header = lines[0].split(',');
  expect(header[header.length - 1]).toBe('series');
  const seen = new Set();
  for (const line of lines.slice(1)) {
    // The series label is the last field; labels with commas are quoted.
    const m = line.match(/,("(?:[^"]|"")*"|[^,]*)$/);
    seen.add(m[1].replace(/^"|"$/g, '').replace(/""/g, '"'));
  }
  return [...seen];
}

/** Set a control's number field as a user typing would (fires `input`, then `change`). */
export async function typeValue(page, key, value) {
  const field = page.locator(`#${key}-num`);
  await field.fill(String(value));
  await field.press('Enter');
}
