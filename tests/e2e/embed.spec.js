// Embed mode (?embed=1), chart descriptions, "Show as table",
// SVG export, and axe on the embed page.
import { test, expect } from '@playwright/test';
import { readFile } from 'node:fs/promises';
import { axeViolations, openApp, waitForRender, waitIdle, renderSeq, downloadCsv, CHART_IDS } from './helpers.js';

test('?embed=1 shows the four charts and the two sliders only, and links to the full app', async ({ page }) => {
  await openApp(page, '/?embed=1&preset=fig11');
  await expect(page.locator('html')).toHaveAttribute('data-embed', '1');
  for (const id of CHART_IDS) await expect(page.locator(`#${id}`)).toBeVisible();
  await expect(page.locator('#km')).toBeVisible();
  await expect(page.locator('#xn')).toBeVisible();
  for (const sel of ['#lab', '#op-panel', '#readout-h', '#export-h', '#copy-link', '#presets-h']) {
    await expect(page.locator(sel).first()).toBeHidden();
  }
  const open = page.getByRole('link', { name: 'Open in Aeropad' });
  await expect(open).toBeVisible();
  await expect(open).toHaveAttribute('target', '_blank');
  await expect(open).toHaveAttribute('rel', /noopener/);
  let href = await open.getAttribute('href');
  expect(href).toContain('preset=fig11');
  expect(href).not.toContain('embed');

  // Moving #km: the link follows, the address bar keeps embed=1.
  const seq = await renderSeq(page);
  await page.locator('#km').focus();
  await page.keyboard.press('ArrowRight');
  await waitForRender(page, seq);
  const km = await page.locator('#km-num').inputValue();
  await expect(open).toHaveAttribute('href', new RegExp(`km=${km}`));
  await expect(page).toHaveURL(/embed=1/);
  href = await open.getAttribute('href');
  expect(href).not.toContain('embed');
});

test('Copy embed code gives an iframe of the current state', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']).catch(() => {});
  await openApp(page, '/?preset=fig11');
  await page.click('#copy-embed');
  const field = page.locator('#embed-code');
  await expect(field).toBeVisible();
  const snippet = await field.inputValue();
  const m = snippet.match(/^<iframe src="([^"]*)" title="Aeropad" width="\d+" height="\d+"><\/iframe>$/);
  expect(m).not.toBeNull();
  // The src is the page's current state plus embed=1 (attribute-escaped `&amp;`).
  const src = new URL(m[1].replaceAll('&amp;', '&'));
  expect(m[1]).not.toMatch(/&(?!amp;)/);
  expect(src.searchParams.get('embed')).toBe('1');
  src.searchParams.delete('embed');
  const here = new URL(page.url());
  expect(src.searchParams.get('preset')).toBe('fig11');
  // Every key of the address bar is in the snippet with the same value (the snippet may
  // also spell out values the preset implies, such as km and xn).
  for (const [k, v] of here.searchParams) expect(src.searchParams.get(k)).toBe(v);
});

test('the chart descriptions are referenced by the canvases and change when #km moves', async ({ page }) => {
  await openApp(page);
  await waitIdle(page);
  for (const id of CHART_IDS) {
    const ref = await page.locator(`#${id}`).getAttribute('aria-describedby');
    expect(ref).toBeTruthy();
    await expect(page.locator(`#${ref}`)).not.toBeEmpty();
  }
  const desc = page.locator('#desc-load');
  await expect(desc).toContainText('Load capacity');
  const before = await desc.textContent();
  const seq = await renderSeq(page);
  await page.locator('#km-num').fill('400000');
  await page.locator('#km-num').press('Enter');
  await waitForRender(page, seq);
  await waitIdle(page);
  await expect(desc).not.toHaveText(before);
});

test('Show as table lists the load curve\'s points', async ({ page }) => {
  await openApp(page);
  await waitIdle(page);
  const toggle = page.locator('#table-toggle-load');
  await expect(toggle).toHaveAttribute('aria-expanded', 'false');
  await expect(page.locator('#table-load')).toBeHidden();
  await toggle.click();
  await expect(toggle).toHaveAttribute('aria-expanded', 'true');
  await expect(toggle).toHaveAttribute('aria-controls', 'table-load');
  const table = page.locator('#table-load table');
  await expect(table).toBeVisible();
  const headers = await table.locator('thead th').allTextContents();
  const gapCol = headers.findIndex((h) => h.includes('µm'));
  expect(gapCol).toBeGreaterThanOrEqual(0);
  const rows = await table.locator('tbody tr').evaluateAll((trs) =>
    trs.map((tr) => [...tr.children].map((td) => td.textContent)));
  // The rows are the CSV's points (inside the gap window): each gap is one of the CSV's.
  const csv = (await downloadCsv(page)).trim().split('\n');
  const hCol = csv[0].split(',').indexOf('h_um');
  const csvGaps = new Set(csv.slice(1).map((l) => Number(l.split(',')[hCol]).toFixed(2)));
  expect(rows.length).toBeGreaterThan(20);
  expect(rows.length).toBeLessThanOrEqual(csv.length - 1);
  for (const r of rows) expect(csvGaps.has(Number(r[gapCol].replace('−', '-')).toFixed(2))).toBe(true);
  await toggle.click();
  await expect(page.locator('#table-load')).toBeHidden();
});

test('SVG downloads of the steady charts start with <svg', async ({ page }) => {
  await openApp(page);
  await waitIdle(page);
  for (const name of ['load', 'flow', 'membrane', 'stiffness']) {
    const button = page.locator(`#svg-${name}`);
    const label = await button.getAttribute('aria-label');
    expect(label.toLowerCase()).toContain((await button.innerText()).trim().toLowerCase());
    const [download] = await Promise.all([page.waitForEvent('download'), button.click()]);
    expect(download.suggestedFilename()).toBe(`aeropad-${name}.svg`);
    const text = await readFile(await download.path(), 'utf8');
    expect(text.trimStart().startsWith('<svg')).toBe(true);
  }
});

test('axe: zero violations on the embed page', async ({ page }) => {
  await page.goto('/?embed=1&preset=fig11');
  await waitForRender(page, 0);
  await waitIdle(page);
  expect(await axeViolations(page)).toEqual([]);
});

test('the live region speaks the operating point after the slider stops, not on input', async ({ page }) => {
  await openApp(page);
  await waitIdle(page);
  const live = page.locator('#op-announce');
  await expect(live).toHaveAttribute('aria-live', 'polite');
  const seq = await renderSeq(page);
  await page.evaluate(() => {
    const km = document.getElementById('km');
    km.value = String(Number(km.value) + 20000);
    km.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await waitForRender(page, seq);
  await waitIdle(page);
  await expect(live).toHaveText('');
  await page.evaluate(() => document.getElementById('km').dispatchEvent(new Event('change', { bubbles: true })));
  await expect(live).toHaveText(/^Operating point: gap [\d.]+ µm, stiffness .+\.$/);
});
