// Issue 14: the lessons in the page. Every step of every built-in lesson is walked by
// keyboard (→ to the end, ← back); a number of a step's text is compared with the CLI's
// value at the same state; presenter mode fits one 1920×1080 screen in large type.
import { test, expect } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { readFileSync, readdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const LESSONS = readdirSync(path.join(ROOT, 'lessons'))
  .filter((f) => f.endsWith('.json'))
  .map((f) => JSON.parse(readFileSync(path.join(ROOT, 'lessons', f), 'utf8')));

/** The step's text once the worker has answered for step `n`. */
async function stepText(page, n) {
  const text = page.locator(`#lesson-text[data-step="${n}"][aria-busy="false"]`);
  await expect(text).toBeVisible({ timeout: 60_000 });
  return text.textContent();
}

for (const lesson of LESSONS) {
  test(`issue14 walk every step of "${lesson.name}" by keyboard`, async ({ page }) => {
    test.setTimeout(240_000);
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(`/?lesson=${lesson.name}`);
    const n = lesson.steps.length;
    const seen = [];
    const check = async (i) => {
      const text = await stepText(page, i);
      const url = new URL(page.url());
      expect(url.searchParams.get('lesson')).toBe(lesson.name);
      expect(url.searchParams.get('step')).toBe(String(i));
      const target = lesson.steps[i - 1].target;
      await expect(page.locator(`#${target}.lesson-target`)).toHaveCount(1);
      return text;
    };
    for (let i = 1; i <= n; i++) {
      if (i > 1) await page.keyboard.press(i % 2 ? 'ArrowRight' : 'PageDown');
      const text = await check(i);
      if (seen.length) expect(text).not.toBe(seen[seen.length - 1]);
      seen.push(text);
    }
    for (let i = n - 1; i >= 1; i--) {
      await page.keyboard.press(i % 2 ? 'ArrowLeft' : 'PageUp');
      expect(await check(i)).toBe(seen[i - 1]);
    }
    await page.keyboard.press('Escape');
    await expect(page.locator('#lesson-step')).toBeHidden();
    expect(new URL(page.url()).searchParams.get('lesson')).toBeNull();
    expect(errors).toEqual([]);
  });
}

test('issue14 the overcompensation stiffness at fig11, 120 N matches the CLI', async ({ page }) => {
  test.setTimeout(600_000);
  const out = execFileSync('cargo', ['run', '-q', '--release', '-p', 'aeropad-cli', '--',
    'point', '--preset', 'fig11', '--load', '120'], { cwd: ROOT, encoding: 'utf8', timeout: 540_000 });
  const cli = JSON.parse(out).stiffness_n_per_um;
  await page.goto('/?lesson=overcompensation&step=1');
  const text = await stepText(page, 1);
  const m = text.replace(/\u2212/g, '-').match(/stiffness is (-?[\d.]+) N\/µm/);
  expect(m, text).not.toBeNull();
  expect(Math.abs(Number(m[1]) - cli)).toBeLessThanOrEqual(0.5);
});

test('issue14 an unknown lesson names itself and shows the list', async ({ page }) => {
  await page.goto('/?lesson=no-such-lesson&step=1');
  await expect(page.locator('#lesson-alert')).toContainText('no-such-lesson');
  await expect(page.locator('#lesson-list a')).toHaveCount(LESSONS.length);
});

test.describe('presenter', () => {
  test.use({ viewport: { width: 1920, height: 1080 } });
  test('issue14 presenter mode fits 1920x1080 with text of at least 24 px', async ({ page }) => {
    test.setTimeout(120_000);
    await page.goto('/?lesson=overcompensation&step=2&presenter=1');
    await stepText(page, 2);
    await expect(page.locator('body.presenter')).toHaveCount(1);
    const size = await page.locator('#lesson-text').evaluate((e) => parseFloat(getComputedStyle(e).fontSize));
    expect(size).toBeGreaterThanOrEqual(24);
    for (const sel of ['#lesson-text', '#chart-stiffness']) {
      const box = await page.locator(sel).boundingBox();
      expect(box, sel).not.toBeNull();
      expect(box.y + box.height, sel).toBeLessThanOrEqual(1080);
      expect(box.x + box.width, sel).toBeLessThanOrEqual(1920);
    }
    await page.screenshot({ path: path.join(ROOT, 'docs/screenshots/lesson-presenter.png') });
  });
});
