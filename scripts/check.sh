#!/usr/bin/env bash
# The one check script: what CI runs (.ci/run) and what the README's test command is.
# Installs what is missing (scripts/setup.sh --browser, idempotent), then:
# fmt, clippy -D warnings (native and wasm32), native tests, the wasm build of the
# model, the Python package's tests (scripts/python.sh), wasm-bindgen tests of the
# worker in headless Chromium, the Trunk release build, the Playwright end-to-end tests
# against dist/, and the cross-engine checks (Chromium, Firefox ESR, WebKitGTK:
# scripts/engines.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --browser
export PATH="$PWD/node_modules/.bin:$HOME/.cargo/bin:$PATH"
export CHROMEDRIVER=/usr/bin/chromedriver
# One pass over everything: no incremental cache (1.0 GB of target/debug in a check run),
# unless the caller asks for one (CARGO_INCREMENTAL=1 bash scripts/check.sh).
export CARGO_INCREMENTAL="${CARGO_INCREMENTAL:-0}"

step() { printf '\n=== %s\n' "$*"; }

step "cargo fmt --check"
cargo fmt --all --check

step "import circles between files (python3 scripts/circles.py: every crates/*/src)"
python3 scripts/circles.py

step "clippy (native, all targets)"
cargo clippy --workspace --all-targets -- -D warnings

step "clippy (wasm32)"
cargo clippy --workspace --target wasm32-unknown-unknown -- -D warnings

step "native tests"
cargo test --workspace

step "model builds for wasm32"
cargo build -p aeropad-model --target wasm32-unknown-unknown

step "script tests (node --test scripts/offline/; python3 -m unittest: scripts/tests/)"
node --test scripts/offline/
python3 -m unittest discover -s scripts/tests

step "python: the aeropad package (maturin build, pytest against the CLI, Dask LocalCluster)"
bash scripts/python.sh

step "browser tests: trunk build (when stale), postbuild (offline file, sw.js), worker wasm tests, Playwright e2e"
bash scripts/e2e.sh

step "cross-engine browser tests: Chromium, Firefox ESR, WebKitGTK (tests/engines)"
bash scripts/engines.sh

step "all checks passed"
