// The small driver interface the cross-engine checks are written against, and helpers
// built only on it. Every engine's driver (drivers/puppeteer.js: Chromium, Firefox;
// drivers/webkit.js: WebKitGTK) gives:
//
//   engine, version                 'chromium' | 'firefox' | 'webkit', the browser's version
//   goto(url)                       open url, resolve after its load event
//   eval(fn, ...args)               run fn(...args) in the page (JSON-able args; a promise
//                                   it returns is awaited) and return its JSON-able value
//   errors()                        console errors and uncaught page errors since goto
//   resize(width, height)           set the viewport to width × height CSS px
//   click(selector)                 a real click on the element
//   typeInto(selector, text)        focus, select all, type text, press Enter
//   drag(points, stepMs)            press at points[0], move through the others (one
//                                   every stepMs) and release; viewport CSS px
//   close()                         end the browser (and its driver)
//
// The page's test hooks used here: data-render-seq and data-curves-seq on <body>,
// aria-busy on #charts, data-drawn and data-stale on a chart canvas, data-boot on
// <html>, data-map-cells on <body>, data-field-seq on #chart-pressure.

export const CHART_IDS = ['chart-load', 'chart-flow', 'chart-membrane', 'chart-stiffness'];

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/**
 * Poll `fn(arg)` in the page until it returns a truthy value; that value. Fails after
 * `timeout` ms with `what` and the last value seen.
 */
export async function waitFor(d, fn, arg, { timeout = 30_000, what = String(fn) } = {}) {
  const end = Date.now() + timeout;
  let last;
  for (;;) {
    last = await d.eval(fn, arg);
    if (last) return last;
    if (Date.now() > end) throw new Error(`timed out after ${timeout} ms waiting for ${what} (last: ${JSON.stringify(last)})`);
    await sleep(100);
  }
}

/** The value of the `data-render-seq` hook. */
export function renderSeq(d) {
  return d.eval(() => Number(document.body.dataset.renderSeq || 0));
}

/** Wait for a steady redraw after `after`; the new sequence number. */
export function waitForRender(d, after = 0, timeout = 60_000) {
  return waitFor(d, (n) => {
    const s = Number(document.body.dataset.renderSeq || 0);
    return s > n ? s : 0;
  }, after, { timeout, what: `data-render-seq > ${after}` });
}

/** Wait until no worker request is in flight or pending. */
export function waitIdle(d, timeout = 60_000) {
  return waitFor(d, () => document.getElementById('charts').getAttribute('aria-busy') === 'false',
    null, { timeout, what: '#charts aria-busy="false"' });
}

/** Open `url` and wait for the first drawn charts and an idle worker. */
export async function openApp(d, url) {
  await d.goto(url);
  await waitForRender(d, 0);
  await waitIdle(d);
}

/**
 * Scroll canvas `id` into view, wait until it shows the newest state (no data-stale),
 * and sample it: backing size, share of pixels unlike the corner colour, distinct
 * colours (4 bits a channel), a hash of the pixels, and its data-drawn hook.
 */
export async function sampleCanvas(d, id) {
  await d.eval((cid) => document.getElementById(cid).scrollIntoView({ block: 'center' }), id);
  await waitFor(d, (cid) => !document.getElementById(cid).hasAttribute('data-stale'), id,
    { what: `#${id} without data-stale` });
  // Two frames: the draw that followed the scroll has reached the canvas.
  return d.eval((cid) => new Promise((resolve) => {
    requestAnimationFrame(() => requestAnimationFrame(() => {
      const c = document.getElementById(cid);
      const { width, height } = c;
      const data = c.getContext('2d').getImageData(0, 0, width, height).data;
      const bg = [data[0], data[1], data[2]];
      let differing = 0;
      let hash = 0;
      const colours = new Set();
      for (let i = 0; i < data.length; i += 4) {
        const r = data[i], g = data[i + 1], b = data[i + 2];
        if (Math.abs(r - bg[0]) + Math.abs(g - bg[1]) + Math.abs(b - bg[2]) > 24) differing++;
        colours.add(((r >> 4) << 8) | ((g >> 4) << 4) | (b >> 4));
        hash = (hash * 31 + r * 7 + g * 3 + b) >>> 0;
      }
      resolve({
        width, height, hash,
        differingFraction: differing / Math.max(1, width * height),
        colours: colours.size,
        drawn: c.getAttribute('data-drawn'),
      });
    }));
  }), id);
}

/** Every steady chart has real content; throws naming the chart otherwise. */
export async function expectChartsDrawn(d, assert) {
  const samples = {};
  for (const id of CHART_IDS) {
    const s = await sampleCanvas(d, id);
    assert.equal(s.drawn, 'chart', `${id}: data-drawn`);
    assert.ok(s.width > 100, `${id}: backing width ${s.width}`);
    assert.ok(s.colours > 12, `${id}: ${s.colours} colours`);
    assert.ok(s.differingFraction > 0.03, `${id}: ${s.differingFraction} of the pixels drawn`);
    samples[id] = s;
  }
  return samples;
}

/** The page's state after a load: booted, no start-up message, no visible alert. */
export function bootState(d) {
  return d.eval(() => ({
    boot: document.documentElement.getAttribute('data-boot'),
    bootAlertShown: !document.getElementById('boot-alert').hidden,
    alerts: [...document.querySelectorAll('[role="alert"]')]
      .filter((a) => !a.hidden && a.getClientRects().length > 0)
      .map((a) => a.textContent.trim()),
  }));
}
