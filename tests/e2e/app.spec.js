// End-to-end tests of the static page in headless chromium: the charts draw, the
// controls redraw and keep the URL current, links restore the state (and the CSV),
// bad links are reported by key, presets draw their families; never a console error.
import { test, expect } from '@playwright/test';
import {
  watchErrors, renderSeq, waitForRender, openApp, sampleCanvas, expectChartsDrawn,
  downloadCsv, csvSeries, typeValue, waitIdle, CHART_IDS,
} from './helpers.js';

let errors;
test.beforeEach(async ({ page }) => {
  errors = watchErrors(page);
});
test.afterEach(async () => {
  expect(errors, 'no console errors').toEqual([]);
});

test('the four charts draw, sharp at the device pixel ratio', async ({ page }) => {
  await openApp(page);
  await expectChartsDrawn(page);
  for (const id of CHART_IDS) {
    const s = await sampleCanvas(page, id);
    expect(s.width).toBe(Math.round(s.cssWidth * s.dpr));
    expect(s.height).toBe(Math.round(s.cssHeight * s.dpr));
  }
  await expect(page.locator('#status')).toContainText(/Model worker: [\d.]+ ms for \d+ points/);
  // Desktop: a 2 × 2 grid.
  const [a, b, c] = await sampleEach(page, CHART_IDS.slice(0, 3));
  expect(Math.abs(a.top - b.top)).toBeLessThan(2);
  expect(b.left).toBeGreaterThan(a.left + 100);
  expect(c.top).toBeGreaterThan(a.top + 100);
  // A narrower window redraws at the new size.
  const seq = await renderSeq(page);
  await page.setViewportSize({ width: 800, height: 900 });
  await waitForRender(page, seq);
  await expect.poll(async () => {
    const s = await sampleCanvas(page, 'chart-load');
    return s.width === Math.round(s.cssWidth * s.dpr) && s.cssWidth < a.cssWidth;
  }).toBe(true);
  await expectChartsDrawn(page);
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, hasTouch: true, isMobile: true });

  test('one column of sharp charts, no horizontal scrolling', async ({ page }) => {
    await openApp(page);
    await expectChartsDrawn(page);
    const samples = await sampleEach(page, CHART_IDS);
    for (const s of samples) {
      expect(s.dpr).toBe(3);
      expect(s.width).toBe(Math.round(s.cssWidth * 3));
      expect(Math.abs(s.left - samples[0].left)).toBeLessThan(1);
    }
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
    expect(overflow).toBeLessThanOrEqual(0);
    // Tapping a chart shows a point.
    const box = await page.locator('#chart-load').boundingBox();
    await page.locator('#chart-load').tap({ position: { x: box.width * 0.3, y: box.height * 0.4 } });
    await expect(page.locator('#ro-h')).toHaveText(/µm$/);
  });
});

test('moving #km and #xn redraws the charts and updates the URL', async ({ page }) => {
  await openApp(page);
  const before = await sampleCanvas(page, 'chart-load');

  let seq = await renderSeq(page);
  await page.locator('#km').focus();
  await page.keyboard.press('ArrowRight');
  seq = await waitForRender(page, seq);
  await expect(page).toHaveURL(/\?km=181000$/);
  await expect(page.locator('#km-num')).toHaveValue('181000');

  // Drag-like burst of input events on #xn: coalesced, the last value wins.
  await page.evaluate(() => {
    const xn = document.getElementById('xn');
    for (const v of ['-21', '-22', '-23', '-24', '-25']) {
      xn.value = v;
      xn.dispatchEvent(new Event('input', { bubbles: true }));
    }
  });
  await waitForRender(page, seq);
  await expect(page).toHaveURL(/\?km=181000&xn=-25$/);
  await expect(page.locator('#xn-num')).toHaveValue('-25');
  await expect(page.locator('#xn')).toHaveAttribute('aria-valuetext', '−25 µm');
  // Once the newest answer is drawn the pixels differ from the start.
  await waitIdle(page);
  expect((await sampleCanvas(page, 'chart-load')).hash).not.toBe(before.hash);

  // Typing in the number field works too; reset returns to the default.
  seq = await renderSeq(page);
  await typeValue(page, 'km', '250000');
  await waitForRender(page, seq);
  await expect(page).toHaveURL(/km=250000/);
  await expect(page.locator('#km')).toHaveValue('250000');
  seq = await renderSeq(page);
  await page.click('#km-reset');
  await waitForRender(page, seq);
  await expect(page).toHaveURL(/\?xn=-25$/);
  seq = await renderSeq(page);
  await page.click('#reset-all');
  await waitForRender(page, seq);
  await expect.poll(() => page.evaluate(() => location.search)).toBe('');
});

