#!/usr/bin/env bash
# Idempotent set-up: checks what is there and installs only what is missing.
#   scripts/setup.sh            Rust wasm target, trunk, wasm-bindgen-cli, npm packages
#   scripts/setup.sh --browser  also the browser tests' engines from Debian: chromium +
#                               chromium-driver, firefox-esr, webkit2gtk-driver, xvfb
#   scripts/setup.sh --bench    also Python's brotli module, so that the benchmarks'
#                               compressing server (serve-compressed.py) sends brotli
# Versions are pinned here, in Trunk.toml [tools] and in Cargo.lock; keep them equal.
set -euo pipefail
cd "$(dirname "$0")/.."

TRUNK_VERSION=0.21.14
WASM_BINDGEN_VERSION=0.2.130
want_browser=0
want_bench=0
for arg in "$@"; do
  case "$arg" in
    --browser) want_browser=1 ;;
    --bench) want_bench=1 ;;
    *) echo "setup.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done

export PATH="$HOME/.cargo/bin:$PATH"
log() { printf '[setup] %s\n' "$*"; }

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  log "adding rust target wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi
for comp in rustfmt clippy; do
  if ! rustup component list --installed | grep -q "^$comp"; then
    rustup component add "$comp"
  fi
done

if [ "$(trunk --version 2>/dev/null || true)" != "trunk $TRUNK_VERSION" ]; then
  log "installing trunk $TRUNK_VERSION (several minutes, once)"
  CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 \
    cargo install trunk --locked --version "$TRUNK_VERSION"
fi

if [ "$(wasm-bindgen --version 2>/dev/null || true)" != "wasm-bindgen $WASM_BINDGEN_VERSION" ]; then
  log "installing wasm-bindgen-cli $WASM_BINDGEN_VERSION (a few minutes, once)"
  # Not --locked: its lockfile pins a crate version the registry here lacks.
  CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 \
    cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION" --force
fi

if [ -f package.json ]; then
  if [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
    log "npm ci (playwright test runner, binaryen's wasm-opt)"
    npm ci --no-audit --no-fund
  fi
fi

if [ "$want_browser" = 1 ]; then
  # The browser tests' three engines (Chromium, Firefox ESR, WebKitGTK), their drivers,
  # and the virtual display WebKitGTK needs; one apt-get call (only one apt runs at a time).
  missing=0
  for exe in /usr/bin/chromium /usr/bin/chromedriver /usr/bin/firefox-esr \
    /usr/bin/WebKitWebDriver /usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser \
    /usr/bin/xvfb-run; do
    [ -x "$exe" ] || missing=1
  done
  if [ "$missing" = 1 ]; then
    log "installing Debian chromium, chromium-driver, firefox-esr, webkit2gtk-driver, xvfb (about 5 minutes)"
    SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq \
      chromium chromium-driver firefox-esr webkit2gtk-driver xvfb
  fi
fi
if [ "$want_bench" = 1 ] && ! python3 -c 'import brotli' 2>/dev/null; then
  log "installing Python's brotli module (PyPI)"
  python3 -m pip install --quiet brotli
fi
log "ok"
