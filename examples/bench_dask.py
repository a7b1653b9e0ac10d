"""Benchmarks of the Python package (not tests): medians of repeated runs on this machine.

1. A tolerance study of 10⁴ parts (no Sobol design: 10⁴ curves) locally (all cores,
   rayon) and on a 2-worker LocalCluster (2 processes × 1 thread, and 2 in-process
   workers), the cluster started once beforehand (its start-up time is printed apart):
   the difference is Dask's overhead.
2. One `aeropad.curve` call from Python against one `aeropad curve` process (the CLI
   binary; AEROPAD_CLI or target/release/aeropad).

    python examples/bench_dask.py [--samples 10000] [--repeats 3] [--calls 30]
"""

import argparse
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
    from distributed import Client, LocalCluster

    p = aeropad.Params(km=2.2e5, xn=-13.7)
    run = lambda **kw: aeropad.tolerance(p, TOL, samples=samples, **STUDY, **kw)
    t_local, local = median_time(run, repeats)
    print(f"tolerance, {samples} curves, local (all {os.cpu_count()} cores): median {t_local:.2f} s")
    for processes in (True, False):
        t = time.perf_counter()
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=processes,
                          dashboard_address=":0") as cluster, Client(cluster) as c:
            start = time.perf_counter() - t
            t_dask, remote = median_time(
                lambda: aeropad.dask.tolerance(p, TOL, samples=samples, client=c, **STUDY),
                repeats,
            )
        same = same_result(remote, local)
        kind = "2 processes × 1 thread" if processes else "2 in-process workers"
        print(f"tolerance, {samples} curves, LocalCluster {kind}: median {t_dask:.2f} s "
              f"({t_dask / t_local:.2f} × local; cluster start {start:.1f} s; same result as local: {same})")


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