test('a copied link restores the same values and the same CSV', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openApp(page);
  let seq = await renderSeq(page);
  await typeValue(page, 'km', '250000');
  await typeValue(page, 'xn', '-25');
  await page.locator('#advanced > summary').click();
  await typeValue(page, 'ps', '0.6');
  await typeValue(page, 'dn', '0.45');
  await expect(page).toHaveURL(/km=250000&xn=-25&ps=0\.6&dn=0\.45$/);
  await page.waitForFunction(() => document.getElementById('status').textContent.includes('points'));
  await waitForRender(page, seq);
  const csv = await downloadCsv(page);

  await page.click('#copy-link');
  await expect(page.locator('#share-msg')).toHaveText('Link copied to the clipboard.');
  const link = await page.locator('#share-url').inputValue();
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(link);
  expect(link).toContain('km=250000');

  const other = await context.newPage();
  const otherErrors = watchErrors(other);
  await other.goto(link);
  await waitForRender(other, 0);
  for (const [key, value] of [['km', '250000'], ['xn', '-25'], ['ps', '0.6'], ['dn', '0.45']]) {
    await expect(other.locator(`#${key}-num`)).toHaveValue(value);
    await expect(other.locator(`#${key}`)).toHaveValue(value);
  }
  await expect(other.locator('[role="alert"]:visible')).toHaveCount(0);
  const csv2 = await downloadCsv(other);
  expect(csv2).toBe(csv);
  expect(otherErrors).toEqual([]);
});

test('a link with bad values names the keys, uses defaults and still draws', async ({ page }) => {
  await openApp(page, '/?km=abc&bogus=1&xn=-25');
  const alerts = page.locator('#link-alerts [role="alert"]');
  await expect(alerts).toHaveCount(2);
  await expect(alerts.nth(0)).toContainText('km');
  await expect(alerts.nth(0)).toContainText('abc');
  await expect(alerts.nth(1)).toContainText('bogus');
  await expect(page.locator('#km-num')).toHaveValue('180000');
  await expect(page.locator('#xn-num')).toHaveValue('-25');
  await expectChartsDrawn(page);
  // Script in a value stays text: no element is created from it.
  await openApp(page, '/?xn=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E');
  await expect(page.locator('#link-alerts [role="alert"]')).toContainText('xn');
  await expect(page.locator('#link-alerts img')).toHaveCount(0);
  // The page keeps working: a control still redraws.
  const seq = await renderSeq(page);
  await page.locator('#km').focus();
  await page.keyboard.press('ArrowLeft');
  await waitForRender(page, seq);
  // Alerts can be dismissed.
  await page.locator('#link-alerts .alert-close').first().click();
  await expect(page.locator('#link-alerts [role="alert"]')).toHaveCount(0);
});

test('presets draw their families and travel in the URL', async ({ page }) => {
  await openApp(page);
  const expected = { fig7: 4, fig10: 3, fig11: 1 };
  for (const [name, members] of Object.entries(expected)) {
    const seq = await renderSeq(page);
    await page.click(`#preset-${name}`);
    await waitForRender(page, seq);
    await expect(page.locator(`#preset-${name}`)).toHaveAttribute('aria-pressed', 'true');
    await expect(page).toHaveURL(new RegExp(`preset=${name}`));
    const series = csvSeries(await downloadCsv(page));
    expect(series.filter((s) => s !== 'passive'), name).toHaveLength(members);
    expect(series).toContain('passive');
    await expectChartsDrawn(page);
  }
  // A bare preset link is the figure.
  await openApp(page, '/?preset=fig7');
  await expect(page.locator('#xn-num')).toHaveValue('-30');
  await expect(page.locator('#preset-fig7')).toHaveAttribute('aria-pressed', 'true');
  // Moving a control leaves the preset (its family belongs to its exact parameters).
  const seq = await renderSeq(page);
  await page.locator('#km').focus();
  await page.keyboard.press('ArrowRight');
  await waitForRender(page, seq);
  await expect(page.locator('#preset-fig7')).toHaveAttribute('aria-pressed', 'false');
  await expect(page).toHaveURL(/\?km=181000&xn=-30$/);
});

