#!/usr/bin/env bash
# The Python package's tests (crates/py): a virtualenv under target/py-venv (made once,
# then reused), maturin, numpy, dask[distributed] and pytest from PyPI, the extension
# built into it by `maturin develop --release`, the `aeropad` CLI built in release (the
# tests compare the Python results with its output), then pytest. Any failure, pytest's
# "no tests collected" (exit 5) included, is this script's exit code.
# Extra arguments go to pytest (e.g. `bash scripts/python.sh -k dask -x`).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
venv="$PWD/target/py-venv"
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
    "maturin>=1.9.4,<2" numpy "dask[distributed]" pytest
(cd crates/py && VIRTUAL_ENV="$venv" "$venv/bin/maturin" develop --release --quiet)
cargo build --release --quiet -p aeropad-cli --bin aeropad
AEROPAD_CLI="$PWD/target/release/aeropad" "$venv/bin/python" -m pytest crates/py/tests -q "$@"
