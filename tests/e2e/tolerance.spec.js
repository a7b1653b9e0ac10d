// The Tolerances panel: the default tolerances run in the tolerance worker, the gap
// band goes on the load chart, the histogram, the yield and the sensitivity bars
// appear; Cancel stops a run; a bad tolerance gives a role="alert" and leaves the old
// result. Hooks: data-tol-state (idle, running, done, failed, cancelled) and
// data-tol-done (samples evaluated) on #tolerance-panel, data-render-seq on <body>.
import { test, expect } from '@playwright/test';
import { readFile } from 'node:fs/promises';
import { openApp, renderSeq, sampleCanvas, waitForRender, waitIdle, watchErrors } from './helpers.js';

const panel = (page) => page.locator('#tolerance-panel');

async function studyDone(page) {
  await expect(panel(page)).toHaveAttribute('data-tol-state', 'done', { timeout: 240_000 });
}

test('the_default_tolerances_give_a_band_a_histogram_a_yield_and_sensitivity_bars', async ({ page }) => {
  test.setTimeout(300_000);
  const errors = watchErrors(page);
  await openApp(page, '/');
  await waitIdle(page);
  await expect(page.locator('#tol-km')).toHaveValue('5%');
  await expect(page.locator('#tol-xn')).toHaveValue('1');
  const before = await sampleCanvas(page, 'chart-load');
  await panel(page).scrollIntoViewIfNeeded();
  const seq = await renderSeq(page);
  await page.locator('#tol-run').click();
  await expect(panel(page)).toHaveAttribute('data-tol-state', 'running');
  await expect(page.locator('#tol-progress-bar')).toBeVisible();
  await studyDone(page);
  await expect(page.locator('#tol-progress')).toBeHidden();
  await expect(page.locator('#tol-yield')).toContainText(/yield \d+(\.\d)? % \(95 % Wilson interval/);
  await expect(page.locator('#tol-charts')).toBeVisible();
  expect((await sampleCanvas(page, 'chart-tol-hist')).differingFraction).toBeGreaterThan(0.005);
  expect((await sampleCanvas(page, 'chart-tol-sens')).differingFraction).toBeGreaterThan(0.005);
  await expect(page.locator('#desc-tol-hist')).toContainText('spec at 0.9 µm');
  await expect(page.locator('#desc-tol-sens')).toContainText('most influential first');
  for (const symbol of ['k_m', 'x_n', 'd_n']) await expect(page.locator('#desc-tol-sens')).toContainText(symbol);
  await expect(page.locator('#desc-tol-band')).toContainText('5–95 % band');
  // The band is drawn on the load chart.
  await waitForRender(page, seq);
  const after = await sampleCanvas(page, 'chart-load');
  expect(after.hash, 'the gap band changes the load chart').not.toBe(before.hash);
  // The result travels as CSV (the band) and SVG (each chart).
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#tol-csv')]);
  const csvText = await readFile(await csv.path(), 'utf8');
  expect(csvText.split('\n')[0]).toBe('load_n,h05_um,h50_um,h95_um');
  expect(csvText.trim().split('\n').length).toBe(22);
  for (const id of ['tol-svg-hist', 'tol-svg-sens']) {
    const [svg] = await Promise.all([page.waitForEvent('download'), page.click(`#${id}`)]);
    expect(await readFile(await svg.path(), 'utf8')).toContain('<svg');
  }
  expect(errors).toEqual([]);
});

test('cancel_stops_a_running_study', async ({ page }) => {
  test.setTimeout(120_000);
  const errors = watchErrors(page);
  await openApp(page, '/');
  await waitIdle(page);
  await panel(page).scrollIntoViewIfNeeded();
  await page.locator('#tol-run').click();
  await expect(panel(page)).toHaveAttribute('data-tol-state', 'running');
  // Wait for some progress, then cancel.
  await expect.poll(async () => Number(await panel(page).getAttribute('data-tol-done')), { timeout: 60_000 }).toBeGreaterThan(0);
  await page.locator('#tol-cancel').click();
  await expect(panel(page)).toHaveAttribute('data-tol-state', 'cancelled');
  await expect(page.locator('#tol-status')).toHaveText('The study was cancelled.');
  await expect(page.locator('#tol-progress')).toBeHidden();
  await expect(page.locator('#tol-cancel')).toBeHidden();
  const done = await panel(page).getAttribute('data-tol-done');
  await page.waitForTimeout(1500);
  expect(await panel(page).getAttribute('data-tol-done'), 'no progress after the cancel').toBe(done);
  await expect(panel(page)).toHaveAttribute('data-tol-state', 'cancelled');
  await expect(page.locator('#tol-yield')).toBeHidden();
  expect(errors).toEqual([]);
});

test('a_bad_tolerance_shows_an_alert_and_keeps_the_old_result', async ({ page }) => {
  test.setTimeout(300_000);
  await openApp(page, '/?tol=km:5%25&tol=xn:1');
  await waitIdle(page);
  await expect(page.locator('#tol-dn')).toHaveValue('');
  await panel(page).scrollIntoViewIfNeeded();
  await page.locator('#tol-run').click();
  await studyDone(page);
  const yieldText = await page.locator('#tol-yield').textContent();
  await page.locator('#tol-km').fill('-5%');
  const alert = page.locator('#tol-alert');
  await expect(alert).toBeVisible();
  await expect(alert).toHaveAttribute('role', 'alert');
  await expect(alert).toContainText('`km`');
  await expect(page.locator('#tol-km')).toHaveAttribute('aria-invalid', 'true');
  // The URL keeps the value in force, the result stays, Run is refused while it lasts.
  await expect(page).toHaveURL(/tol=km(:|%3A)5%25/);
  await page.locator('#tol-run').click();
  await expect(panel(page)).toHaveAttribute('data-tol-state', 'done');
  await expect(page.locator('#tol-yield')).toHaveText(yieldText);
  await page.locator('#tol-km').fill('abc');
  await expect(alert).toContainText('not a number');
  await page.locator('#tol-spec').fill('0');
  await expect(alert).toContainText('spec');
  // Good values clear the alert and go into the URL.
  await page.locator('#tol-km').fill('2%');
  await page.locator('#tol-spec').fill('0.4');
  await expect(alert).toBeHidden();
  await expect(page).toHaveURL(/tol=km(:|%3A)2%25/);
  await expect(page).toHaveURL(/tspec=0\.4/);
});

test('design_for_yield_shows_the_robust_design_beside_the_nominal_one', async ({ page }) => {
  test.setTimeout(300_000);
  const errors = watchErrors(page);
  await openApp(page, '/?tol=km:5%25&tol=xn:1');
  await waitIdle(page);
  await panel(page).scrollIntoViewIfNeeded();
  await page.locator('#tol-design').click();
  await expect(page.locator('#tol-progress-text')).toContainText('design for yield');
  await studyDone(page);
  const result = page.locator('#tol-result');
  await expect(result).toContainText('Design for yield (judged on 200 parts): k_m ');
  await expect(result).toContainText('nominal design k_m 180000 N/m, x_n -20 µm');
  expect(errors).toEqual([]);
});
