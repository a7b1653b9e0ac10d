#!/usr/bin/env bash
# Longest Rust functions under the given folders (default: crates/web/src): a function
# is counted from its `fn` line to the line where its braces close (rustfmt layout).
#   scripts/fn-lengths.sh [DIR…]      prints "lines file:line name", longest first (top 15)
set -euo pipefail
cd "$(dirname "$0")/.."
dirs=("$@")
[ ${#dirs[@]} -eq 0 ] && dirs=(crates/web/src)
find "${dirs[@]}" -name '*.rs' -print0 | xargs -0 awk '
  FNR == 1 { depth = 0; start = 0 }
  {
    line = $0
    sub(/\/\/.*/, "", line)
    if (start == 0 && line ~ /^[[:space:]]*(pub(\([a-z]+\))? )?(const )?(async )?fn [a-z_0-9]+/) {
      match(line, /fn [a-z_0-9]+/); name = substr(line, RSTART + 3, RLENGTH - 3)
      start = FNR; base = depth; opened = 0
    }
    n = gsub(/\{/, "{", line); c = gsub(/\}/, "}", line)
    depth += n - c
    if (start && n > 0) opened = 1
    if (start && opened && depth <= base) {
      printf "%d %s:%d %s\n", FNR - start + 1, FILENAME, start, name; start = 0
    }
    if (start && !opened && line ~ /;[[:space:]]*$/) start = 0
  }' | sort -rn | head -15
