// End-to-end tests of the teaching lab: the operating point moves the readouts
// and the marker, the step animation plays and ends at the static prediction, pins
// travel in links, the infinite-stiffness button removes the S-bend, and a moving mass
// past the critical one marks the curve unstable. Never a console error.
import { test, expect } from '@playwright/test';
import { watchErrors, renderSeq, waitForRender, openApp, sampleCanvas, waitIdle } from './helpers.js';

let errors;
test.beforeEach(async ({ page }) => {
  errors = watchErrors(page);
});
test.afterEach(async () => {
  expect(errors, 'no console errors').toEqual([]);
});

/** The first number of a readout (µm, N/µm, kg …), with the true minus sign read as '-'. */
async function readNumber(page, selector) {
  const text = await page.locator(selector).textContent();
  const m = text.replace(/\u2212/g, '-').match(/-?\d+(\.\d+)?(e-?\d+)?/);
  expect(m, `${selector}: "${text}" has a number`).not.toBeNull();
  return Number(m[0]);
}

test('moving the operating point changes the readouts and the marker', async ({ page }) => {
  await openApp(page, '/?preset=fig11');
  await waitIdle(page);
  await expect(page.locator('#op-sentence')).not.toHaveText('—');
  const k0 = await page.locator('#op-k').textContent();
  const h0 = await page.locator('#op-h-val').textContent();
  const chart0 = (await sampleCanvas(page, 'chart-load')).hash;
  // Stop the animation so that the schematic shows the operating point itself.
  await page.click('#step-pause');
  const schematic0 = (await sampleCanvas(page, 'schematic')).hash;
  const seq = await renderSeq(page);
  await page.locator('#load-num').fill('120');
  await waitForRender(page, seq);
  await waitIdle(page);
  await expect(page).toHaveURL(/load=120/);
  await expect(page.locator('#op-k')).not.toHaveText(k0);
  await expect(page.locator('#op-h-val')).not.toHaveText(h0);
  expect((await sampleCanvas(page, 'chart-load')).hash).not.toBe(chart0);
  await page.click('#step-pause');
  expect((await sampleCanvas(page, 'schematic')).hash, 'the schematic follows').not.toBe(schematic0);
  // fig11 at 120 N: the eq-24 panel says overcompensation, with D < 0 and k < 0.
  await expect(page.locator('#op-sentence')).toHaveText('The valve overcompensates: adding load lifts the pad.');
  await expect(page.locator('#op-d')).toContainText('negative');
  expect(await readNumber(page, '#op-k')).toBeLessThan(0);
  await expect(page.locator('#op-zone')).toHaveText('regulation');
  // The slider follows, inside the curve's load span.
  const slider = await page.locator('#load').evaluate((el) => ({ v: Number(el.value), min: Number(el.min), max: Number(el.max) }));
  expect(Math.abs(slider.v - 120)).toBeLessThan(1);
  expect(slider.min).toBeLessThan(120);
  expect(slider.max).toBeGreaterThan(120);
  // Clicking the load chart picks another operating point.
  await page.locator('#chart-load').scrollIntoViewIfNeeded();
  const seq2 = await renderSeq(page);
  const box = await page.locator('#chart-load').boundingBox();
  await page.mouse.click(box.x + box.width * 0.35, box.y + box.height * 0.4);
  await waitForRender(page, seq2);
  await waitIdle(page);
  await expect(page).not.toHaveURL(/load=120(&|$)/);
  // Keyboard: arrows move the readout point, Enter makes it the operating point.
  await page.locator('#chart-load').focus();
  await page.keyboard.press('End');
  const load = await page.locator('#ro-load').textContent();
  const seq3 = await renderSeq(page);
  await page.keyboard.press('Enter');
  await waitForRender(page, seq3);
  await waitIdle(page);
  const expected = Number(load.replace(/\u2212/g, '-').replace(' N', ''));
  expect(Math.abs(Number(await page.locator('#load-num').inputValue()) - expected)).toBeLessThan(0.01 * Math.abs(expected) + 0.01);
});

test('a step beyond what the pad carries ends in an explicit touchdown', async ({ page }) => {
  await openApp(page, '/?preset=fig11&load=120&step=1500');
  await waitIdle(page);
  await expect(page.locator('#step-predicted')).toContainText('no equilibrium at F + ΔF = 1620 N');
  await expect(page.locator('#step-outcome')).toContainText('touchdown at t = ');
  // The animation runs only while the lab is on screen.
  await page.locator('#lab').scrollIntoViewIfNeeded();
  await expect(page.locator('#lab')).toHaveAttribute('data-step-state', 'ended', { timeout: 20_000 });
  const s = await sampleCanvas(page, 'chart-step-gap');
  expect(s.colours).toBeGreaterThan(12);
});

