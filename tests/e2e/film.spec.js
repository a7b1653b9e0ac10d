// The film-model choice (URL `film`), the dashed lumped curves,
// and the pressure map #chart-pressure at the operating point in both film modes.
import { test, expect } from '@playwright/test';
import { openApp, waitIdle, sampleCanvas, watchErrors } from './helpers.js';

const curvesSeq = (page) => page.evaluate(() => Number(document.body.dataset.curvesSeq || 0));
const fieldSeq = (page) =>
  page.evaluate(() => Number(document.getElementById('chart-pressure').dataset.fieldSeq || 0));
/** Wait until a pressure field newer than `after` is drawn; its sequence number. */
async function waitField(page, after) {
  await page.waitForFunction(
    (n) => Number(document.getElementById('chart-pressure').dataset.fieldSeq || 0) > n,
    after,
    { timeout: 60_000 },
  );
  return fieldSeq(page);
}

/** The map has real content: many colours over a fair share of the canvas. */
async function expectMapDrawn(page) {
  const s = await sampleCanvas(page, 'chart-pressure');
  expect(s.width).toBeGreaterThan(100);
  expect(s.differingFraction).toBeGreaterThan(0.2);
  expect(s.colours).toBeGreaterThan(20);
  return s;
}

test('switching to reynolds redraws the curves and puts film=reynolds in the URL', async ({ page }) => {
  test.setTimeout(120_000);
  const errors = watchErrors(page);
  await openApp(page);
  await waitIdle(page);
  const before = await curvesSeq(page);
  const load = await sampleCanvas(page, 'chart-load');
  const field = await waitField(page, 0);
  const summary = await page.locator('#pressure-summary').textContent();
  await page.locator('#film').selectOption('reynolds');
  await page.waitForFunction((n) => Number(document.body.dataset.curvesSeq || 0) > n, before, { timeout: 90_000 });
  await waitIdle(page);
  await expect(page).toHaveURL(/[?&]film=reynolds/, { timeout: 5_000 });
  const after = await sampleCanvas(page, 'chart-load');
  expect(after.hash).not.toBe(load.hash);
  // The map follows: now at the 2-D curves' operating point.
  await waitField(page, field);
  await expectMapDrawn(page);
  await expect(page.locator('#pressure-summary')).toContainText('2-D curves');
  expect(await page.locator('#pressure-summary').textContent()).not.toBe(summary);
  // The link restores the choice.
  await page.reload();
  await expect(page.locator('#film')).toHaveValue('reynolds');
  expect(errors).toEqual([]);
});

test('#chart-pressure draws and follows the operating point', async ({ page }) => {
  test.setTimeout(90_000);
  const errors = watchErrors(page);
  await openApp(page);
  await waitIdle(page);
  const seq = await waitField(page, 0);
  const first = await expectMapDrawn(page);
  await expect(page.locator('#pressure-note')).toBeHidden();
  const summary = await page.locator('#pressure-summary').textContent();
  expect(summary).toMatch(/P1 = [0-9.]+ MPa, h = [0-9.]+ µm/);
  // Hover: the readout gives p at the pointer; the centre of the pad is fed, the
  // corner is near ambient.
  const map = page.locator('#chart-pressure');
  await map.scrollIntoViewIfNeeded();
  const box = await map.boundingBox();
  const inside = { position: { x: box.width * 0.45, y: box.height * 0.55 } };
  await map.hover(inside);
  await expect(page.locator('#pressure-readout')).toContainText(/p = [0-9.]+ MPa at x = /);
  const centre = await page.locator('#pressure-readout').textContent();
  // A new operating load: new operating point, new field.
  await page.locator('#load-num').fill('120');
  await waitField(page, seq);
  await waitIdle(page);
  const moved = await expectMapDrawn(page);
  expect(moved.hash).not.toBe(first.hash);
  await expect(page.locator('#pressure-summary')).not.toHaveText(summary);
  await expect(page.locator('#pressure-summary')).toContainText('120 N');
  await map.hover({ position: { x: 2, y: 2 } });
  await map.hover(inside);
  await expect(page.locator('#pressure-readout')).toContainText('MPa');
  await expect(page.locator('#pressure-readout')).not.toHaveText(centre);
  expect(errors).toEqual([]);
});

test('with n = 6 the map says (a status, not an alert) that the 2-D film needs 4 orifices', async ({ page }) => {
  await openApp(page, '/?n=6');
  await waitIdle(page);
  await waitField(page, 0);
  await expect(page.locator('#pressure-note')).toBeVisible();
  await expect(page.locator('#pressure-note')).toContainText('n = 6');
  await expect(page.locator('#pressure-note')).toHaveAttribute('role', 'status');
  await expect(page.locator('[role="alert"]:visible')).toHaveCount(0);
});

test('a bad film in the link is one alert naming film', async ({ page }) => {
  await openApp(page, '/?film=fem');
  const alerts = page.locator('#link-alerts [role="alert"]');
  await expect(alerts).toHaveCount(1);
  await expect(alerts.first()).toContainText('film');
  await expect(page.locator('#film')).toHaveValue('lumped');
});
