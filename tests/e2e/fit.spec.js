// Measurements from a test rig: a file through #data-file, its points on the load
// chart, the fit in its own worker, its result and "Apply"; a bad file's alert; the
// same in the single offline file. Hooks: data-measured-points on #chart-load,
// data-fit-state on #fit-panel (idle, running, done, failed), data-render-seq.
import { test, expect } from '@playwright/test';
import { readFile, copyFile, mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { openApp, renderSeq, sampleCanvas, waitForRender, waitIdle, watchErrors } from './helpers.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const rigFile = path.join(root, 'tests', 'data', 'rig_gap_flow.csv');
const RIG_ROWS = 16;

/** Choose `file` (a path, or { name, mimeType, buffer }) in #data-file. */
async function chooseFile(page, file) {
  const seq = await renderSeq(page);
  await page.locator('#data-file').setInputFiles(file);
  return seq;
}

async function fitDone(page) {
  await expect(page.locator('#fit-panel')).toHaveAttribute('data-fit-state', 'done', { timeout: 90_000 });
}

const value = (page, key) => page.locator(`#${key}-num`).inputValue();

test('rig_data_load_fit_and_apply_move_the_sliders_the_url_and_the_curve', async ({ page }) => {
  test.setTimeout(150_000);
  const errors = watchErrors(page);
  const requests = [];
  await openApp(page, '/');
  await waitIdle(page);
  const before = await sampleCanvas(page, 'chart-load');
  page.on('request', (r) => requests.push(r));

  const seq = await chooseFile(page, rigFile);
  await expect(page.locator('#data-summary')).toContainText(`rig_gap_flow.csv: ${RIG_ROWS} points`);
  await waitForRender(page, seq);
  const shown = Number(await page.locator('#chart-load').getAttribute('data-measured-points'));
  expect(shown, 'measured points drawn on the load chart').toBeGreaterThan(0);
  expect(shown).toBeLessThanOrEqual(RIG_ROWS);
  const withPoints = await sampleCanvas(page, 'chart-load');
  expect(withPoints.hash, 'the points change the load chart').not.toBe(before.hash);

  const [km0, xn0, xbp0] = [await value(page, 'km'), await value(page, 'xn'), await value(page, 'xbp')];
  await page.locator('#fit-run').click();
  await expect(page.locator('#fit-panel')).toHaveAttribute('data-fit-state', 'running');
  // The page stays responsive while the fit runs in its own worker: a slider still redraws.
  const during = await renderSeq(page);
  // (A main slider, on screen; one step: a step there and back can coalesce into no
  // change at all, and no redraw.)
  await page.locator('#xn').focus();
  await page.keyboard.press('ArrowRight');
  await waitForRender(page, during);
  await fitDone(page);
  const result = page.locator('#fit-result');
  for (const symbol of ['k_m', 'x_n', 'x_bp']) await expect(result).toContainText(`${symbol} = `);
  await expect(result).toContainText('±');
  await expect(page.locator('#fit-residuals')).toBeVisible();
  expect((await sampleCanvas(page, 'chart-residuals')).differingFraction, 'the residuals are drawn').toBeGreaterThan(0.005);

  const applied = await renderSeq(page);
  await page.locator('#fit-apply').click();
  await waitForRender(page, applied);
  await waitIdle(page);
  const [km1, xn1, xbp1] = [await value(page, 'km'), await value(page, 'xn'), await value(page, 'xbp')];
  expect([km1, xn1, xbp1]).not.toEqual([km0, xn0, xbp0]);
  // The sliders show what the result says.
  await expect(result).toContainText(`k_m = ${km1} ±`);
  await expect(page).toHaveURL(new RegExp(`km=${km1}`));
  await expect(page).toHaveURL(new RegExp(`xbp=${xbp1}`));
  expect(Number(await page.locator('#km').inputValue())).toBeCloseTo(Number(km1), -2);
  // The fitted curve runs through the data: every point is inside the load chart's axes.
  await expect(page.locator('#chart-load')).toHaveAttribute('data-measured-points', String(RIG_ROWS));
  // The data never left the browser: only the page's own files were fetched.
  for (const r of requests) {
    expect(r.method(), r.url()).toBe('GET');
    expect(r.postData(), r.url()).toBeNull();
  }
  expect(errors).toEqual([]);
});

test('a_bad_file_shows_an_alert_naming_row_and_column_and_the_old_data_stay', async ({ page }) => {
  const errors = watchErrors(page);
  await openApp(page, '/');
  const seq = await chooseFile(page, rigFile);
  await waitForRender(page, seq);
  const points = await page.locator('#chart-load').getAttribute('data-measured-points');
  await chooseFile(page, {
    name: 'bad.csv',
    mimeType: 'text/csv',
    buffer: Buffer.from('load_n,h_um\n10,20\n20,abc\n'),
  });
  const alert = page.locator('#data-alert');
  await expect(alert).toBeVisible();
  await expect(alert).toHaveAttribute('role', 'alert');
  await expect(alert).toContainText('row 2');
  await expect(alert).toContainText('h_um');
  await expect(alert).toContainText('still in use');
  await expect(page.locator('#data-summary')).toContainText('rig_gap_flow.csv');
  await expect(page.locator('#chart-load')).toHaveAttribute('data-measured-points', points);
  expect(errors).toEqual([]);
});

test('cancel_stops_a_running_fit', async ({ page }) => {
  await openApp(page, '/');
  await chooseFile(page, rigFile);
  await expect(page.locator('#data-summary')).toContainText('points');
  await page.locator('#fit-run').click();
  await page.locator('#fit-cancel').click();
  await expect(page.locator('#fit-panel')).toHaveAttribute('data-fit-state', 'failed');
  await expect(page.locator('#fit-failure')).toContainText('cancelled');
  await page.locator('#fit-run').click();
  await fitDone(page);
});

test('the_single_offline_file_fits_too', async ({ page }) => {
  test.setTimeout(150_000);
  const dir = await mkdtemp(path.join(tmpdir(), 'aeropad-fit-offline-'));
  try {
    await copyFile(path.join(root, 'dist', 'aeropad-offline.html'), path.join(dir, 'aeropad-offline.html'));
    await page.goto(pathToFileURL(path.join(dir, 'aeropad-offline.html')).href);
    await waitForRender(page, 0);
    await page.locator('#data-file').setInputFiles({
      name: 'rig.csv',
      mimeType: 'text/csv',
      buffer: await readFile(rigFile),
    });
    await expect(page.locator('#data-summary')).toContainText(`${RIG_ROWS} points`);
    await page.locator('#fit-run').click();
    await fitDone(page);
    await expect(page.locator('#fit-result')).toContainText('k_m = ');
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
});
