#!/usr/bin/env bash
# Fuzzing of Aeropad; NOT run by CI (slow): CI replays the kept inputs
# in fuzz/regressions/ through the same checks (crates/{model,cli}/tests/fuzz_regressions.rs).
#
# Usage: scripts/fuzz.sh [TARGET...]      targets: query params cli (default: all three)
# Env:   FUZZ_SECONDS=60       fuzzing time per target [s]
#        FUZZ_SANITIZER=none   cargo-fuzz sanitizer (the code is safe Rust; `address` is ~2x slower)
#        FUZZ_KEEP_NEW=10      at most this many new coverage-increasing inputs kept per target
#        FUZZ_KEEP_CRASHES=5   at most this many new failing inputs kept per target (as open-*)
#
# Installs cargo-fuzz if missing (idempotent). Only stable rustc is installed, so the
# nightly flags cargo-fuzz passes are enabled with RUSTC_BOOTSTRAP=1. libFuzzer runs in
# fork mode and keeps going after a failure; each target's log is fuzz/artifacts/<t>.log.
# Afterwards the new failing inputs are copied to fuzz/regressions/<t>/open-<name> (the
# replay test skips open-* until fixed), and the inputs of fuzz/corpus/<t> that add
# coverage to the kept set (libFuzzer -merge=1) to fuzz/regressions/<t>/cov-<sha1>.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
export RUSTC_BOOTSTRAP=1

SECONDS_PER_TARGET="${FUZZ_SECONDS:-60}"
SANITIZER="${FUZZ_SANITIZER:-none}"
KEEP_NEW="${FUZZ_KEEP_NEW:-10}"
KEEP_CRASHES="${FUZZ_KEEP_CRASHES:-5}"
if [ "$#" -gt 0 ]; then targets=("$@"); else targets=(query params cli); fi

if ! command -v cargo-fuzz >/dev/null 2>&1; then
    echo "installing cargo-fuzz"
    cargo install cargo-fuzz --locked || cargo install cargo-fuzz
fi

# Per-target libFuzzer options: the query codec gets a dictionary and inputs long enough
# to pass its 256-byte value and 4096-byte extra limits; the others decode short inputs.
target_opts() {
    case "$1" in
        query) echo "-dict=fuzz/dict/query.dict -max_len=8192" ;;
        params) echo "-max_len=256" ;;
        cli) echo "-max_len=512" ;;
        *) echo "unknown target $1 (known: query params cli)" >&2; return 1 ;;
    esac
}
for t in "${targets[@]}"; do target_opts "$t" >/dev/null; done

cargo fuzz build -s "$SANITIZER"
triple="$(rustc -vV | sed -n 's/^host: //p')"
bin_dir="fuzz/target/$triple/release"

