#!/usr/bin/env python3
"""Two `aeropad` binaries (an older build and this one) on the README's command-line
examples: whether each prints the same bytes (stdout, stderr, exit code), then the wall
time of each, the two run in turn (old, new, old, new …) so that the ratio of each pair
holds when the machine's speed drifts. Prints medians; never a verdict.

    git worktree add /tmp/old REV && cargo build --release -p aeropad-cli \\
        --manifest-path /tmp/old/Cargo.toml --target-dir /tmp/old/target
    python3 scripts/cli-compare.py --old /tmp/old/target/release/aeropad \\
        [--new target/release/aeropad] [--runs 9] [--only-output]

Run from the repository root (the fit example reads tests/data/rig_gap_flow.csv).
"""

import argparse
import statistics
import subprocess
import time

COMMANDS = [
    "curve --preset fig11",
    "point --preset fig11 --load 120",
    "partials --h-um 12 --p1-mpa 0.45 --x-um 30",
    "tune --xn -25",
    "tune --km 180000",
    "stability --preset fig11 --load 120",
    "curve --sup_a 70",
    "design --load-min 150 --load-max 250",
    "map --cells 48",
    "field --h-um 12 --p1-mpa 0.45",
    "field --h-um 12 --p1-mpa 0.45 --grid",
    "curve --film reynolds",
    "curve --preset fig7 --film reynolds",
    "step --preset fig11 --load 120 --step -20",
    "step --load 200 --step 20 --integrator dormand-prince",
    "dynstiff --preset fig11 --load 120",
    "keys",
    "--help",
    "tolerance --tol km=5% --tol xn=1 --tol dn=0.01 --load-min 150 --load-max 250 --spec-um 0.5",
    "design --robust --tol km=5% --tol xn=1 --load-min 150 --load-max 250 --spec-um 0.5",
    "fit --data tests/data/rig_gap_flow.csv --fit km,xn,xbp",
]


def run(binary, command):
    """(exit code, stdout, stderr, wall seconds) of one run."""
    t = time.perf_counter()
    r = subprocess.run([binary, *command.split()], capture_output=True)
    return r.returncode, r.stdout, r.stderr, time.perf_counter() - t


def compare(old, new, command, runs):
    """One output line for `command`: same bytes or not, then (both exit 0) the timing."""
    a, b = run(old, command), run(new, command)
    if a[:3] == b[:3]:
        verdict = "identical"
    else:
        parts = [name for name, i in (("exit code", 0), ("stdout", 1), ("stderr", 2)) if a[i] != b[i]]
        verdict = f"differs ({', '.join(parts)}; exit {a[0]} / {b[0]})"
    line = f"{command}: {verdict}"
    if runs and a[0] == 0 and b[0] == 0:
        t_old, t_new = [], []
        for _ in range(runs):
            t_old.append(run(old, command)[3])
            t_new.append(run(new, command)[3])
        ratio = statistics.median(n / o for n, o in zip(t_new, t_old))
        line += (f"; wall median old {statistics.median(t_old) * 1e3:.1f} ms, new "
                 f"{statistics.median(t_new) * 1e3:.1f} ms, new / old {ratio:.2f} ({runs} pairs)")
    return line


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--old", required=True, help="the older build's aeropad binary")
    ap.add_argument("--new", default="target/release/aeropad")
    ap.add_argument("--runs", type=int, default=9, help="timed pairs per command")
    ap.add_argument("--only-output", action="store_true", help="compare outputs, time nothing")
    args = ap.parse_args()
    for command in COMMANDS:
        print(compare(args.old, args.new, command, 0 if args.only_output else args.runs), flush=True)


if __name__ == "__main__":
    main()
