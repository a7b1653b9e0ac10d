#!/usr/bin/env bash
# The cross-engine browser tests (tests/engines): the same core checks and width sweep
# in Chromium (puppeteer-core, CDP), Firefox ESR (puppeteer-core, WebDriver BiDi) and
# WebKitGTK (selenium-webdriver, WebKitWebDriver + MiniBrowser inside xvfb-run), against
# dist/ as it is (building it is scripts/e2e.sh's job; check.sh runs this after it).
#   scripts/engines.sh                   all three engines
#   scripts/engines.sh firefox webkit    only those (chromium, firefox, webkit)
#   AEROPAD_ENGINE_TIMEOUT=600 …         the time limit of one engine [s] (default 420)
# Each engine runs in its own process group under a hard time limit; whatever it
# started (browser, driver, server, display) is ended with that group afterwards.
# The closing note lists each engine's version and its counts of checks.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ ! -f dist/index.html ] || [ ! -f dist/aeropad-offline.html ]; then
  echo "engines.sh: dist/ is not built (run scripts/e2e.sh, or trunk build --release && node scripts/postbuild.mjs)" >&2
  exit 1
fi
for exe in /usr/bin/chromium /usr/bin/firefox-esr /usr/bin/WebKitWebDriver /usr/bin/xvfb-run; do
  if [ ! -x "$exe" ]; then
    echo "engines.sh: $exe is missing (run scripts/setup.sh --browser)" >&2
    exit 1
  fi
done
if [ ! -d node_modules/puppeteer-core ] || [ ! -d node_modules/selenium-webdriver ]; then
  echo "engines.sh: npm packages missing (run npm ci)" >&2
  exit 1
fi

engines=("$@")
[ ${#engines[@]} -gt 0 ] || engines=(chromium firefox webkit)
limit="${AEROPAD_ENGINE_TIMEOUT:-420}"
mkdir -p test-results/engines
rm -f test-results/engines/*.json

status=0
start_all=$(date +%s)
for engine in "${engines[@]}"; do
  file="tests/engines/$engine.test.js"
  if [ ! -f "$file" ]; then
    echo "engines.sh: no engine '$engine' (chromium, firefox, webkit)" >&2
    exit 2
  fi
  cmd=(node --test --test-reporter=spec "$file")
  # WebKitWebDriver and MiniBrowser need a display: the driver is started by the test,
  # so both run inside the same xvfb-run (a screen wide enough for the 1920 px sweep).
  if [ "$engine" = webkit ]; then
    cmd=(xvfb-run -a -s "-screen 0 2560x1440x24" "${cmd[@]}")
  fi
  printf '\n--- %s\n' "$engine"
  t0=$(date +%s)
  # setsid: the engine's own session, so that the clean-up reaches the browser, the
  # driver and the display it started (by session id), and nothing else.
  set +e
  setsid timeout --kill-after=15 "$limit" "${cmd[@]}" &
  pid=$!
  wait "$pid"
  rc=$?
  set -e
  # Anything of that session still running (a browser left by a killed runner).
  pkill -KILL -s "$pid" 2>/dev/null || true
  if [ "$rc" = 124 ] || [ "$rc" = 137 ]; then
    echo "engines.sh: $engine stopped at its time limit of ${limit} s" >&2
  fi
  echo "[engines] $engine: exit $rc in $(( $(date +%s) - t0 )) s"
  [ "$rc" = 0 ] || status=1
done

printf '\n=== cross-engine checks (%s s)\n' "$(( $(date +%s) - start_all ))"
node -e '
const fs = require("fs");
for (const e of process.argv.slice(1)) {
  const f = `test-results/engines/${e}.json`;
  if (!fs.existsSync(f)) { console.log(`${e}: no result (did not finish)`); continue; }
  const r = JSON.parse(fs.readFileSync(f, "utf8"));
  const sweep = Object.values(r.sweep).reduce((n, s) => n + s.scrolling.length, 0);
  console.log(`${r.title} ${r.version}: ${r.run} checks run, ${r.passed} passed, ${r.failed} failed, ${r.skipped} skipped; sweep: ${sweep} widths scroll sideways`);
}' "${engines[@]}"
exit "$status"
