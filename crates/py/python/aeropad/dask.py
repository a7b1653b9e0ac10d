"""Aeropad studies on a Dask cluster (``dask.distributed``).

A tolerance study's samples are independent and each is a pure function of the seed
and its index, so the index range is cut into chunks, every chunk is drawn and
evaluated by one task on some worker, and the per-sample results are summarised on
the client by the same Rust code as the local run: ``aeropad.dask.tolerance`` returns
exactly ``aeropad.tolerance``'s result for the same arguments, however many workers and
chunks. A design map's cells are independent too: ``aeropad.dask.map`` spreads them.

Without ``client`` a ``LocalCluster`` on this machine is started for the call (and
closed after). On several machines start a scheduler on one and a worker on each
(every machine needs this package installed, ``pip install ./crates/py``)::

    dask scheduler                     # prints tcp://HOST:8786
    dask worker tcp://HOST:8786        # on every machine that should compute

and pass the address: ``aeropad.dask.tolerance(..., client="tcp://HOST:8786")`` (or a
``distributed.Client``).
"""

import contextlib

from . import _native, _study

__all__ = ["tolerance", "map"]


def _evaluate(study, start, stop):
    """Task: draw and evaluate samples ``start … stop - 1`` of ``study``."""
    return study.evaluate(start, stop)


def _map_rows(params, indices, cells, tol_um):
    """Task: the CSV rows of the design-map cells ``indices``."""
    return _native._map_rows(params, indices, cells=cells, tol_um=tol_um)


@contextlib.contextmanager
def _client(client):
    """The given ``distributed.Client``, one for a scheduler address, or a new
    ``LocalCluster`` (closed on exit)."""
    from distributed import Client, LocalCluster

    if client is None:
        with LocalCluster(processes=False, dashboard_address=":0") as cluster:
            with Client(cluster) as c:
                yield c
    elif isinstance(client, str):
        with Client(client) as c:
            yield c
    else:
        yield client


def _threads(client):
    """Worker threads in all (at least 1)."""
    return max(1, sum(client.nthreads().values()))


def _ranges(total, chunks):
    """``chunks`` near-equal consecutive index ranges covering ``0 … total - 1``."""
    chunks = max(1, min(chunks, total))
    edges = [total * i // chunks for i in range(chunks + 1)]
    return [(a, b) for a, b in zip(edges, edges[1:]) if b > a]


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
    client=None,
    chunks=None,
):
    """``aeropad.tolerance`` on a Dask cluster: the same arguments and the same result.

    ``client``: a ``distributed.Client``, a scheduler address (``"tcp://HOST:8786"``)
    or None (a ``LocalCluster`` on this machine for this call). ``chunks``: tasks to
    cut the samples into (default: 4 per worker thread).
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
    with _client(client) as c:
        ranges = _ranges(study.total, chunks or 4 * _threads(c))
        [remote] = c.scatter([study], broadcast=True, hash=False)
        futures = [c.submit(_evaluate, remote, a, b, pure=False) for a, b in ranges]
        parts = c.gather(futures)
    return study.summarise(parts)


def map(params, *, cells=48, tol_um=0.2, client=None, chunks=None):
    """``aeropad.map`` on a Dask cluster: the cells split across tasks, the same result.

    ``client`` and ``chunks`` as in ``aeropad.dask.tolerance``.
    """
    n = cells * cells
    _native._map_rows(params, [], cells=cells, tol_um=tol_um)  # check before sending
    with _client(client) as c:
        ranges = _ranges(n, chunks or 4 * _threads(c))
        futures = [
            c.submit(_map_rows, params, list(range(a, b)), cells, tol_um, pure=False)
            for a, b in ranges
        ]
        rows = [row for part in c.gather(futures) for row in part]
    return _native._map_table(rows)
