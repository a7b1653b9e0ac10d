// The lessons in the page. Every step of every built-in lesson is walked by
// keyboard (→ to the end, ← back): its text has finite numbers, the URL carries lesson
// and step, the target is highlighted. A number of a step's text is compared with the
// CLI's value at the same state; presenter mode fits one 1920×1080 screen in large type
// at every step; links open steps, Copy link gives them, bad links are named alerts.
import { test, expect } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { readFileSync, readdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { axeViolations, watchErrors, waitIdle } from './helpers.js';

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

/** The numbers written in `text` (the page writes minus as U+2212). */
function numbers(text) {
  return (text.replace(/\u2212/g, '-').match(/[-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?/g) || []).map(Number);
}

for (const lesson of LESSONS) {
  test(`walk every step of "${lesson.name}" by keyboard`, async ({ page }) => {
    test.setTimeout(240_000);
    const errors = watchErrors(page);
    await page.goto(`/?lesson=${lesson.name}`);
    const n = lesson.steps.length;
    const seen = [];
    const check = async (i) => {
      const text = await stepText(page, i);
      const url = new URL(page.url());
      expect(url.searchParams.get('lesson')).toBe(lesson.name);
      expect(url.searchParams.get('step')).toBe(String(i));
      const target = lesson.steps[i - 1].target;
      await expect(page.locator('.lesson-target')).toHaveCount(1);
      await expect(page.locator(`#${target}.lesson-target`)).toBeVisible();
      await expect(page.locator('#lesson-counter')).toHaveText(`Step ${i} of ${n}`);
      // Model numbers, never a blank or a non-finite one.
      const nums = numbers(text);
      expect(nums.length, `step ${i}: ${text}`).toBeGreaterThan(0);
      expect(nums.every(Number.isFinite), text).toBe(true);
      expect(text, `step ${i}`).not.toMatch(/\bNaN\b|\binf\b|∞|undefined|[{}]/i);
      return text;
    };
    for (let i = 1; i <= n; i++) {
      if (i > 1) await page.keyboard.press(i % 2 ? 'ArrowRight' : 'PageDown');
      const text = await check(i);
      if (seen.length) expect(text).not.toBe(seen[seen.length - 1]);
      seen.push(text);
    }
    // Past the end nothing moves; the Next button is disabled there.
    await expect(page.locator('#lesson-next')).toBeDisabled();
    await page.keyboard.press('ArrowRight');
    expect(new URL(page.url()).searchParams.get('step')).toBe(String(n));
    for (let i = n - 1; i >= 1; i--) {
      await page.keyboard.press(i % 2 ? 'ArrowLeft' : 'PageUp');
      expect(await check(i)).toBe(seen[i - 1]);
    }
    await expect(page.locator('#lesson-prev')).toBeDisabled();
    await page.keyboard.press('Escape');
    await expect(page.locator('#lesson-step')).toBeHidden();
    await expect(page.locator('.lesson-target')).toHaveCount(0);
    expect(new URL(page.url()).searchParams.get('lesson')).toBeNull();
    expect(errors).toEqual([]);
  });
}

test('the overcompensation stiffness at fig11, 120 N matches the CLI', async ({ page }) => {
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

test('a question is asked and its answer revealed on a click', async ({ page }) => {
  await page.goto('/?lesson=overcompensation&step=1');
  await stepText(page, 1);
  await expect(page.locator('#lesson-question')).toBeVisible();
  await expect(page.locator('#lesson-answer')).toBeHidden();
  await page.locator('#lesson-show-answer').click();
  await expect(page.locator('#lesson-answer')).toBeVisible();
  await expect(page.locator('#lesson-show-answer')).toBeHidden();
  const answer = await page.locator('#lesson-answer').textContent();
  expect(numbers(answer).length, answer).toBeGreaterThan(0);
});

test('a link opens its step, Copy link gives it, leaving keeps the state', async ({ page, context }) => {
  test.setTimeout(120_000);
  await page.goto('/?lesson=overcompensation&step=1');
  const text = await stepText(page, 1);
  await waitIdle(page);
  // The step's state is the app's: fig11 at 120 N.
  await expect(page.locator('#preset-fig11')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('#load-num')).toHaveValue('120');
  await page.keyboard.press('ArrowRight');
  await stepText(page, 2);
  await page.locator('#lesson-copy').click();
  const link = await page.locator('#share-url').inputValue();
  const url = new URL(link);
  expect(url.searchParams.get('lesson')).toBe('overcompensation');
  expect(url.searchParams.get('step')).toBe('2');
  const other = await context.newPage();
  await other.goto(link);
  expect(await stepText(other, 2)).toBe(await page.locator('#lesson-text').textContent());
  await other.close();
  // Leave: the free app, in the lesson's current state, in the address bar too.
  await page.keyboard.press('ArrowLeft');
  expect(await stepText(page, 1)).toBe(text);
  await page.locator('#lesson-leave').click();
  await expect(page.locator('#lesson-step')).toBeHidden();
  await expect(page.locator('#lesson-list a')).toHaveCount(LESSONS.length);
  const free = new URL(page.url()).searchParams;
  expect(free.get('lesson')).toBeNull();
  expect(free.get('preset')).toBe('fig11');
  expect(free.get('load')).toBe('120');
  await expect(page.locator('#load-num')).toHaveValue('120');
});

test('the lesson list links every lesson by name', async ({ page }) => {
  await page.goto('/');
  const links = page.locator('#lesson-list a');
  await expect(links).toHaveCount(LESSONS.length);
  for (const lesson of LESSONS) {
    await expect(page.locator(`#lesson-list a[href="?lesson=${lesson.name}"]`)).toHaveText(lesson.title);
  }
  await page.locator(`#lesson-list a[href="?lesson=${LESSONS[0].name}"]`).click();
  await stepText(page, 1);
});

for (const [what, query, named] of [
  ['an unknown lesson', 'lesson=no-such-lesson&step=1', 'no-such-lesson'],
  ['an unknown step', 'lesson=tuning&step=42', '42'],
  ['markup in the name', 'lesson=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E', ''],
]) {
  test(`${what} is a named alert with the lesson list`, async ({ page }) => {
    const errors = watchErrors(page);
    await page.goto(`/?${query}`);
    const alert = page.locator('#lesson-alert[role="alert"]');
    await expect(alert).toBeVisible();
    await expect(alert).toContainText(/lesson/i);
    if (named) await expect(alert).toContainText(named);
    await expect(page.locator('#lesson-list a')).toHaveCount(LESSONS.length);
    await expect(page.locator('#lesson-step')).toBeHidden();
    // Nothing from the URL became HTML.
    await expect(page.locator('#lessons img')).toHaveCount(0);
    expect(errors).toEqual([]);
  });
}

test('axe: zero violations inside a lesson, question and answer shown', async ({ page }) => {
  await page.goto('/?lesson=overcompensation&step=1');
  await stepText(page, 1);
  await page.locator('#lesson-show-answer').click();
  await waitIdle(page);
  expect(await axeViolations(page)).toEqual([]);
});

test.describe('presenter', () => {
  test.use({ viewport: { width: 1920, height: 1080 } });

  for (const lesson of LESSONS) {
    test(`presenter mode: every step of "${lesson.name}" fits 1920x1080, text >= 24 px`, async ({ page }, info) => {
      test.setTimeout(240_000);
      await page.goto(`/?lesson=${lesson.name}&step=1&presenter=1`);
      for (let i = 1; i <= lesson.steps.length; i++) {
        if (i > 1) await page.keyboard.press('ArrowRight');
        await stepText(page, i);
        await expect(page.locator('body.presenter')).toHaveCount(1);
        expect(new URL(page.url()).searchParams.get('presenter')).toBe('1');
        const size = await page.locator('#lesson-text').evaluate((e) => parseFloat(getComputedStyle(e).fontSize));
        expect(size).toBeGreaterThanOrEqual(24);
        // One screen: nothing to scroll, and the highlighted target inside it.
        const { w, h } = await page.evaluate(() => ({
          w: document.documentElement.scrollWidth, h: document.documentElement.scrollHeight,
        }));
        expect(h, `step ${i}: page height`).toBeLessThanOrEqual(1080);
        expect(w, `step ${i}: page width`).toBeLessThanOrEqual(1920);
        const target = page.locator(`#${lesson.steps[i - 1].target}.lesson-target`);
        await expect(target).toBeVisible();
        const box = await target.boundingBox();
        expect(box.y + box.height, `step ${i}: target bottom`).toBeLessThanOrEqual(1080);
        // Only the charts the step talks about: at most two, each of a readable size.
        const canvases = await page.locator('canvas:visible').all();
        expect(canvases.length, `step ${i}: charts shown`).toBeLessThanOrEqual(2);
        for (const c of canvases) {
          const b = await c.boundingBox();
          expect(b.height, `step ${i}: a shown chart's height`).toBeGreaterThan(300);
          expect(b.y + b.height, `step ${i}: a shown chart fits`).toBeLessThanOrEqual(1080);
        }
        await page.screenshot({ path: info.outputPath(`step-${i}.png`) });
      }
      // Presenter mode off: the usual page, still in the lesson.
      await page.locator('#lesson-presenter').click();
      await expect(page.locator('body.presenter')).toHaveCount(0);
      expect(new URL(page.url()).searchParams.get('presenter')).toBeNull();
    });
  }

  test('axe: zero violations in presenter mode', async ({ page }) => {
    await page.goto('/?lesson=tuning&step=2&presenter=1');
    await stepText(page, 2);
    await waitIdle(page);
    expect(await axeViolations(page)).toEqual([]);
  });
});