test('the step animation plays and ends at the static prediction', async ({ page }) => {
  await openApp(page, '/?preset=fig11&load=120&step=-20');
  await waitIdle(page);
  const lab = page.locator('#lab');
  await page.selectOption('#step-speed', '0.02');
  await page.click('#step-restart');
  await expect(lab).toHaveAttribute('data-step-state', 'playing');
  // Pause holds the clock; play goes on from there.
  await page.waitForFunction(() => Number(document.getElementById('lab').dataset.stepT) > 2);
  await page.click('#step-pause');
  await expect(lab).toHaveAttribute('data-step-state', 'paused');
  const held = Number(await lab.getAttribute('data-step-t'));
  await page.waitForTimeout(300);
  expect(Number(await lab.getAttribute('data-step-t'))).toBe(held);
  await page.click('#step-play');
  await expect(lab).toHaveAttribute('data-step-state', 'ended', { timeout: 20_000 });
  expect(Number(await lab.getAttribute('data-step-t'))).toBeGreaterThan(50);
  // fig11 at 120 N − 20 N: no touchdown, the ringing has died down by 60 ms.
  await expect(page.locator('#step-outcome')).not.toContainText('touchdown');
  const final = await readNumber(page, '#step-final');
  const predicted = await readNumber(page, '#step-predicted');
  expect(Math.abs(final - predicted) / predicted).toBeLessThan(0.01);
  // At the end the gap now is the final gap; the step charts and the schematic are drawn.
  expect(await readNumber(page, '#step-gap')).toBeCloseTo(final, 6);
  for (const id of ['chart-step-gap', 'chart-step-p1', 'chart-step-x', 'chart-step-flow', 'schematic', 'chart-dynstiff']) {
    const s = await sampleCanvas(page, id);
    expect(s.colours, `${id} colours`).toBeGreaterThan(12);
    expect(s.differingFraction, `${id} drawn`).toBeGreaterThan(0.02);
  }
});

test('a link with pins restores the pins; pinning adds one to the link', async ({ page }) => {
  await openApp(page, '/?preset=fig11&pin=km%3D250000%26xn%3D-25&pin=xn%3D-30');
  await waitIdle(page);
  const pins = page.locator('#pins li');
  await expect(pins).toHaveCount(2);
  await expect(pins.nth(0).locator('.pin-label')).toHaveText('k_m 250000, x_n −25');
  await expect(pins.nth(1).locator('.pin-label')).toHaveText('x_n −30');
  const seq = await renderSeq(page);
  await page.click('#pin');
  await waitForRender(page, seq);
  await expect(pins).toHaveCount(3);
  await expect(pins.nth(2).locator('.pin-label')).toHaveText('k_m 115000, x_n −17.5');
  const url = page.url();
  expect(url.match(/[?&]pin=/g)).toHaveLength(3);
  // The link restores all three, in a new page.
  const other = await page.context().newPage();
  await openApp(other, url);
  await expect(other.locator('#pins li')).toHaveCount(3);
  await expect(other.locator('#pins li .pin-label').nth(2)).toHaveText('k_m 115000, x_n −17.5');
  await other.close();
  // Removing one updates the list and the link.
  await pins.nth(0).locator('.pin-remove').click();
  await expect(pins).toHaveCount(2);
  await expect.poll(() => (page.url().match(/[?&]pin=/g) || []).length).toBe(2);
});

test('a bad pin in a link is a named alert, the page still draws', async ({ page }) => {
  await openApp(page, '/?pin=km%3Dabc&pin=xn%3D-25');
  await expect(page.locator('#link-alerts [role="alert"][data-key="pin"]')).toContainText('pin 1');
  await expect(page.locator('#pins li')).toHaveCount(1);
});

test('the infinite-stiffness button removes the S-bend', async ({ page }) => {
  await openApp(page, '/?preset=fig10&km=150000');
  await waitIdle(page);
  const charts = page.locator('#charts');
  expect(Number(await charts.getAttribute('data-folds'))).toBeGreaterThan(0);
  await page.click('#find-infinite');
  await expect(charts).toHaveAttribute('data-folds', '0');
  await expect(page.locator('#tune-status')).toContainText('k_m set to');
  const km = Number(await page.locator('#km-num').inputValue());
  expect(km).toBeGreaterThan(150000);
  // The link keeps the value in full; the box shows it to four digits.
  const linked = Number(new URL(page.url()).searchParams.get('km'));
  expect(Math.abs(linked - km) / km).toBeLessThan(5e-4);
  // By x_n, from the same start.
  await openApp(page, '/?preset=fig10&km=150000');
  await waitIdle(page);
  await page.selectOption('#tune-target', 'xn');
  await page.click('#find-infinite');
  await expect(charts).toHaveAttribute('data-folds', '0');
  await expect(page.locator('#tune-status')).toContainText('x_n set to');
});

test('a moving mass past the critical mass marks the curve unstable', async ({ page }) => {
  // A light moving mass: every point of the curve is stable.
  await openApp(page, '/?preset=fig11&load=120&mass=0.05');
  await waitIdle(page);
  const charts = page.locator('#charts');
  await expect(charts).toHaveAttribute('data-unstable-points', '0');
  await expect(page.locator('#op-stable')).toContainText('stable at M = ');
  const critical = await readNumber(page, '#op-crit');
  expect(critical).toBeGreaterThan(0);
  const seq = await renderSeq(page);
  await page.locator('#mass-num').fill(String(Math.min(100, Math.ceil(critical * 1.5 * 100) / 100)));
  await waitForRender(page, seq);
  await waitIdle(page);
  expect(Number(await charts.getAttribute('data-unstable-points'))).toBeGreaterThan(0);
  await expect(page.locator('#op-stable')).toContainText('unstable at M = ');
  await expect(page.locator('#op-sentence')).toContainText('Unstable at M = ');
  await expect(page).toHaveURL(/mass=/);
});
