// The width sweep: at every width from 320 to 1920 CSS px in steps of 10, and from 720
// to 880 in steps of 2 (tablets in portrait, half a laptop screen), the page must not
// scroll sideways (document.documentElement.scrollWidth <= clientWidth), in each of
// the page's states below. The viewport is resized and read, never reloaded. The page
// is measured as it is: panels that `content-visibility: auto` leaves unrendered off
// screen count with their placeholder size (contain-intrinsic-size), as for a reader.
import { openApp, waitFor, waitIdle } from './driver.js';

/** The widths of the sweep, ascending, without repeats (225 of them). */
export function sweepWidths() {
  const set = new Set();
  for (let w = 320; w <= 1920; w += 10) set.add(w);
  for (let w = 720; w <= 880; w += 2) set.add(w);
  return [...set].sort((a, b) => a - b);
}

const HEIGHT = 900;

/** Wait until the lesson text of step `n` is filled in by the worker. */
function lessonStep(d, n) {
  return waitFor(d, (step) => {
    const t = document.querySelector(`#lesson-text[data-step="${step}"][aria-busy="false"]`);
    return !!t && t.getClientRects().length > 0;
  }, n, { timeout: 60_000, what: `lesson step ${n} shown` });
}

/** The states of the page the sweep covers: a name and how to reach it. */
export const SWEEP_STATES = [
  {
    name: 'the free app',
    async open(d, base) {
      await openApp(d, `${base}/`);
    },
  },
  {
    name: 'a lesson open',
    async open(d, base) {
      await d.goto(`${base}/?lesson=overcompensation&step=1`);
      await lessonStep(d, 1);
      await waitIdle(d);
    },
  },
  {
    name: 'presenter mode',
    async open(d, base) {
      await d.goto(`${base}/?lesson=tuning&step=2&presenter=1`);
      await lessonStep(d, 2);
      await waitFor(d, () => document.body.classList.contains('presenter'), null, { what: 'body.presenter' });
      await waitIdle(d);
    },
  },
  {
    name: 'the design map, a design result and the film panel',
    async open(d, base) {
      await openApp(d, `${base}/?map=1`);
      await waitFor(d, () => Number(document.body.dataset.mapCells || 0) >= 48 * 48, null,
        { timeout: 150_000, what: 'the design map complete' });
      await d.eval(() => document.getElementById('design-run').scrollIntoView({ block: 'center' }));
      await d.click('#design-run');
      await waitFor(d, () => document.getElementById('design-result').textContent.trim().length > 0
        || !document.getElementById('design-alert').hidden, null, { timeout: 60_000, what: 'a design result' });
      await waitFor(d, () => Number(document.getElementById('chart-pressure').dataset.fieldSeq || 0) > 0,
        null, { timeout: 60_000, what: 'the pressure map (film panel) drawn' });
      await waitIdle(d);
    },
  },
];

/**
 * In the page, two frames after a resize (resize observers have run): the page's
 * scroll and client widths and, when it scrolls sideways, the element whose right edge
 * lies furthest right (the innermost of those that share it, and the outermost), as
 * tag#id.class. Subtrees of elements that clip or scroll their overflow do not widen
 * the page and are not searched.
 */
function measureOverflow() {
  return new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => {
    const de = document.documentElement;
    const cw = de.clientWidth;
    const sw = de.scrollWidth;
    if (sw <= cw) {
      resolve({ cw, sw });
      return;
    }
    const label = (el) => el.tagName.toLowerCase() + (el.id ? `#${el.id}` : '')
      + [...el.classList].map((c) => `.${c}`).join('');
    let inner = null;
    let outer = null;
    let right = -Infinity;
    const walk = (el) => {
      const r = el.getBoundingClientRect();
      if (r.width > 0 || r.height > 0) {
        const edge = r.right + window.scrollX;
        if (edge > right + 0.5) {
          right = edge;
          inner = el;
          outer = el;
        } else if (edge >= right - 0.5) {
          inner = el;
        }
      }
      if (getComputedStyle(el).overflowX !== 'visible') return;
      for (const child of el.children) walk(child);
    };
    for (const child of document.body.children) walk(child);
    resolve({ cw, sw, widest: label(inner), outermost: label(outer), right: Math.round(right * 10) / 10 });
  })));
}

/** Sweep the current page over `widths`; the widths that scroll sideways, with why. */
export async function sweep(d, widths) {
  const failures = [];
  for (const w of widths) {
    await d.resize(w, HEIGHT);
    const m = await d.eval(measureOverflow);
    // clientWidth is the viewport less a classic scroll bar, if any.
    if (m.cw > w || m.cw < w - 24) throw new Error(`a viewport ${w} px wide gave clientWidth ${m.cw}`);
    if (m.sw > m.cw) failures.push({ width: w, ...m });
  }
  return failures;
}

/** Failures as short lines, consecutive widths with the same culprit merged. */
export function describeFailures(failures) {
  const lines = [];
  let run = null;
  const flush = () => {
    if (!run) return;
    const span = run.first === run.last ? `${run.first}` : `${run.first}–${run.last}`;
    lines.push(`${span} px: scrollWidth up to ${run.sw}; widest ${run.widest} (right edge ${run.right} px, inside ${run.outermost})`);
  };
  for (const f of failures) {
    if (run && run.widest === f.widest && run.outermost === f.outermost) {
      run.last = f.width;
      run.sw = Math.max(run.sw, f.sw);
      run.right = Math.max(run.right, f.right);
    } else {
      flush();
      run = { first: f.width, last: f.width, sw: f.sw, widest: f.widest, outermost: f.outermost, right: f.right };
    }
  }
  flush();
  return lines;
}
