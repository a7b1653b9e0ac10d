#!/usr/bin/env bash
# Browser tests of Aeropad: builds dist/ when a source is newer than it, runs the
# worker-protocol wasm tests (wasm-bindgen-test in headless chromium) and the
# Playwright end-to-end tests (tests/e2e) against dist/ served on 127.0.0.1:8080
# (AEROPAD_E2E_PORT to change); scripts/postbuild.mjs adds the offline file and sw.js.
#   scripts/e2e.sh                 everything
#   scripts/e2e.sh -g presets      extra arguments go to `playwright test`
#   AEROPAD_SKIP_WASM_TESTS=1 …    only the Playwright tests
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh --browser
export PATH="$PWD/node_modules/.bin:$HOME/.cargo/bin:$PATH"
if ! wasm-opt --version 2>/dev/null | grep -q 'version 132'; then
  echo "e2e.sh: node_modules/.bin/wasm-opt is not binaryen 132 (run npm ci)" >&2
  exit 1
fi

stale=0
if [ ! -f dist/index.html ]; then
  stale=1
elif [ -n "$(find crates index.html Trunk.toml web Cargo.toml Cargo.lock .cargo -newer dist/index.html -type f -print -quit)" ]; then
  stale=1
fi
if [ "$stale" = 1 ]; then
  echo "[e2e] trunk build --release"
  trunk build --release
fi
# Always (a second or two): dist/aeropad-offline.html and the stamped dist/sw.js.
echo "[e2e] node scripts/postbuild.mjs"
node scripts/postbuild.mjs

if [ "${AEROPAD_SKIP_WASM_TESTS:-0}" != 1 ]; then
  echo "[e2e] worker protocol tests (wasm-bindgen-test, headless chromium)"
  CHROMEDRIVER="${CHROMEDRIVER:-/usr/bin/chromedriver}" \
    cargo test --target wasm32-unknown-unknown -p aeropad-worker --test protocol
fi

echo "[e2e] playwright test"
npx playwright test "$@"
