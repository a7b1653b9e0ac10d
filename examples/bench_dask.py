"""Benchmarks of the Python package (not tests): medians of repeated runs on this machine.

1. A tolerance study of 10⁴ parts (no Sobol design: 10⁴ curves) locally (all cores,
   rayon) and on a 2-worker LocalCluster (2 processes × 1 thread, and 2 in-process
   workers), the clusters started once beforehand (their start-up times are printed
   apart), the three runs in turn in each repeat: the ratio is Dask's overhead.
2. One `aeropad.curve` call from Python against one `aeropad curve` process (the CLI
   binary; AEROPAD_CLI or target/release/aeropad).

    python examples/bench_dask.py [--samples 10000] [--repeats 3] [--calls 30]
"""

import argparse
import contextlib
import os
import pathlib
import statistics
import subprocess
import time

import numpy as np

import aeropad
import aeropad.dask

ROOT = pathlib.Path(__file__).resolve().parents[1]
STUDY = dict(seed=1, load_min=150, load_max=250, spec_um=0.9, sobol=False)
TOL = {"km": "5%", "xn": 1, "dn": 0.01}


def median_time(f, repeats):
    """Median wall time of `repeats` calls of `f` [s], and the last result."""
    times, out = [], None
    for _ in range(repeats):
        t = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


def same_result(a, b):
    """The same JSON fields and bit-equal per-sample arrays (NaN equal to NaN)."""
    a, b = dict(a), dict(b)
    pa, pb = a.pop("per_sample"), b.pop("per_sample")
    return a == b and list(pa) == list(pb) and all(
        pa[k].dtype == pb[k].dtype
        and np.array_equal(pa[k], pb[k], equal_nan=pa[k].dtype.kind == "f")
        for k in pa
    )


def bench_tolerance(samples, repeats):
    """Each repeat runs the study locally, then on each cluster, in turn: the medians and
    the median of each repeat's cluster / local ratio."""
    from distributed import Client, LocalCluster

    p = aeropad.Params(km=2.2e5, xn=-13.7)
    run = lambda **kw: aeropad.tolerance(p, TOL, samples=samples, **STUDY, **kw)
    kinds = {True: "2 processes × 1 thread", False: "2 in-process workers"}
    with contextlib.ExitStack() as stack:
        clients, starts = {}, {}
        for processes in kinds:
            t = time.perf_counter()
            cluster = stack.enter_context(LocalCluster(
                n_workers=2, threads_per_worker=1, processes=processes, dashboard_address=":0"))
            clients[processes] = stack.enter_context(Client(cluster))
            starts[processes] = time.perf_counter() - t
        local = run()
        times = {"local": [], True: [], False: []}
        same = {}
        for _ in range(repeats):
            times["local"].append(median_time(run, 1)[0])
            for processes, c in clients.items():
                t, remote = median_time(
                    lambda: aeropad.dask.tolerance(p, TOL, samples=samples, client=c, **STUDY), 1)
                times[processes].append(t)
                same[processes] = same.get(processes, True) and same_result(remote, local)
    t_local = statistics.median(times["local"])
    print(f"tolerance, {samples} curves, local (all {os.cpu_count()} cores): median {t_local:.2f} s")
    for processes, kind in kinds.items():
        ratio = statistics.median(d / l for d, l in zip(times[processes], times["local"]))
        print(f"tolerance, {samples} curves, LocalCluster {kind}: median "
              f"{statistics.median(times[processes]):.2f} s ({ratio:.2f} × local; cluster start "
              f"{starts[processes]:.1f} s; same result as local: {same[processes]})")


def bench_curve(calls):
    """One Python call and one CLI process in turn, `calls` pairs: the medians and the
    median of the pairs' ratios (pairing keeps the ratio when the machine's speed drifts)."""
    cli = os.environ.get("AEROPAD_CLI") or str(ROOT / "target" / "release" / "aeropad")
    p = aeropad.Params.preset("fig11")
    aeropad.curve(p)
    run = lambda: subprocess.run([cli, "curve", "--preset", "fig11"], check=True,
                                 stdout=subprocess.DEVNULL)
    run()
    t_py, t_cli = [], []
    for _ in range(calls):
        t_py.append(median_time(lambda: aeropad.curve(p), 1)[0])
        t_cli.append(median_time(run, 1)[0])
    ratio = statistics.median(a / b for a, b in zip(t_py, t_cli))
    print(f"one curve (fig11), {calls} pairs: aeropad.curve median "
          f"{statistics.median(t_py) * 1e3:.2f} ms, `aeropad curve` process median "
          f"{statistics.median(t_cli) * 1e3:.2f} ms, Python / CLI {ratio:.2f} ({cli})")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--samples", type=int, default=10_000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--calls", type=int, default=30)
    args = ap.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.2f}")
    bench_curve(args.calls)
    bench_tolerance(args.samples, args.repeats)


if __name__ == "__main__":
    main()
