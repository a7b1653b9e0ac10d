// The k_m × x_n design map computed by a pool of workers, its
// click and keyboard, the design for a load range and its alerts, the view in the link.
// Hooks: #map-progress (aria-valuenow), data-map-cells on <body>, data-render-seq.
import { test, expect } from '@playwright/test';
import { openApp, renderSeq, sampleCanvas, waitForRender, waitIdle, watchErrors } from './helpers.js';

const MAP_CELLS = 48 * 48;

async function mapComplete(page) {
  await expect(page.locator('#map-progress')).toHaveAttribute('aria-valuenow', '100', {
    timeout: 45_000,
  });
  await expect(page.locator('body')).toHaveAttribute('data-map-cells', String(MAP_CELLS));
}

/** Significant digits of a number as written ("236300" → 4, "0.01235" → 4, "1.25e-5" → 3). */
function significantDigits(text) {
  const mantissa = text.split('e')[0];
  const digits = mantissa.replace('.', '').replace(/^0+/, '');
  return (mantissa.includes('.') ? digits : digits.replace(/0+$/, '')).length;
}

const km = (page) => page.locator('#km-num').inputValue();
const xn = (page) => page.locator('#xn-num').inputValue();

test('the_map_draws_refines_to_100_percent_and_a_click_sets_km_xn_and_the_url', async ({ page }) => {
  const errors = watchErrors(page);
  await openApp(page, '/');
  await expect(page.locator('#map-figure')).toBeHidden();
  await page.locator('#map-show').check();
  await expect(page.locator('#map-figure')).toBeVisible();
  await expect(page).toHaveURL(/[?&]map=1/);
  await mapComplete(page);
  await expect(page.locator('#map-progress')).toContainText('complete in');
  const s = await sampleCanvas(page, 'chart-map');
  expect(s.colours, 'classes and shading: many colours').toBeGreaterThan(20);
  const [km0, xn0] = [await km(page), await xn(page)];
  const box = await page.locator('#chart-map').boundingBox();
  await page.locator('#chart-map').hover({ position: { x: box.width * 0.3, y: box.height * 0.35 } });
  await expect(page.locator('#map-readout')).toContainText(/k_m .* N\/m, x_n .* µm: (none|compensated|overcompensated)/);
  const seq = await renderSeq(page);
  await page.locator('#chart-map').click({ position: { x: box.width * 0.3, y: box.height * 0.35 } });
  await waitForRender(page, seq);
  expect(await km(page)).not.toBe(km0);
  expect(await xn(page)).not.toBe(xn0);
  // The link keeps the value in full; the box shows it rounded to four digits.
  const linked = Number(new URL(page.url()).searchParams.get('km'));
  expect(Math.abs(linked - Number(await km(page))) / linked).toBeLessThan(5e-4);
  // The map's own axes never recompute it: still complete.
  await expect(page.locator('#map-progress')).toHaveAttribute('aria-valuenow', '100');
  expect(errors).toEqual([]);
});

test('arrow_keys_move_the_cursor_and_enter_sets_the_sliders', async ({ page }) => {
  await openApp(page, '/?map=1');
  await mapComplete(page);
  const km0 = await km(page);
  await page.locator('#chart-map').focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowUp');
  await expect(page.locator('#map-readout')).toContainText('k_m');
  await page.keyboard.press('Enter');
  await expect.poll(() => km(page)).not.toBe(km0);
});

test('the_design_button_sets_the_sliders_and_fills_the_result', async ({ page }) => {
  const errors = watchErrors(page);
  await openApp(page, '/');
  await waitIdle(page);
  const km0 = await km(page);
  const t0 = Date.now();
  await page.locator('#design-run').click();
  const result = page.locator('#design-result');
  await expect(result).toContainText('gap spread', { timeout: 30_000 });
  console.log(`[design] 150–250 N, click → result ${Date.now() - t0} ms (Playwright clock)`);
  await expect(result).toContainText(/For 150 – 250 N: k_m [\d.]+ N\/m, x_n −?[\d.]+ µm/);
  await expect(result).toContainText(/(meets|does not meet) the tolerance/);
  await expect(result).toContainText(/mean stiffness −?[\d.]+ N\/µm/);
  await expect.poll(() => km(page)).not.toBe(km0);
  await expect(page).toHaveURL(/dlo=150&dhi=250&dtol=0\.2/);
  await expect(page.locator('#design-alert')).toBeHidden();
  // What people read after a design: no value box, slider text or result number with
  // more than four significant digits (the link keeps full precision).
  const shown = await page.evaluate(() => [
    ...[...document.querySelectorAll('input.param-number')].map((e) => e.value),
    ...[...document.querySelectorAll('input[type=range]')].map((e) => e.getAttribute('aria-valuetext') ?? ''),
    document.querySelector('#design-result').textContent,
    document.querySelector('#readout')?.textContent ?? '',
  ]);
  const tooLong = shown.flatMap((t) => t.match(/\d[\d.]*(e[-+]?\d+)?/g) ?? [])
    .filter((n) => significantDigits(n) > 4);
  expect(tooLong, 'numbers with more than 4 significant digits').toEqual([]);
  expect(errors).toEqual([]);
});

for (const [name, field, value, names] of [
  ['lo_not_below_hi', 'design-lo', '300', 'F_lo'],
  ['tolerance_not_a_number', 'design-tol', '', 'tolerance'],
  ['hi_above_any_load', 'design-hi', '100000', 'F_hi'],
]) {
  test(`a_bad_design_input_${name}_shows_the_alert_and_changes_nothing`, async ({ page }) => {
    await openApp(page, '/');
    await waitIdle(page);
    const [km0, xn0, url0] = [await km(page), await xn(page), page.url()];
    await page.locator(`#${field}`).fill(value);
    await page.locator('#design-run').click();
    const alert = page.locator('#design-alert');
    await expect(alert).toBeVisible({ timeout: 30_000 });
    await expect(alert).toHaveAttribute('role', 'alert');
    await expect(alert).toContainText(names);
    expect([await km(page), await xn(page), page.url()]).toEqual([km0, xn0, url0]);
    await expect(page.locator('#design-result')).not.toContainText('gap spread');
  });
}

test('a_curve_slider_moved_while_the_map_computes_still_redraws_the_curves', async ({ page }) => {
  await openApp(page, '/?map=1');
  await waitIdle(page);
  const progress = page.locator('#map-progress');
  const pct = Number(await progress.getAttribute('aria-valuenow'));
  expect(pct, 'the map is still computing').toBeLessThan(100);
  await page.locator('#advanced > summary').click();
  const seq = await renderSeq(page);
  const t0 = Date.now();
  // Supply pressure: a parameter the map depends on, so the map also restarts.
  await page.locator('#ps-num').fill('0.6');
  await page.locator('#ps-num').press('Enter');
  await waitForRender(page, seq);
  console.log(`[design] curve redraw while the map computes: ${Date.now() - t0} ms (Playwright clock)`);
  await expect(page).toHaveURL(/ps=0\.6/);
  await mapComplete(page);
});

test('a_link_restores_the_map_and_the_design_range', async ({ page }) => {
  await openApp(page, '/?map=1&dlo=100&dhi=200&dtol=0.5');
  await expect(page.locator('#map-show')).toBeChecked();
  await expect(page.locator('#map-figure')).toBeVisible();
  await expect(page.locator('#design-lo')).toHaveValue('100');
  await expect(page.locator('#design-hi')).toHaveValue('200');
  await expect(page.locator('#design-tol')).toHaveValue('0.5');
  await expect(page.locator('#link-alerts')).toBeHidden();
});
