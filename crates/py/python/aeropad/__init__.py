"""Aeropad from Python: the lumped model of a grooved 60 × 30 mm aerostatic pad fed
through a diaphragm valve (Ghodsiyeh et al. 2019), built from the same Rust crates as
the ``aeropad`` command line and the web page.

Every function runs the CLI's code in-process, so its numbers and its error messages
are the CLI's::

    >>> import aeropad
    >>> p = aeropad.Params.preset("fig11")          # aeropad … --preset fig11
    >>> c = aeropad.curve(p)                        # aeropad curve: dict of numpy arrays
    >>> aeropad.point(p, 120)["h_um"]               # aeropad point --load 120
    16.15225221728699

Parameters use the key table's names and display units (``aeropad.keys()``: µm for
``xn``, N/m for ``km``, MPa for ``ps`` …). Errors are ``aeropad.Error`` (a
``ValueError``) subclasses: ``ParamError`` (its ``.key`` names the key), ``InputError``
(``.key`` is the CLI flag) and ``SolveError``. The solvers run without the GIL.

``aeropad.dask`` runs tolerance studies and design maps on a Dask cluster.
"""

import os as _os

from ._native import (
    Error,
    InputError,
    ParamError,
    Params,
    SolveError,
    Study,
    curve,
    design,
    keys,
    map,
    point,
)
from . import _native

__all__ = [
    "Error",
    "InputError",
    "ParamError",
    "Params",
    "SolveError",
    "Study",
    "curve",
    "design",
    "fit",
    "keys",
    "map",
    "point",
    "tolerance",
]

__version__ = "0.1.0"


def _params_from_si(si):
    """Rebuild pickled ``Params`` from their SI values (key table order)."""
    return Params._from_si(si)


def _study_from_args(params, tol, kwargs):
    """Rebuild a pickled ``Study`` from its constructor's arguments."""
    return Study(params, tol, **kwargs)


def _csv_number(v):
    """A number as CSV text that reads back to the same float."""
    return repr(float(v))


def _table_csv(table, keys=None):
    """CSV text of a table of parameter sets or measurements: a mapping of column →
    values (a dict, a pandas DataFrame) or a 2-D array with its column names in ``keys``."""
    if hasattr(table, "columns") and hasattr(table, "__getitem__") and keys is None:
        keys = [str(c) for c in table.columns]
        cols = [list(table[c]) for c in table.columns]
    elif isinstance(table, dict):
        keys = [str(k) for k in table]
        cols = [list(v) for v in table.values()]
    else:
        import numpy as np

        a = np.asarray(table, dtype=float)
        if a.ndim != 2 or keys is None or len(keys) != a.shape[1]:
            raise InputError(
                "`samples`: a 2-D array needs `keys`, one name per column "
                f"(got shape {a.shape} and keys {keys!r})"
            )
        cols = [list(a[:, j]) for j in range(a.shape[1])]
    rows = zip(*cols)
    lines = [",".join(keys)]
    lines += [",".join(_csv_number(v) for v in row) for row in rows]
    return "\n".join(lines) + "\n"


def _study(params, tol, samples, keys, **kwargs):
    """The ``Study`` of ``tolerance``'s arguments (``samples``: a count or a table)."""
    if isinstance(samples, int) and not isinstance(samples, bool):
        return Study(params, tol, samples=samples, **kwargs)
    return Study(params, tol, samples_csv=_table_csv(samples, keys), **kwargs)


def tolerance(
    params,
    tol=None,
    *,
    samples=2000,
    seed=1,
    load_min,
    load_max,
    spec_um,
    dist="uniform",
    sobol=True,
    keys=None,
):
    """A tolerance study on all cores of this machine, as ``aeropad tolerance``.

    ``params``: the nominal point. ``tol``: key → half-width, a number in the key's
    display unit or text such as ``"5%"`` of the nominal (``{"km": "5%", "xn": 1}`` is
    ``--tol km=5% --tol xn=1``). ``samples``: parts to draw (1 … 10⁶), or the parts
    themselves: a pandas DataFrame or dict whose columns are keys (display units), or
    a 2-D array with column names ``keys`` (the CLI's ``--samples-file``). ``seed``: the
    sample streams (the CLI's default 1). ``load_min``, ``load_max`` [N]: the range;
    ``spec_um`` [µm]: the largest allowed gap spread. ``dist``: ``"uniform"`` or
    ``"normal"`` (half-width = 3σ). ``sobol``: add the Saltelli design for Sobol indices
    (samples × (d + 2) curves; ``False`` is ``--no-sobol``).

    Returns the CLI's JSON as a dict (``yield``, ``yield_ci95``, ``spread_um``
    quantiles, ``gap_band``, ``no_equilibrium``, ``sensitivity``, …) plus
    ``per_sample``: numpy arrays ``part``, each varied key, ``spread_um`` (NaN without
    an equilibrium over the whole range), ``min_stiffness_n_per_um``, ``pass``.
    ``aeropad.dask.tolerance`` gives the same result on a cluster.
    """
    study = _study(
        params,
        tol,
        samples,
        keys,
        seed=seed,
        load_min=load_min,
        load_max=load_max,
        spec_um=spec_um,
        dist=dist,
        sobol=sobol,
    )
    return study.run()


def fit(params, data, keys=("km", "xn", "xbp"), *, starts=8, seed=1):
    """Fit the parameters ``keys`` of ``params`` to rig measurements.

    ``data``: a CSV file path, CSV text, or a table (dict / pandas DataFrame) with
    columns ``load_n`` [N] and ``h_um`` [µm], optionally ``flow_nl_min``, ``p1_mpa``
    or ``p1_pa``, ``x_um`` and per-column uncertainties ``h_um_sd`` … (the units of
    the curve CSV, so ``aeropad.curve`` output reads back). ``keys``: the keys to fit
    (every other one keeps its value in ``params``). ``starts``: multi-start count;
    ``seed``: their seed.

    Returns the fit's JSON report as a dict: ``fitted`` (value, std_error, ci95, unit
    per key), ``correlation``, ``identifiable``, ``confounded``, ``residual_rms``,
    ``points``, ``starts``, ``converged``.
    """
    if isinstance(data, (str, _os.PathLike)) and "\n" not in str(data):
        with open(data, encoding="utf-8") as f:
            text = f.read()
    elif isinstance(data, str):
        text = data
    else:
        text = _table_csv(data)
    names = keys if isinstance(keys, str) else ",".join(keys)
    return _native._fit(params, text, names, starts=starts, seed=seed)
