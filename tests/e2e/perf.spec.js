// Issue 13 (page side): the step animation does not run while the lab is off screen
// (an IntersectionObserver stops its frames; a hidden tab stops them by itself), and it
// goes on from where it stood when the lab comes back. Hook: data-step-t on #lab.
import { test, expect } from '@playwright/test';
import { openApp, waitIdle } from './helpers.js';

const stepT = (page) => page.locator('#lab').getAttribute('data-step-t').then(Number);

test('issue13_the_step_animation_stands_still_while_the_lab_is_off_screen', async ({ page }) => {
  await openApp(page, '/?preset=fig11&load=120&step=-20');
  await waitIdle(page);
  await page.locator('#lab').scrollIntoViewIfNeeded();
  await page.selectOption('#step-speed', '0.001');
  await page.click('#step-restart');
  await expect.poll(() => stepT(page)).toBeGreaterThan(0);
  const onScreen = await stepT(page);
  await expect.poll(() => stepT(page), 'it runs on screen').toBeGreaterThan(onScreen);
  // Scroll the lab out of view: the clock stops.
  await page.evaluate(() => window.scrollTo(0, 0));
  await expect(page.locator('#lab')).not.toBeInViewport();
  await page.waitForTimeout(300);
  const stopped = await stepT(page);
  await page.waitForTimeout(700);
  expect(await stepT(page), 'no frame off screen').toBe(stopped);
  await expect(page.locator('#lab')).toHaveAttribute('data-step-state', 'playing');
  // Back in view: it goes on.
  await page.locator('#lab').scrollIntoViewIfNeeded();
  await expect.poll(() => stepT(page)).toBeGreaterThan(stopped);
});
