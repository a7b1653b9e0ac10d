"""A Dask cluster gives the local result: chunks of sample indices (or map cells)
computed by different workers and put back together are the whole study."""

import numpy as np
import pytest

distributed = pytest.importorskip("distributed")

import aeropad
import aeropad.dask


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=False, dashboard_address=":0"
    ) as cluster, distributed.Client(cluster) as c:
        yield c


def same(a, b):
    """Equal results: the same JSON fields and bit-equal per-sample arrays (NaN = NaN)."""
    a, b = dict(a), dict(b)
    pa, pb = a.pop("per_sample"), b.pop("per_sample")
    assert a == b
    assert list(pa) == list(pb)
    for k in pa:
        assert pa[k].dtype == pb[k].dtype
        assert np.array_equal(pa[k], pb[k], equal_nan=pa[k].dtype.kind == "f"), k


STUDY = dict(samples=60, seed=7, load_min=150, load_max=250, spec_um=0.9)


def test_two_workers_give_the_local_tolerance_result(client):
    p = aeropad.Params()
    tol = {"km": "5%", "xn": 1, "dn": 0.01}
    local = aeropad.tolerance(p, tol, **STUDY)
    assert len(client.nthreads()) == 2
    for chunks in (None, 7):
        same(aeropad.dask.tolerance(p, tol, client=client, chunks=chunks, **STUDY), local)


def test_normal_tolerances_and_no_sobol_split_the_same(client):
    p = aeropad.Params.preset("fig10")
    tol = {"km": "3%", "xn": 0.5}
    kw = dict(STUDY, dist="normal", sobol=False)
    same(aeropad.dask.tolerance(p, tol, client=client, chunks=5, **kw), aeropad.tolerance(p, tol, **kw))


def test_another_seed_gives_other_parts(client):
    p = aeropad.Params()
    a = aeropad.dask.tolerance(p, {"km": "5%"}, client=client, **STUDY)
    b = aeropad.dask.tolerance(p, {"km": "5%"}, client=client, **dict(STUDY, seed=8))
    assert not np.array_equal(a["per_sample"]["km"], b["per_sample"]["km"])


def test_the_design_map_split_over_workers_is_the_local_map(client):
    p = aeropad.Params()
    local = aeropad.map(p, cells=6)
    split = aeropad.dask.map(p, cells=6, client=client, chunks=5)
    assert list(split) == list(local)
    for k in local:
        assert np.array_equal(split[k], local[k], equal_nan=local[k].dtype.kind == "f"), k


def test_a_bad_study_fails_on_the_client_before_any_task(client):
    with pytest.raises(aeropad.InputError, match="`--tol`"):
        aeropad.dask.tolerance(aeropad.Params(), {"km": -1}, client=client, **STUDY)


def test_without_a_client_a_local_cluster_runs_the_study():
    p = aeropad.Params()
    kw = dict(STUDY, samples=8, sobol=False)
    same(aeropad.dask.tolerance(p, {"km": "5%"}, **kw), aeropad.tolerance(p, {"km": "5%"}, **kw))


def test_worker_processes_give_the_local_result():
    """Across processes the study and the results travel pickled (and the result
    arrays may arrive unaligned): still the local result."""
    p = aeropad.Params()
    kw = dict(STUDY, samples=20)
    tol = {"km": "5%", "xn": 1}
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0"
    ) as cluster, distributed.Client(cluster) as c:
        same(aeropad.dask.tolerance(p, tol, client=c, chunks=6, **kw), aeropad.tolerance(p, tol, **kw))
        local = aeropad.map(p, cells=3)
        split = aeropad.dask.map(p, cells=3, client=c)
    for k in local:
        assert np.array_equal(split[k], local[k], equal_nan=local[k].dtype.kind == "f"), k