test('the readout follows the pointer and the keyboard; markers are drawn', async ({ page }) => {
  await openApp(page);
  const chart = page.locator('#chart-load');
  const box = await chart.boundingBox();
  let seq = await renderSeq(page);
  const before = await sampleCanvas(page, 'chart-flow');
  await chart.hover({ position: { x: box.width * 0.25, y: box.height * 0.45 } });
  await waitForRender(page, seq);
  await expect(page.locator('#ro-h')).toHaveText(/^[\d.]+ µm$/);
  await expect(page.locator('#ro-load')).toHaveText(/ N$/);
  await expect(page.locator('#ro-k')).toHaveText(/N\/µm$/);
  await expect(page.locator('#ro-q')).toHaveText(/Nl\/min$/);
  await expect(page.locator('#ro-p1')).toHaveText(/MPa$/);
  await expect(page.locator('#ro-zone')).toHaveText(/bypass|regulation|saturation|passive/);
  // The marker appears on the other charts too.
  expect((await sampleCanvas(page, 'chart-flow')).hash).not.toBe(before.hash);

  seq = await renderSeq(page);
  await page.locator('#chart-stiffness').focus();
  await page.keyboard.press('Home');
  await waitForRender(page, seq);
  const gap = async () => parseFloat(await page.locator('#ro-h').textContent());
  const first = await gap();
  // Home is the lightest load (largest gap); "left" on a gap chart goes to smaller gaps.
  seq = await renderSeq(page);
  await page.keyboard.press('Shift+ArrowLeft');
  await waitForRender(page, seq);
  expect(await gap()).toBeLessThan(first);
  seq = await renderSeq(page);
  await page.keyboard.press('ArrowRight');
  await waitForRender(page, seq);
  expect(await gap()).toBeGreaterThan(0);
  await page.keyboard.press('Escape');
  await expect(page.locator('#ro-h')).toHaveText('—');
});

test('a configuration the model rejects is reported by key and the page recovers', async ({ page }) => {
  await openApp(page);
  await page.locator('#advanced > summary').click();
  // a = A violates a < A: the worker answers Failed naming sup_a.
  await typeValue(page, 'sup_a', '60');
  const alert = page.locator('#worker-alert');
  await expect(alert).toBeVisible();
  await expect(alert).toContainText('sup_a');
  await expectChartsDrawn(page);
  const seq = await renderSeq(page);
  await page.click('#sup_a-reset');
  await waitForRender(page, seq);
  await expect(alert).toBeHidden();
  // A value outside the allowed range is refused at the field, with a message.
  await page.locator('#km-num').fill('5');
  await expect(page.locator('#km-err')).toContainText('km');
  await expect(page.locator('#km-num')).toHaveAttribute('aria-invalid', 'true');
  await page.locator('#km-num').press('Enter');
  await expect(page.locator('#km-num')).toHaveValue('180000');
});

test('PNG export of each chart', async ({ page }) => {
  await openApp(page);
  for (const name of ['load', 'flow', 'membrane', 'stiffness']) {
    const [download] = await Promise.all([page.waitForEvent('download'), page.click(`#png-${name}`)]);
    expect(download.suggestedFilename()).toBe(`aeropad-${name}.png`);
    const { readFile } = await import('node:fs/promises');
    const bytes = await readFile(await download.path());
    expect(bytes.subarray(1, 4).toString()).toBe('PNG');
    expect(bytes.length).toBeGreaterThan(10_000);
  }
});

test('data-curves-seq moves only when the steady charts show a new answer', async ({ page }) => {
  await openApp(page);
  await waitIdle(page);
  const curvesSeq = () => page.evaluate(() => Number(document.body.dataset.curvesSeq || 0));
  const first = await curvesSeq();
  expect(first).toBeGreaterThan(0);
  // Hover redraws the charts (data-render-seq) but shows no new answer.
  const chart = page.locator('#chart-load');
  const box = await chart.boundingBox();
  const seq = await renderSeq(page);
  await chart.hover({ position: { x: box.width * 0.3, y: box.height * 0.5 } });
  await waitForRender(page, seq);
  expect(await curvesSeq()).toBe(first);
  // A parameter change brings a new answer.
  await page.locator('#km').focus();
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction((n) => Number(document.body.dataset.curvesSeq || 0) > n, first);
  await waitIdle(page);
});

/** The canvases `ids` sampled one after the other (each is scrolled near first). */
async function sampleEach(page, ids) {
  const samples = [];
  for (const id of ids) samples.push(await sampleCanvas(page, id));
  return samples;
}
