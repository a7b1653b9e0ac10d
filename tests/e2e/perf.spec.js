// The step animation does not run while the lab is off screen
// (an IntersectionObserver stops its frames; a hidden tab stops them by itself), and it
// goes on from where it stood when the lab comes back. Hook: data-step-t on #lab.
// The model worker boot.js starts is the page's; page and workers run one wasm file, and
// the worker loader runs only the files beside it. The charts' canvas backend strokes
// paths of one colour and width together and writes the text state only when it changes,
// from JS strings it keeps.
// The service worker is registered once the page has started. A drag sizes its canvases
// without reading layout.
import { test, expect } from '@playwright/test';
import { expectChartsDrawn, openApp, waitIdle, waitForRender } from './helpers.js';

const stepT = (page) => page.locator('#lab').getAttribute('data-step-t').then(Number);

test('the_step_animation_stands_still_while_the_lab_is_off_screen', async ({ page }) => {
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

test('the_model_worker_boot_js_started_is_the_one_the_page_uses', async ({ page }) => {
  // web/boot.js starts the model worker before the page's wasm; the page adopts it as
  // worker number 1 instead of starting a second one.
  const workers = [];
  page.on('worker', (w) => workers.push(w.url()));
  // Who constructs each Worker: the script on top of the stack.
  await page.addInitScript(() => {
    const Native = window.Worker;
    window.__workerCallers = [];
    window.Worker = function (url, opts) {
      const caller = (new Error().stack || '').split('\n').slice(2).find((l) => /\.js/.test(l)) || '';
      window.__workerCallers.push([String(url), caller]);
      return new Native(url, opts);
    };
    window.Worker.prototype = Native.prototype;
  });
  await openApp(page, '/');
  await waitIdle(page);
  await expect(page.locator('body')).toHaveAttribute('data-worker-gen', '1');
  const loaders = workers.filter((u) => new URL(u).pathname.endsWith('/aeropad-worker_loader.js'));
  expect(loaders, 'one model worker').toHaveLength(1);
  expect(await page.evaluate(() => 'aeropadEarlyWorker' in window), 'taken over by the page').toBe(false);
  const callers = await page.evaluate(() => window.__workerCallers);
  expect(callers, 'one worker, constructed by boot.js').toHaveLength(1);
  expect(callers[0][1]).toContain('boot.js');
  // It answers: a slider move redraws the curves.
  const seq = Number(await page.locator('body').getAttribute('data-curves-seq'));
  await page.locator('#km').fill('150000');
  await expect.poll(async () => Number(await page.locator('body').getAttribute('data-curves-seq'))).toBeGreaterThan(seq);
});

test('the_page_and_its_workers_run_one_wasm_file', async ({ page }) => {
  // One module for the page and its workers: every wasm request, the page's and the
  // workers', is for the file the boot tag names, and the workers start from the loader
  // with the boot tag's glue and wasm in its query.
  const wasm = [];
  page.on('request', (r) => { if (new URL(r.url()).pathname.endsWith('.wasm')) wasm.push(r.url()); });
  const workers = [];
  page.on('worker', (w) => workers.push(w.url()));
  await openApp(page, '/');
  await waitIdle(page);
  const boot = await page.evaluate(() => {
    const tag = document.querySelector('script[data-aeropad-js][data-aeropad-wasm]');
    return { js: tag.dataset.aeropadJs, wasm: new URL(tag.dataset.aeropadWasm, location.href).href };
  });
  expect(wasm.length, 'the page and the model worker both ask for it').toBeGreaterThanOrEqual(2);
  expect(new Set(wasm), 'one wasm file').toEqual(new Set([boot.wasm]));
  expect(workers).toHaveLength(1);
  const query = new URL(workers[0]).searchParams;
  expect(new URL(query.get('wasm'), workers[0]).href).toBe(boot.wasm);
  expect(query.get('js')).toBe(boot.js);
});

test('the_worker_loader_runs_only_files_beside_it', async ({ page }) => {
  await openApp(page, '/');
  const outcome = (query) => page.evaluate((q) => new Promise((resolve) => {
    const w = new Worker(`./aeropad-worker_loader.js${q}`, { type: 'module', name: 'aeropad-model' });
    const done = (what) => { w.terminate(); resolve(what); };
    w.addEventListener('message', () => done('answered'));
    w.addEventListener('error', (ev) => { ev.preventDefault(); done('refused'); });
    setTimeout(() => done('silent'), 10_000);
  }), query);
  const tag = await page.evaluate(() => {
    const t = document.querySelector('script[data-aeropad-js]');
    return { js: t.dataset.aeropadJs, wasm: t.dataset.aeropadWasm };
  });
  const q = (js, wasm) => `?js=${encodeURIComponent(js)}&wasm=${encodeURIComponent(wasm)}`;
  expect(await outcome(q(tag.js, tag.wasm)), 'the boot tag\'s files: Ready').toBe('answered');
  for (const bad of ['', q('https://example.invalid/x.js', tag.wasm), q('sub/x.js', tag.wasm),
    q(tag.js, '../x.wasm'), q(tag.wasm, tag.wasm), q(`${tag.js}?x=1`, tag.wasm)]) {
    expect(await outcome(bad), `refused: ${bad}`).toBe('refused');
  }
});

test('a_redraw_strokes_its_paths_in_batches_and_sets_the_font_only_when_it_changes', async ({ page }) => {
  // Count the canvas calls of one hover redraw of the four steady charts.
  await page.addInitScript(() => {
    window.__calls = {};
    const proto = CanvasRenderingContext2D.prototype;
    const bump = (k) => { window.__calls[k] = (window.__calls[k] || 0) + 1; };
    for (const k of ['stroke', 'moveTo', 'fillText']) {
      const f = proto[k];
      proto[k] = function (...a) { bump(k); return f.apply(this, a); };
    }
    const font = Object.getOwnPropertyDescriptor(proto, 'font');
    Object.defineProperty(proto, 'font', { ...font, set(v) { bump('font'); font.set.call(this, v); } });
  });
  await openApp(page, '/?preset=fig10');
  await waitIdle(page);
  await page.evaluate(() => { window.__calls = {}; });
  const seq = Number(await page.locator('body').getAttribute('data-render-seq'));
  const box = await page.locator('#chart-load').boundingBox();
  await page.mouse.move(box.x + box.width * 0.4, box.y + box.height * 0.5);
  await waitForRender(page, seq);
  const calls = await page.evaluate(() => window.__calls);
  // One stroke per path, as plotters-canvas alone strokes, would make these equal: the
  // dashed passive curve alone is dozens of paths of one colour and width.
  expect(calls.moveTo, 'paths drawn').toBeGreaterThan(100);
  expect(calls.stroke, 'strokes: one per run of paths of one stroke').toBeLessThan(calls.moveTo / 2);
  // The text state is written when it changes, not once a label.
  expect(calls.fillText, 'labels drawn').toBeGreaterThan(40);
  expect(calls.font, 'font writes').toBeLessThan(calls.fillText / 2);
  await expectChartsDrawn(page);
});

test('a_redraw_hands_the_canvas_the_strings_it_made_before', async ({ page }) => {
  // A label, font or colour drawn before goes to the canvas as the JS string kept from
  // then: a redraw decodes none of them from the wasm's memory again.
  await page.addInitScript(() => {
    window.__seen = { decoded: [], labels: [], styles: [], dom: [] };
    const decode = TextDecoder.prototype.decode;
    TextDecoder.prototype.decode = function (...a) {
      const s = decode.apply(this, a);
      window.__seen.decoded.push(s);
      return s;
    };
    const proto = CanvasRenderingContext2D.prototype;
    const fillText = proto.fillText;
    proto.fillText = function (t, ...a) { window.__seen.labels.push(t); return fillText.call(this, t, ...a); };
    for (const k of ['font', 'fillStyle', 'strokeStyle']) {
      const d = Object.getOwnPropertyDescriptor(proto, k);
      Object.defineProperty(proto, k, { ...d, set(v) { window.__seen.styles.push(v); d.set.call(this, v); } });
    }
    // The page's DOM texts and attributes are decoded too, and may read as a label
    // does ("6.2").
    const text = Object.getOwnPropertyDescriptor(Node.prototype, 'textContent');
    Object.defineProperty(Node.prototype, 'textContent', { ...text, set(v) { window.__seen.dom.push(v); text.set.call(this, v); } });
    const setAttribute = Element.prototype.setAttribute;
    Element.prototype.setAttribute = function (k, v) { window.__seen.dom.push(v); return setAttribute.call(this, k, v); };
    const getAttribute = Element.prototype.getAttribute;
    Element.prototype.getAttribute = function (k) { const v = getAttribute.call(this, k); window.__seen.dom.push(v); return v; };
  });
  await openApp(page, '/?preset=fig10');
  await waitIdle(page);
  const box = await page.locator('#chart-load').boundingBox();
  const hoverAt = async (fx) => {
    const seq = Number(await page.locator('body').getAttribute('data-render-seq'));
    await page.mouse.move(box.x + box.width * fx, box.y + box.height * 0.5);
    await waitForRender(page, seq);
  };
  await hoverAt(0.4);
  await hoverAt(0.6);
  // Back where it was: the same labels as two redraws ago.
  await page.evaluate(() => { window.__seen = { decoded: [], labels: [], styles: [], dom: [] }; });
  await hoverAt(0.4);
  const seen = await page.evaluate(() => window.__seen);
  expect(seen.labels.length, 'labels drawn').toBeGreaterThan(40);
  expect(seen.styles.length, 'fonts and colours written').toBeGreaterThan(20);
  // Before, each of them was decoded again: 422 decodes for 110 labels.
  const dom = new Set(seen.dom);
  const handed = new Set([...seen.labels, ...seen.styles].filter((s) => !dom.has(s)));
  expect(seen.decoded.filter((s) => handed.has(s)), 'canvas strings decoded again').toEqual([]);
  await expectChartsDrawn(page);
});

test('a_drag_sizes_its_canvases_without_reading_layout', async ({ page }) => {
  // Each canvas's CSS size is its resize observer's last report: a drag move's redraw
  // calls no getBoundingClientRect on a canvas (each was a forced layout).
  await page.addInitScript(() => {
    window.__rects = 0;
    const f = Element.prototype.getBoundingClientRect;
    Element.prototype.getBoundingClientRect = function () {
      if (this instanceof HTMLCanvasElement) window.__rects++;
      return f.call(this);
    };
  });
  await openApp(page);
  await waitIdle(page);
  await page.evaluate(() => { window.__rects = 0; });
  for (const km of [120000, 130000, 140000]) {
    const seq = Number(await page.locator('body').getAttribute('data-curves-seq'));
    await page.evaluate((v) => {
      const el = document.getElementById('km');
      el.value = String(v);
      el.dispatchEvent(new Event('input', { bubbles: true }));
    }, km);
    await expect.poll(() => page.locator('body').getAttribute('data-curves-seq').then(Number)).toBeGreaterThan(seq);
  }
  expect(await page.evaluate(() => window.__rects), 'layout reads by the redraws').toBe(0);
  await expect(page.locator('#km-num')).toHaveValue('140000');
  await expectChartsDrawn(page);
});

test.describe('service worker', () => {
  test.use({ serviceWorkers: 'allow' });

  test('the_service_worker_is_registered_after_the_first_answer_is_drawn', async ({ page }) => {
    // Its install downloads every built file again: not while the page starts.
    await page.addInitScript(() => {
      window.__marks = {};
      const mark = (name) => { window.__marks[name] ??= performance.now(); };
      const register = ServiceWorkerContainer.prototype.register;
      ServiceWorkerContainer.prototype.register = function (...a) { mark('register'); return register.apply(this, a); };
      new MutationObserver(() => {
        if (Number(document.body?.dataset.curvesSeq || 0) > 0) mark('curves');
        if (window.__marks.curves && document.getElementById('charts')?.getAttribute('aria-busy') === 'false') mark('idle');
      }).observe(document, { attributes: true, subtree: true, attributeFilter: ['data-curves-seq', 'aria-busy'] });
    });
    await openApp(page, '/');
    await page.waitForFunction(() => navigator.serviceWorker.controller !== null);
    const marks = await page.evaluate(() => window.__marks);
    expect(marks.curves, 'first curves drawn').toBeGreaterThan(0);
    expect(marks.register, 'registered once the first answer and its lab are drawn').toBeGreaterThan(marks.idle);
  });
});
