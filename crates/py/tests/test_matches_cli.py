"""The Python results are the command line's: the same numbers to the last printed digit
(every float the CLI prints is the shortest text that reads back to the same double, so
equal floats mean equal text), on the README's examples and a few more."""

import json
import re

import numpy as np
import pytest

import aeropad
from conftest import assert_columns_equal_csv, read_csv


def readme_block(root, command):
    """The lines printed under `$ COMMAND` in one of README.md's example blocks."""
    text = (root / "README.md").read_text(encoding="utf-8")
    at = text.index(f"\n$ {command}\n") + len(command) + 4
    lines = []
    for line in text[at:].split("\n"):
        if line.startswith("$ ") or line.startswith("```"):
            break
        lines.append(line)
    return "\n".join(lines).strip("\n")


def test_curve_of_fig11_equals_the_cli_csv(cli):
    c = aeropad.curve(aeropad.Params.preset("fig11"))
    assert_columns_equal_csv(c, cli.out("curve", "--preset", "fig11"))


def test_curve_head_equals_the_readme(root):
    header, rows = read_csv(readme_block(root, "aeropad curve --preset fig11 | head -3"))
    c = aeropad.curve(aeropad.Params.preset("fig11"))
    for i, row in enumerate(rows):
        for name, field in zip(header, row):
            v = c[name][i]
            if c[name].dtype.kind == "f":
                assert float(field) == v, (name, field, v)
            elif c[name].dtype.kind == "b":
                assert field == str(bool(v)).lower(), name
            else:
                assert field == v, name


def test_point_equals_the_readme_and_the_cli(root, cli):
    p = aeropad.point(aeropad.Params.preset("fig11"), 120)
    assert p == json.loads(readme_block(root, "aeropad point --preset fig11 --load 120"))
    assert p == cli.json("point", "--preset", "fig11", "--load", 120)


@pytest.mark.parametrize(
    "keys, load",
    [({}, 150), ({"km": 2.5e5, "xn": -25}, 200), ({"ps": 0.6, "dn": 0.4}, 80)],
)
def test_point_equals_the_cli_for_other_parameters(cli, keys, load):
    flags = [f"--{k}={v}" for k, v in keys.items()]
    assert aeropad.point(aeropad.Params(**keys), load) == cli.json("point", *flags, "--load", load)


def test_passive_and_resolution_curves_keep_the_columns(cli):
    c = aeropad.curve(aeropad.Params(), passive=True)
    assert_columns_equal_csv(c, cli.out("curve", "--passive"))
    fine = aeropad.curve(aeropad.Params(), n=800)
    window = (fine["h_um"] >= 0.5) & (fine["h_um"] <= 40)
    assert window.sum() >= 800
    assert list(fine) == list(c)


def test_design_equals_the_cli(cli):
    d = aeropad.design(aeropad.Params(), 150, 250)
    assert d == cli.json("design", "--load-min", 150, "--load-max", 250)


def test_map_equals_the_cli_csv(cli):
    m = aeropad.map(aeropad.Params(), cells=4)
    assert_columns_equal_csv(m, cli.out("map", "--cells", 4))


TOL = {"km": "5%", "xn": 1}
TOL_FLAGS = ["--tol", "km=5%", "--tol", "xn=1"]
RANGE = dict(load_min=150, load_max=250, spec_um=0.9)
RANGE_FLAGS = ["--load-min", 150, "--load-max", 250, "--spec-um", 0.9]


def test_tolerance_equals_the_cli_json_and_per_sample_csv(cli, tmp_path):
    r = aeropad.tolerance(aeropad.Params(), TOL, samples=40, seed=3, **RANGE)
    out = tmp_path / "parts.csv"
    report = cli.json(
        "tolerance", *TOL_FLAGS, "--samples", 40, "--seed", 3, *RANGE_FLAGS,
        "--per-sample", out,
    )
    per_sample = r.pop("per_sample")
    assert r == report
    assert_columns_equal_csv(per_sample, out.read_text())


def test_given_parameter_sets_equal_the_cli_samples_file(cli, tmp_path):
    table = {"km": [1.7e5, 1.8e5, 1.9e5, 2.0e5], "xn": [-21.0, -20.0, -19.5, -19.0]}
    path = tmp_path / "sets.csv"
    path.write_text("km,xn\n" + "".join(f"{a},{b}\n" for a, b in zip(*table.values())))
    r = aeropad.tolerance(aeropad.Params(), samples=table, **RANGE)
    r.pop("per_sample")
    assert r == cli.json("tolerance", "--samples-file", path, *RANGE_FLAGS)
    as_array = aeropad.tolerance(
        aeropad.Params(), samples=np.array(list(zip(*table.values()))), keys=["km", "xn"], **RANGE
    )
    as_array.pop("per_sample")
    assert as_array == r


def test_key_table_equals_aeropad_keys(cli):
    """`aeropad keys` prints the table as Markdown (12 significant digits)."""
    rows = [line for line in cli.out("keys").splitlines() if line.startswith("| `")]
    table = aeropad.keys()
    assert len(rows) == len(table)
    for line, k in zip(rows, table):
        cells = [c.strip() for c in line.strip("|").split("|")]
        key, symbol, label, unit, default, allowed = cells
        assert key == f"`{k['key']}`"
        assert (symbol, label) == (k["symbol"], k["label"])
        assert unit == (k["unit"] or "–")
        lo, hi = allowed.split(" … ")
        for text, v in [(default, k["default"]), (lo, k["min"]), (hi, k["max"])]:
            assert float(text) == float(f"{v:.11e}"), (k["key"], text, v)
    assert [k["key"] for k in table] == re.findall(r"^\| `(\w+)`", cli.out("keys"), re.M)
