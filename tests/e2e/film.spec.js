// Issue 11, page side: the film-model choice (URL `film`) and the dashed lumped curves.
import { test, expect } from '@playwright/test';
import { openApp, waitIdle, sampleCanvas, watchErrors } from './helpers.js';

const curvesSeq = (page) => page.evaluate(() => Number(document.body.dataset.curvesSeq || 0));

test('issue11: switching to reynolds redraws the curves and puts film=reynolds in the URL', async ({ page }) => {
  test.setTimeout(120_000);
  const errors = watchErrors(page);
  await openApp(page);
  await waitIdle(page);
  const before = await curvesSeq(page);
  const load = await sampleCanvas(page, 'chart-load');
  await page.locator('#film').selectOption('reynolds');
  await page.waitForFunction((n) => Number(document.body.dataset.curvesSeq || 0) > n, before, { timeout: 90_000 });
  await waitIdle(page);
  await expect(page).toHaveURL(/[?&]film=reynolds/, { timeout: 5_000 });
  const after = await sampleCanvas(page, 'chart-load');
  expect(after.hash).not.toBe(load.hash);
  // The link restores the choice.
  await page.reload();
  await expect(page.locator('#film')).toHaveValue('reynolds');
  expect(errors).toEqual([]);
});

test('issue11: a bad film in the link is one alert naming film', async ({ page }) => {
  await openApp(page, '/?film=fem');
  const alerts = page.locator('#link-alerts [role="alert"]');
  await expect(alerts).toHaveCount(1);
  await expect(alerts.first()).toContainText('film');
  await expect(page.locator('#film')).toHaveValue('lumped');
});
