// axe-core (through @axe-core/playwright, pinned in package.json) finds no
// violation of any impact on the default page and on a teaching link, at desktop and
// phone sizes. The wrapper injects axe past the page's strict CSP itself.
import { test, expect } from '@playwright/test';
import { axeViolations, waitForRender, waitIdle } from './helpers.js';

async function axe(page, path) {
  await page.goto(path);
  await waitForRender(page, 0);
  await waitIdle(page);
  return axeViolations(page);
}

const PAGES = [
  ['default page', '/'],
  ['teaching link (fig11, overcompensation)', '/?preset=fig11&load=120&step=-20'],
];

for (const [name, path] of PAGES) {
  test(`axe: zero violations on the ${name}`, async ({ page }) => {
    expect(await axe(page, path)).toEqual([]);
  });
}

test.describe('phone', () => {
  test.use({ viewport: { width: 390, height: 844 } });
  test('axe: zero violations on the default page at 390x844', async ({ page }) => {
    expect(await axe(page, '/')).toEqual([]);
  });
});

test('the PNG buttons\' names contain their visible text (label-content-name-mismatch)', async ({ page }) => {
  await page.goto('/');
  for (const button of await page.locator('.png-actions button').all()) {
    const visible = (await button.innerText()).trim();
    const name = await button.getAttribute('aria-label');
    expect(name.toLowerCase()).toContain(visible.toLowerCase());
  }
});
