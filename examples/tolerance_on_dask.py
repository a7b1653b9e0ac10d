"""Aeropad from Python: a preset, an x_n sweep (plotted if matplotlib is installed) and a
tolerance study on a Dask cluster, checked against the same study run locally.

    python examples/tolerance_on_dask.py                          # a LocalCluster here
    python examples/tolerance_on_dask.py --scheduler tcp://HOST:8786

For a real cluster, on one machine `dask scheduler` (it prints tcp://HOST:8786), on every
machine that should compute `dask worker tcp://HOST:8786`; each needs the package
(`pip install ./crates/py`).
"""

import argparse
import time

import numpy as np

import aeropad
import aeropad.dask


def sweep_xn(base, values):
    """The load–gap curve of `base` at each x_n [µm]."""
    return {xn: aeropad.curve(base.replace(xn=xn)) for xn in values}


def plot(curves, path):
    """Gap over load for every swept x_n, to `path` (skipped without matplotlib)."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no plot")
        return
    fig, ax = plt.subplots(figsize=(6, 4))
    for xn, c in curves.items():
        window = (c["h_um"] > 0.5) & (c["h_um"] < 40)
        ax.plot(c["load_n"][window], c["h_um"][window], label=f"x_n = {xn:g} µm")
    ax.set_xlabel("load F [N]")
    ax.set_ylabel("gap h [µm]")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"plot: {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--preset", default="fig11")
    ap.add_argument("--scheduler", help="a Dask scheduler address (default: a LocalCluster)")
    ap.add_argument("--samples", type=int, default=400)
    ap.add_argument("--plot", default="xn_sweep.png")
    args = ap.parse_args()

    base = aeropad.Params.preset(args.preset)
    print(f"{args.preset}: {base}  (link: ?{base.to_url()})")
    curves = sweep_xn(base, np.arange(-25.0, -9.0, 5.0))
    for xn, c in curves.items():
        at = aeropad.point(base.replace(xn=xn), 150)
        print(f"  x_n {xn:6.1f} µm: h(150 N) = {at['h_um']:.3f} µm, zone {at['zone']}, "
              f"{len(c['h_um'])} curve points")
    plot(curves, args.plot)

    study = dict(samples=args.samples, seed=1, load_min=150, load_max=250, spec_um=0.9)
    tol = {"km": "5%", "xn": 1, "dn": 0.01}
    nominal = aeropad.Params(km=2.2e5, xn=-13.7)
    t = time.perf_counter()
    local = aeropad.tolerance(nominal, tol, **study)
    t_local = time.perf_counter() - t
    if args.scheduler:
        client = args.scheduler
    else:
        from distributed import Client, LocalCluster

        cluster = LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=":0")
        client = Client(cluster)
    t = time.perf_counter()
    remote = aeropad.dask.tolerance(nominal, tol, client=client, **study)
    t_dask = time.perf_counter() - t

    same = {k: v for k, v in local.items() if k != "per_sample"} == {
        k: v for k, v in remote.items() if k != "per_sample"
    } and all(
        np.array_equal(local["per_sample"][k], remote["per_sample"][k], equal_nan=True)
        for k in local["per_sample"]
    )
    print(f"tolerance study, {args.samples} parts ({local['evaluations']} curves): "
          f"local {t_local:.1f} s, Dask {t_dask:.1f} s, identical: {same}")
    print(f"  yield {local['yield']:.3f} (95 % {local['yield_ci95'][0]:.3f} … "
          f"{local['yield_ci95'][1]:.3f}), spread q50 {local['spread_um']['q50_um']:.3f} µm")
    for s in local["sensitivity"]:
        print(f"  {s['key']:>3} ±{s['half_width']:g} {s['unit']}: Spearman {s['spearman']:+.2f}, "
              f"Sobol first {s['sobol_first']:.2f}, total {s['sobol_total']:.2f}")


if __name__ == "__main__":
    main()
