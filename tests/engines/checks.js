// The core browser checks, written once against the driver interface (driver.js) and
// run unchanged in every engine: each is { name, run(d, ctx) } and throws on failure.
// ctx: { base (http URL of dist/), dist (its path), assert, skip(reason) }.
import { copyFile, mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import {
  CHART_IDS, bootState, expectChartsDrawn, openApp, renderSeq, sampleCanvas, waitFor,
  waitForRender, waitIdle,
} from './driver.js';

/** The design map's cells when it is complete (48 × 48). */
const MAP_CELLS = 48 * 48;

/** No console error, no start-up failure, no alert shown. */
async function expectClean(d, assert, where) {
  assert.deepEqual(await d.errors(), [], `${where}: console errors`);
  const s = await bootState(d);
  assert.equal(s.boot, 'ok', `${where}: data-boot`);
  assert.equal(s.bootAlertShown, false, `${where}: start-up message shown`);
  assert.deepEqual(s.alerts, [], `${where}: alerts shown`);
}

/** The four chart descriptions (the text a screen reader gets). */
function descriptions(d) {
  return d.eval((ids) => ids.map((id) => document.getElementById(id.replace('chart-', 'desc-')).textContent), CHART_IDS);
}

/** The values of the k_m and x_n sliders and number fields. */
function kmXn(d) {
  return d.eval(() => ['km', 'km-num', 'xn', 'xn-num'].map((id) => document.getElementById(id).value));
}

async function pageLoadsClean(d, { base, assert }) {
  await openApp(d, `${base}/`);
  await expectClean(d, assert, 'the default page');
  const status = await d.eval(() => document.getElementById('status').textContent);
  assert.match(status, /Model worker: [\d.]+ ms for \d+ points/);
}

async function everyChartDraws(d, { base, assert }) {
  await openApp(d, `${base}/`);
  await expectChartsDrawn(d, assert);
  const descs = await descriptions(d);
  for (const [i, text] of descs.entries()) assert.ok(text.length > 20, `${CHART_IDS[i]} description: "${text}"`);
  await expectClean(d, assert, 'after drawing');
}

/** Drag the k_m slider's thumb across most of its track in about one second. */
async function sliderDragRedraws(d, { base, assert }) {
  await openApp(d, `${base}/`);
  const before = await sampleCanvas(d, 'chart-load');
  const box = await d.eval(() => {
    const el = document.getElementById('km');
    el.scrollIntoView({ block: 'center' });
    const r = el.getBoundingClientRect();
    return { left: r.left, width: r.width, y: r.top + r.height / 2, value: el.value, min: el.min, max: el.max };
  });
  // The thumb of the default 180 000 N/m sits at (180000 − min) / (max − min) of the track.
  const start = (Number(box.value) - Number(box.min)) / (Number(box.max) - Number(box.min));
  const steps = 40;
  const points = [];
  for (let i = 0; i <= steps; i++) {
    const f = start + (0.85 - start) * (i / steps);
    points.push({ x: box.left + 8 + f * (box.width - 16), y: box.y });
  }
  const seq0 = await renderSeq(d);
  const t0 = Date.now();
  await d.drag(points, 25);
  const ms = Date.now() - t0;
  const redraws = (await renderSeq(d)) - seq0;
  assert.ok(redraws >= 5, `${redraws} redraws during a ${ms} ms drag`);
  await waitIdle(d);
  const after = await d.eval(() => ({ km: document.getElementById('km').value, url: location.search }));
  assert.ok(Number(after.km) > Number(box.value) + 100_000, `k_m after the drag: ${after.km}`);
  await waitFor(d, (km) => new URLSearchParams(location.search).get('km') === km, after.km,
    { what: `km=${after.km} in the URL` });
  const moved = await sampleCanvas(d, 'chart-load');
  assert.notEqual(moved.hash, before.hash, 'the load chart changed');
  await expectClean(d, assert, 'after the drag');
  return `${redraws} redraws in ${ms} ms`;
}

async function linkRestoresConfiguration(d, { base, assert }) {
  await openApp(d, `${base}/`);
  let seq = await renderSeq(d);
  await d.typeInto('#km-num', '250000');
  seq = await waitForRender(d, seq);
  await d.typeInto('#xn-num', '-25');
  try {
    await waitFor(d, () => /km=250000&xn=-25$/.test(location.search), null, { what: 'km and xn in the URL' });
  } catch (e) {
    const seen = await d.eval(() => [location.search, document.getElementById('km-num').value, document.getElementById('xn-num').value]);
    throw new Error(`${e.message}; the URL's query, #km-num and #xn-num: ${JSON.stringify(seen)}`);
  }
  await waitForRender(d, seq);
  await waitIdle(d);
  const link = await d.eval(() => location.href);
  const values = await kmXn(d);
  const descs = await descriptions(d);
  const hash = (await sampleCanvas(d, 'chart-load')).hash;
  assert.deepEqual(values, ['250000', '250000', '-25', '-25']);

  // A fresh load of the copied address.
  await openApp(d, link);
  assert.deepEqual(await kmXn(d), values, 'the sliders and fields from the link');
  assert.deepEqual(await descriptions(d), descs, 'the chart descriptions from the link');
  assert.equal((await sampleCanvas(d, 'chart-load')).hash, hash, 'the load chart from the link');
  await expectClean(d, assert, 'the restored page');
}

async function offlineFileWorks(d, { dist, assert }) {
  const dir = await mkdtemp(path.join(tmpdir(), 'aeropad-engines-'));
  try {
    const file = path.join(dir, 'aeropad-offline.html');
    await copyFile(path.join(dist, 'aeropad-offline.html'), file);
    await openApp(d, pathToFileURL(file).href);
    await expectChartsDrawn(d, assert);
    const curves = await d.eval(() => Number(document.body.dataset.curvesSeq || 0));
    await d.typeInto('#km-num', '181000');
    await waitFor(d, (n) => Number(document.body.dataset.curvesSeq || 0) > n, curves,
      { what: 'a new answer drawn after k_m changed' });
    await waitIdle(d);
    await expectChartsDrawn(d, assert);
    await expectClean(d, assert, 'the offline file');
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
}

async function designMapFillsIn(d, { base, assert }) {
  await openApp(d, `${base}/?map=1`);
  const cells = await waitFor(d, (n) => {
    const c = Number(document.body.dataset.mapCells || 0);
    return c >= n ? c : 0;
  }, MAP_CELLS, { timeout: 150_000, what: `data-map-cells = ${MAP_CELLS}` });
  assert.equal(cells, MAP_CELLS);
  const progress = await d.eval(() => document.getElementById('map-progress').getAttribute('aria-valuenow'));
  assert.equal(progress, '100');
  const s = await sampleCanvas(d, 'chart-map');
  assert.ok(s.colours > 20, `the map's colours: ${s.colours}`);
  await expectClean(d, assert, 'with the map');
}

export const CORE_CHECKS = [
  { name: 'the page loads with no console error', run: pageLoadsClean },
  { name: 'every chart draws', run: everyChartDraws },
  { name: 'a slider drag redraws several times', run: sliderDragRedraws },
  { name: 'a link restores its configuration', run: linkRestoresConfiguration },
  { name: 'the offline single file works on file://', run: offlineFileWorks },
  { name: 'the design map fills in', run: designMapFillsIn },
];
