// Every valid setting draws a curve or says in one physical
// sentence why it is unusual, and a value beyond a chart's axis is marked with its
// true value. Hooks: `data-drawn` / `data-clipped` on each chart canvas, `#curve-note`.
import { test, expect } from '@playwright/test';
import { openApp, waitIdle, watchErrors } from './helpers.js';

const CHARTS = ['chart-load', 'chart-flow', 'chart-membrane', 'chart-stiffness'];

/** No visible alert anywhere on the page. */
async function expectNoAlert(page) {
  const alerts = page.locator('[role="alert"]:visible');
  await expect(alerts).toHaveCount(0);
}

test('fig11_at_120N_marks_the_clipped_stiffness_with_minus_97', async ({ page }) => {
  const errors = watchErrors(page);
  await openApp(page, '/?preset=fig11&load=120');
  await waitIdle(page);
  const stiffness = page.locator('#chart-stiffness');
  await expect(stiffness).toHaveAttribute('data-drawn', 'chart');
  await expect(stiffness).toHaveAttribute('data-clipped', /(^|\|)−97(\||$)/);
  // A preset keeps the paper's window and has no note.
  await expect(page.locator('#curve-note')).toBeHidden();
  await expectNoAlert(page);
  expect(errors).toEqual([]);
});

// The kinds of set the random sweep used to refuse (crates/model/tests/every_parameter_set_gives_a_curve.rs).
const SETS = {
  'soft large membrane':
    'ps=0.242689&pa=97.8012&r=137.488&temp=293.403&mu=6.72472&kt=0.999012&bc=0.10744' +
    '&dn=0.92006&dm=21.9434&s=0.492082&km=11059.5&xn=-61.6056&xbp=0.770357&v1=570.817' +
    '&pad_a=63.33&pad_b=441.251&sup_a=14.2849&sup_b=8.10875&n=14&dp=0.246597' +
    '&wg=0.0586543&hg=0.96283&mass=0.159144&hc=1.0217',
  'tiny orifices': 'ps=0.525&km=10000&dm=50&dp=0.05&n=1&wg=0.01&hg=0.001',
  'tiny grooves': 'ps=1.5&km=10000&dm=50&dp=0.05&n=1&wg=0.01&hg=0.001',
};

for (const [name, query] of Object.entries(SETS)) {
  test(`${name.replaceAll(' ', '_')}_draws_a_curve_or_the_sentence`, async ({ page }) => {
    const errors = watchErrors(page);
    await openApp(page, `/?${query}`);
    await waitIdle(page);
    await expectNoAlert(page);
    const note = page.locator('#curve-note');
    const drawn = [];
    for (const id of CHARTS) drawn.push(await page.locator(`#${id}`).getAttribute('data-drawn'));
    const hasNote = await note.isVisible();
    if (hasNote) {
      await expect(note).toHaveAttribute('role', 'status');
      expect((await note.textContent()).trim().length).toBeGreaterThan(20);
    }
    // The load chart (every curve has loads) draws the curve; a note never hides it.
    expect(drawn[0], `${name}: load chart drawn=${drawn}, note=${hasNote}`).toBe('chart');
    expect(errors).toEqual([]);
  });
}
