#!/usr/bin/env node
// The summary table of scripts/perf-report.sh: medians over the rounds of the drag and
// draw benchmarks and over the Lighthouse runs, before and after, and their ratio.
//   node scripts/perf-summary.mjs OUT ROUNDS
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

const [out, roundsArg] = process.argv.slice(2);
const rounds = Number(roundsArg || 1);
const read = (f) => JSON.parse(readFileSync(join(out, f), 'utf8'));
const median = (xs) => {
  const s = xs.filter((x) => x !== null && x !== undefined).sort((a, b) => a - b);
  if (s.length === 0) return null;
  const m = (s.length - 1) / 2;
  return (s[Math.floor(m)] + s[Math.ceil(m)]) / 2;
};
const drag = (side) => [...Array(rounds).keys()].map((r) => read(`drag-${side}-${r + 1}.json`));
const run = (res, rate) => res.runs.find((x) => x.cpu_throttle === rate);

// [label, pick(run) → number, unit, better when lower?]
const dragRows = (rate) => [
  [`back-to-back drag, input → curves p50 (${rate}×)`, (x) => x.back_to_back.input_to_curves_redrawn_ms.median, 'ms'],
  [`back-to-back drag, input → curves p95 (${rate}×)`, (x) => x.back_to_back.input_to_curves_redrawn_ms.p95, 'ms'],
  [`1 s drag at 60 inputs/s: curve redraws (${rate}×)`, (x) => x.drag_60_per_s.redraws_during_drag ?? x.drag_60_per_s.redraws, ''],
  [`1 s drag: input → next redraw p95 (${rate}×)`, (x) => x.drag_60_per_s.input_to_next_redraw_ms.p95, 'ms'],
  [`1 s drag: long tasks, count (${rate}×)`, (x) => x.drag_60_per_s.longtasks?.count ?? null, ''],
  [`1 s drag: longest task (${rate}×)`, (x) => x.drag_60_per_s.longtasks?.longest_ms ?? null, 'ms'],
  [`worker time per answer p50 (${rate}×)`, (x) => x.drag_60_per_s.page_status?.worker_total_ms?.median ?? null, 'ms'],
];
const rows = [];
const sides = { before: drag('before'), after: drag('after') };
const rates = sides.after[0].runs.map((x) => x.cpu_throttle);
for (const rate of rates) {
  for (const [label, pick, unit] of dragRows(rate)) {
    const v = (side) => median(sides[side].map((res) => { const x = run(res, rate); return x ? pick(x) : null; }));
    rows.push([label, v('before'), v('after'), unit]);
  }
}
// scripts/draw-bench.mjs: one redraw of the four steady charts (hover, same curves).
const drawRows = (rate) => [
  [`one redraw of the four charts: page time (${rate}×)`, (x) => x.js_ms.median, 'ms'],
  [`one redraw: canvases rasterising it (${rate}×)`, (x) => x.raster_ms.median, 'ms'],
  [`one redraw: canvas calls (${rate}×)`, (x) => Math.round(x.canvas_calls_per_redraw), ''],
  [`one redraw: strokes (${rate}×)`, (x) => Math.round(x.strokes_per_redraw), ''],
];
for (const rate of [1, 4]) {
  for (const [label, pick, unit] of drawRows(rate)) {
    const v = (side) => median([...Array(rounds).keys()].map((r) => {
      try { return pick(read(`draw-${side}-${rate}-${r + 1}.json`)); } catch { return null; }
    }));
    rows.push([label, v('before'), v('after'), unit]);
  }
}
// scripts/cold-load-bench.mjs: builds[0] is the before build, builds[1] this one.
try {
  const cold = read('cold-load.json').builds;
  rows.push(['first visit, slow 4G + 4× CPU: first curves drawn', cold[0].first_curves_ms.median, cold[1].first_curves_ms.median, 'ms']);
  rows.push(['first visit, slow 4G + 4× CPU: their lab drawn', cold[0].first_lab_ms.median, cold[1].first_lab_ms.median, 'ms']);
  // Paint timings: a cold-load.json from an older cold-load-bench.mjs has none.
  const paint = (b, k) => b[k]?.median ?? '—';
  for (const [label, key, unit] of [
    ['first visit, slow 4G + 4× CPU: first contentful paint', 'first_contentful_paint_ms', 'ms'],
    ['first visit, slow 4G + 4× CPU: largest contentful paint', 'largest_contentful_paint_ms', 'ms'],
    ['first visit, slow 4G + 4× CPU: layout shift', 'layout_shift', ''],
  ]) {
    rows.push([label, paint(cold[0], key), paint(cold[1], key), unit]);
  }
} catch {
  // an older report without cold loads
}
for (const serving of ['plain', 'compressed']) {
  const lh = (side) => read(`lighthouse-${serving}-${side}.json`).median;
  const name = serving === 'plain' ? 'python3 -m http.server' : 'compressed';
  rows.push([`Lighthouse performance (${name})`, lh('before').performance, lh('after').performance, '']);
  rows.push([`Lighthouse total blocking time (${name})`, lh('before').tbt_ms, lh('after').tbt_ms, 'ms']);
  rows.push([`Lighthouse largest contentful paint (${name})`, lh('before').lcp_ms, lh('after').lcp_ms, 'ms']);
  rows.push([`Lighthouse main-thread work (${name})`, lh('before').main_thread_work_ms, lh('after').main_thread_work_ms, 'ms']);
}
const fmt = (v, unit) => (v === null ? '—' : unit === 'ms' ? `${v.toFixed(1)} ms` : Number.isInteger(v) ? String(v) : v.toFixed(2));
const lines = [
  `| metric (median of ${rounds} drag and draw rounds / of the Lighthouse runs) | before | after | after / before |`,
  '|---|---|---|---|',
  ...rows.map(([l, b, a, u]) => `| ${l} | ${fmt(b, u)} | ${fmt(a, u)} | ${b && a !== null ? (a / b).toFixed(2) : '—'} |`),
];
const table = lines.join('\n');
writeFileSync(join(out, 'summary.md'), table + '\n');
console.log(table);
