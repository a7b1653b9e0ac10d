#!/usr/bin/env bash
# The page's one performance report (reported, never a pass/fail test): for a BEFORE
# build and this build (dist/), in one run of this machine, interleaved so that both see
# the same load:
#   - scripts/web-bench-drag.mjs at 1× and 4× CPU throttle (back-to-back drag, a 1 s drag
#     at 60 inputs/s, long tasks during each drag), ROUNDS rounds per build;
#   - scripts/draw-bench.mjs at 1× and 4× (one redraw of the four charts: the page's
#     time, the canvases' rasterising, canvas calls), ROUNDS rounds per build;
#   - scripts/cold-load-bench.mjs (a first visit on a slow line: slow 4G, 4× CPU), ROUNDS×2
#     loads per build, interleaved;
#   - scripts/lighthouse.sh (Lighthouse 12.2.3, mobile preset) served plain
#     (`python3 -m http.server`) and compressed (scripts/serve-compressed.py), RUNS each.
# Writes every raw result under OUT and prints one summary table (medians, after/before).
#   scripts/perf-report.sh --before DIR [--rounds 2] [--runs 3] [--out bench-results/perf]
# BEFORE: a dist/ built from the commit to compare with, e.g.
#   git worktree add /tmp/before main && (cd /tmp/before && trunk build --release)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/node_modules/.bin:$HOME/.cargo/bin:$PATH"

before=""
rounds=2
runs=3
out=bench-results/perf
# shellcheck source=lib/options.sh
. scripts/lib/options.sh
parse_options perf-report.sh "before rounds runs out" "" "$@"
[ -f "$before/index.html" ] || { echo "perf-report.sh: --before DIR must hold a built index.html" >&2; exit 2; }
[ -f dist/index.html ] || { echo "perf-report.sh: dist/index.html is missing: run \`trunk build --release\`" >&2; exit 2; }
mkdir -p "$out"
echo "[perf] load average at start: $(cut -d' ' -f1-3 /proc/loadavg)" >&2

for r in $(seq "$rounds"); do
  for side in before after; do
    dir=$([ "$side" = before ] && echo "$before" || echo dist)
    echo "[perf] drag round $r, $side" >&2
    node scripts/web-bench-drag.mjs --dist "$dir" --port 8108 --json "$out/drag-$side-$r.json" >/dev/null
  done
done
for r in $(seq "$rounds"); do
  for side in before after; do
    dir=$([ "$side" = before ] && echo "$before" || echo dist)
    for rate in 1 4; do
      echo "[perf] draw round $r, $side, ${rate}×" >&2
      node scripts/draw-bench.mjs --dist "$dir" --port 8110 --throttle "$rate" \
        --json "$out/draw-$side-$rate-$r.json" >/dev/null
    done
  done
done
echo "[perf] cold loads on a slow line" >&2
node scripts/cold-load-bench.mjs --dist "$before" --dist dist --rounds $((rounds * 2)) --port 8112 \
  --json "$out/cold-load.json" >/dev/null
for serving in plain compressed; do
  for side in before after; do
    dir=$([ "$side" = before ] && echo "$before" || echo dist)
    flag=$([ "$serving" = compressed ] && echo --compressed || true)
    echo "[perf] lighthouse $serving, $side" >&2
    bash scripts/lighthouse.sh $flag --runs "$runs" --port 8109 --dist "$dir" \
      --out "$out/lh-$side" > "$out/lighthouse-$serving-$side.json"
  done
done
echo "[perf] load average at end: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
node scripts/perf-summary.mjs "$out" "$rounds"
