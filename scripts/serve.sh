#!/usr/bin/env bash
# Build Aeropad's static site and serve it on http://127.0.0.1:8080 (PORT to change).
# On a fresh machine scripts/setup.sh first installs what is missing (trunk,
# wasm-bindgen-cli, npm packages incl. binaryen's wasm-opt 132); later runs skip it.
#   scripts/serve.sh            build (release) and serve
#   PORT=9000 scripts/serve.sh  another port
# The build alone (no server): `trunk build --release && node scripts/postbuild.mjs`.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
# Trunk takes tools from PATH only when their version equals Trunk.toml's pins; the
# wasm-opt must be npm's binaryen 132 (Debian's 108 silently breaks the wasm).
export PATH="$PWD/node_modules/.bin:$HOME/.cargo/bin:$PATH"
if ! wasm-opt --version 2>/dev/null | grep -q 'version 132'; then
  echo "serve.sh: node_modules/.bin/wasm-opt is not binaryen 132 (run npm ci)" >&2
  exit 1
fi
trunk build --release
# The single file dist/aeropad-offline.html and the stamped service worker dist/sw.js.
node scripts/postbuild.mjs

PORT="${PORT:-8080}"
echo "Aeropad: http://127.0.0.1:${PORT}/  (Ctrl-C to stop)"
exec python3 -m http.server "$PORT" --bind 127.0.0.1 --directory dist
