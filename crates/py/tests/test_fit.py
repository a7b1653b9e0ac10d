"""aeropad.fit on the project's synthetic rig data (made by the model with known
parameters and seeded noise: tests/data): the truth lies in the fitted intervals."""

import pytest

import aeropad

TRUTH = {"km": 260000.0, "xn": -18.0, "xbp": 11.0}


@pytest.fixture(scope="module")
def rig(root):
    return root / "tests" / "data" / "rig_gap_flow.csv"


@pytest.fixture(scope="module")
def report(rig):
    return aeropad.fit(aeropad.Params(), rig, ("km", "xn", "xbp"))


def test_the_truth_lies_in_each_fitted_interval(report):
    fitted = report["fitted"]
    for key, truth in TRUTH.items():
        lo, hi = fitted[key]["ci95"]
        assert lo <= truth <= hi, (key, fitted[key])
    assert fitted["km"]["unit"] == "N/m" and fitted["xn"]["unit"] == "µm"
    assert report["points"] == 16


def test_a_table_of_columns_fits_as_the_file(rig, report):
    rows = [line.split(",") for line in rig.read_text().splitlines() if line and not line.startswith("#")]
    header, data = rows[0], rows[1:]
    table = {name: [float(r[i]) for r in data] for i, name in enumerate(header)}
    assert aeropad.fit(aeropad.Params(), table, "km,xn,xbp") == report


def test_bad_fit_input_names_the_key_or_the_row(rig):
    with pytest.raises(aeropad.InputError, match="unknown parameter `kmm` to fit"):
        aeropad.fit(aeropad.Params(), rig, ["kmm"])
    with pytest.raises(aeropad.InputError, match="row 2"):
        aeropad.fit(aeropad.Params(), "load_n,h_um\n10,20\n20,abc\n30,10\n40,9\n", ["km"])
    with pytest.raises(aeropad.InputError, match="at least 3 rows"):
        aeropad.fit(aeropad.Params(), "load_n,h_um\n10,20\n20,15\n", ["km"])
