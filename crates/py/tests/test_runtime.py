"""How the module behaves in a Python process: the GIL is released while the model
solves, studies pickle for other processes, the docs and stubs describe the API."""

import ast
import inspect
import pathlib
import pickle
import threading
import time

import aeropad

PACKAGE = pathlib.Path(aeropad.__file__).parent


def test_other_threads_run_while_the_model_solves():
    """With the GIL held for the whole solve, the main thread could not tick until
    it ended; released, it ticks every few milliseconds."""
    done = {}
    worker = threading.Thread(
        target=lambda: done.update(r=aeropad.design(aeropad.Params(), 150, 250))
    )
    ticks = 0
    start = time.monotonic()
    worker.start()
    while worker.is_alive():
        ticks += 1
        time.sleep(0.002)
    elapsed = time.monotonic() - start
    assert "r" in done
    assert elapsed > 0.1, "the solve is too short to tell"
    assert ticks >= 10, (ticks, elapsed)


def test_a_study_pickles_to_the_same_study():
    s = aeropad.Study(aeropad.Params(km=2e5), {"km": "5%", "xn": 1}, samples=6, seed=4,
                      load_min=150, load_max=250, spec_um=0.9, dist="normal")
    t = pickle.loads(pickle.dumps(s))
    assert t.total == s.total == 6 * 4
    a, b = s.evaluate(0, t.total), t.evaluate(0, t.total)
    assert a.tobytes() == b.tobytes()
    x, y = s.summarise([a]), t.summarise([b])
    assert x.pop("per_sample")["xn"].tobytes() == y.pop("per_sample")["xn"].tobytes()
    assert x == y and x["dist"] == "normal"


def test_chunks_in_any_order_summarise_to_the_whole_run():
    s = aeropad.Study(aeropad.Params(), {"km": "5%"}, samples=9, seed=2,
                      load_min=150, load_max=250, spec_um=0.9)
    whole = s.run()
    parts = [s.evaluate(a, b) for a, b in [(20, 27), (0, 5), (5, 20)]]
    split = s.summarise(parts)
    assert whole.pop("per_sample").keys() == split.pop("per_sample").keys()
    assert whole == split


def test_help_shows_signatures_and_units():
    assert str(inspect.signature(aeropad.curve)) == (
        "(params, *, n=None, passive=False, method='fast', film='lumped')"
    )
    for f in (aeropad.curve, aeropad.point, aeropad.design, aeropad.map, aeropad.tolerance, aeropad.fit):
        assert f.__doc__ and len(f.__doc__.splitlines()) >= 3, f.__name__
    assert "h_um" in aeropad.curve.__doc__ and "[µm]" in aeropad.curve.__doc__
    assert "dask scheduler" in aeropad.dask.__doc__ and "dask worker tcp://" in aeropad.dask.__doc__


def test_the_stubs_declare_every_public_name():
    stub = ast.parse((PACKAGE / "__init__.pyi").read_text(encoding="utf-8"))
    declared = {n.name for n in stub.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    assert set(aeropad.__all__) <= declared
    dstub = ast.parse((PACKAGE / "dask.pyi").read_text(encoding="utf-8"))
    assert {"tolerance", "map"} <= {n.name for n in dstub.body if isinstance(n, ast.FunctionDef)}
    assert (PACKAGE / "py.typed").exists()