sha() { sha1sum "$1" | cut -d' ' -f1; }
# Whether a file with the same content is already kept.
kept() {
    local h f
    h="$(sha "$1")"
    for f in "fuzz/regressions/$2"/*; do
        [ -f "$f" ] && [ "$(sha "$f")" = "$h" ] && return 0
    done
    return 1
}

summary=()
status=0
# libFuzzer writes the artifacts of re-runs and merges here, not into the working directory.
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
for t in "${targets[@]}"; do
    mkdir -p "fuzz/corpus/$t" "fuzz/artifacts/$t" "fuzz/regressions/$t"
    log="fuzz/artifacts/$t.log"
    stamp="$(mktemp)"
    echo
    echo "=== $t: fuzzing for ${SECONDS_PER_TARGET} s (log: $log)"
    # shellcheck disable=SC2046  # the options are words
    cargo fuzz run -s "$SANITIZER" "$t" "fuzz/corpus/$t" "fuzz/regressions/$t" -- \
        -max_total_time="$SECONDS_PER_TARGET" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 \
        -ignore_ooms=1 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        $(target_opts "$t") >"$log" 2>&1 || echo "(cargo fuzz exited with $?; see $log)"

    # Inputs tried: the last `#N:` status line (fork mode) or `Done N runs`.
    runs="$(grep -oE '^#[0-9]+' "$log" | tail -n 1 | tr -d '#' || true)"
    done_runs="$(sed -nE 's/^Done ([0-9]+) runs.*/\1/p' "$log" | tail -n 1)"
    runs="${done_runs:-${runs:-0}}"
    if [ "$runs" = 0 ]; then
        echo "!!! $t tried no inputs (build failure?): see $log"
        status=1
    fi
    failed="$(grep -oE 'oom/timeout/crash: [0-9]+/[0-9]+/[0-9]+' "$log" | tail -n 1 | cut -d' ' -f2 || true)"
    cov="$(grep -oE '^#[0-9]+: cov: [0-9]+' "$log" | tail -n 1 | sed 's/.*cov: //' || true)"

    # New failing inputs (smallest first), kept as open-* with the violation they show.
    new_crashes=0
    while IFS= read -r f; do
        [ -n "$f" ] || continue
        kept "$f" "$t" && continue
        [ "$new_crashes" -ge "$KEEP_CRASHES" ] && break
        name="open-$(basename "$f")"
        cp "$f" "fuzz/regressions/$t/$name"
        new_crashes=$((new_crashes + 1))
        echo "--- new failing input fuzz/regressions/$t/$name:"
        "$bin_dir/$t" -timeout=10 -artifact_prefix="$scratch/" "$f" 2>&1 | grep -a -A1 -m1 -E 'panicked at|ERROR: libFuzzer' | cut -c1-400 || true
    done < <(find "fuzz/artifacts/$t" -type f -newer "$stamp" \
        \( -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'leak-*' \) \
        -printf '%s %p\n' | sort -n | cut -d' ' -f2-)
    rm -f "$stamp"

    # Coverage-increasing inputs relative to the kept set.
    merged="$(mktemp -d)"
    find "fuzz/regressions/$t" -maxdepth 1 -type f ! -name 'open-*' -exec cp {} "$merged/" \;
    before="$(mktemp)"
    ls "$merged" | sort >"$before"
    # Inputs of the corpus that fail are skipped (their artifacts go to the scratch dir).
    "$bin_dir/$t" -merge=1 -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$scratch/" \
        $(target_opts "$t" | sed 's/-dict=[^ ]*//') \
        "$merged" "fuzz/corpus/$t" >"fuzz/artifacts/$t.merge.log" 2>&1 || true
    new_cov=0
    while IFS= read -r f; do
        [ -n "$f" ] || continue
        [ "$new_cov" -ge "$KEEP_NEW" ] && break
        kept "$merged/$f" "$t" && continue
        cp "$merged/$f" "fuzz/regressions/$t/cov-$(sha "$merged/$f")"
        new_cov=$((new_cov + 1))
    done < <(comm -13 "$before" <(ls "$merged" | sort) | while IFS= read -r f; do
        printf '%s %s\n' "$(stat -c %s "$merged/$f")" "$f"
    done | sort -n | cut -d' ' -f2-)
    rm -rf "$merged" "$before"

    summary+=("$(printf '%-7s %10s %8s %6s %14s %9s %8s' "$t" "$runs" \
        "$((runs / (SECONDS_PER_TARGET > 0 ? SECONDS_PER_TARGET : 1)))" "${cov:-?}" \
        "${failed:-0/0/0}" "$new_crashes" "$new_cov")")
done

echo
echo "=== fuzzing summary (${SECONDS_PER_TARGET} s per target, sanitizer: $SANITIZER)"
printf '%-7s %10s %8s %6s %14s %9s %8s\n' target inputs "inputs/s" cov "oom/tmo/crash" "new open" "new cov"
printf '%s\n' "${summary[@]}"
echo "kept inputs: fuzz/regressions/<target>/ (open-* = still failing; replayed by cargo test)"
exit "$status"
