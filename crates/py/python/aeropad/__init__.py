"""Aeropad from Python: the lumped model of a grooved 60 × 30 mm aerostatic pad fed
through a diaphragm valve (Ghodsiyeh et al. 2019), built from the same Rust model as the
``aeropad`` command line and the web page.

Every function runs the CLI's code in-process, so its numbers and its error messages
are the CLI's::

    >>> import aeropad
    >>> p = aeropad.Params.preset("fig11")          # aeropad ... --preset fig11
    >>> c = aeropad.curve(p)                        # aeropad curve: dict of numpy arrays
    >>> aeropad.point(p, 120)["h_um"]               # aeropad point --load 120
    16.15225221728699

Parameters use the key table's names and display units (``aeropad.keys()``; µm for
``xn``, N/m for ``km``, MPa for ``ps`` …). Errors are ``aeropad.Error`` (a
``ValueError``) subclasses: ``ParamError`` (its ``.key`` names the key), ``InputError``
and ``SolveError``. The solvers run without the GIL.

``aeropad.dask`` runs tolerance studies and design maps on a Dask cluster.
"""

from ._native import (
    Error,
    InputError,
    ParamError,
    Params,
    SolveError,
    curve,
    design,
    keys,
    map,
    point,
)

__all__ = [
    "Error",
    "InputError",
    "ParamError",
    "Params",
    "SolveError",
    "curve",
    "design",
    "keys",
    "map",
    "point",
]

__version__ = "0.1.0"


def _params_from_si(si):
    """Rebuild pickled ``Params`` from their SI values (key table order)."""
    return Params._from_si(si)
