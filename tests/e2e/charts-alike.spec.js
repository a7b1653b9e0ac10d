// The pressure map and the design map have what the steady charts have: an SVG
// download, a text description their canvas points to (aria-describedby), and a
// "Show as table" view.
import { test, expect } from '@playwright/test';
import { readFile } from 'node:fs/promises';
import { openApp, waitIdle, watchErrors } from './helpers.js';

/** Wait until the pressure map has drawn a field. */
async function fieldDrawn(page) {
  await page.waitForFunction(
    () => Number(document.getElementById('chart-pressure').dataset.fieldSeq || 0) > 0,
    null,
    { timeout: 60_000 },
  );
}

/** Wait until the design map is complete. */
async function mapComplete(page) {
  await expect(page.locator('#map-progress')).toHaveAttribute('aria-valuenow', '100', {
    timeout: 60_000,
  });
}

/** Chart `name`'s SVG button downloads `aeropad-<name>.svg`, an SVG document. */
async function expectSvgDownload(page, name) {
  const button = page.locator(`#svg-${name}`);
  const label = await button.getAttribute('aria-label');
  expect(label.toLowerCase()).toContain((await button.innerText()).trim().toLowerCase());
  const [download] = await Promise.all([page.waitForEvent('download'), button.click()]);
  expect(download.suggestedFilename()).toBe(`aeropad-${name}.svg`);
  const text = (await readFile(await download.path(), 'utf8')).trimStart();
  expect(text.startsWith('<svg')).toBe(true);
  expect(text.trimEnd().endsWith('</svg>')).toBe(true);
  // Well-formed XML: the browser's own parser finds no error in it.
  const parsed = await page.evaluate((svg) => {
    const doc = new DOMParser().parseFromString(svg, 'image/svg+xml');
    return {
      error: doc.getElementsByTagName('parsererror').length,
      root: doc.documentElement.nodeName,
      shapes: doc.querySelectorAll('rect, path, polygon, polyline, line').length,
    };
  }, text);
  expect(parsed.error, 'well-formed SVG').toBe(0);
  expect(parsed.root).toBe('svg');
  expect(parsed.shapes, 'the chart is drawn in it').toBeGreaterThan(10);
}

/** Chart `name`'s canvas is described by `#desc-<name>`, which says `words`. */
async function expectDescription(page, canvasId, name, words) {
  const ref = await page.locator(`#${canvasId}`).getAttribute('aria-describedby');
  expect(ref.split(/\s+/)).toContain(`desc-${name}`);
  await expect(page.locator(`#desc-${name}`)).toContainText(words);
}

/** Chart `name`'s "Show as table" opens a table with headers and rows, and closes. */
async function expectTable(page, name) {
  const toggle = page.locator(`#table-toggle-${name}`);
  await expect(page.locator(`#table-${name}`)).toBeHidden();
  await toggle.click();
  await expect(toggle).toHaveAttribute('aria-expanded', 'true');
  await expect(toggle).toHaveAttribute('aria-controls', `table-${name}`);
  const table = page.locator(`#table-${name} table`);
  await expect(table).toBeVisible();
  expect((await table.locator('thead th').allTextContents()).length).toBeGreaterThan(1);
  expect(await table.locator('tbody tr').count()).toBeGreaterThan(0);
  await expect(table.locator('caption')).not.toBeEmpty();
  await toggle.click();
  await expect(toggle).toHaveAttribute('aria-expanded', 'false');
  await expect(page.locator(`#table-${name}`)).toBeHidden();
}

test('the pressure map has an SVG download, a description and a table', async ({ page }) => {
  test.setTimeout(90_000);
  const errors = watchErrors(page);
  await openApp(page);
  await waitIdle(page);
  await fieldDrawn(page);
  await page.locator('#chart-pressure').scrollIntoViewIfNeeded();
  await expectDescription(page, 'chart-pressure', 'pressure', 'MPa');
  await expectTable(page, 'pressure');
  await expectSvgDownload(page, 'pressure');
  expect(errors).toEqual([]);
});

test('the design map has an SVG download, a description and a table', async ({ page }) => {
  test.setTimeout(120_000);
  const errors = watchErrors(page);
  await openApp(page);
  await page.locator('#map-show').check();
  await mapComplete(page);
  await page.locator('#chart-map').scrollIntoViewIfNeeded();
  await expectDescription(page, 'chart-map', 'map', 'Design map');
  await expect(page.locator('#desc-map')).not.toContainText('no cell computed yet');
  await expectTable(page, 'map');
  await expectSvgDownload(page, 'map');
  expect(errors).toEqual([]);
});
