"""Bad input raises an `aeropad.Error` (a ValueError) whose message is the CLI's line and
whose `.key` names the key; nothing takes the interpreter down."""

import subprocess
import sys

import pytest

import aeropad


@pytest.mark.parametrize(
    "keys, flags, key",
    [
        ({"km": -5}, ["--km", "-5"], "km"),
        ({"km": "abc"}, ["--km", "abc"], "km"),
        ({"km": float("nan")}, ["--km", "NaN"], "km"),
        ({"n": 2.5}, ["--n", "2.5"], "n"),
        ({"sup_a": 70}, ["--sup_a", "70"], "sup_a"),
        ({"sup_b": 30}, ["--sup-b", "30"], "sup_b"),
    ],
)
def test_bad_parameter_is_a_param_error_with_the_cli_message(cli, keys, flags, key):
    with pytest.raises(aeropad.ParamError) as e:
        aeropad.Params(**keys)
    assert e.value.key == key
    assert str(e.value) == cli.error("point", "--load", "100", *flags)
    assert isinstance(e.value, ValueError) and isinstance(e.value, aeropad.Error)


def test_cross_rule_message_names_the_key():
    with pytest.raises(aeropad.ParamError, match=r"^`sup_a`: grooved rectangle must be shorter than the pad \(a < A\)$"):
        aeropad.Params(sup_a=70)


def test_unknown_key_names_it_and_lists_the_known_ones():
    with pytest.raises(aeropad.ParamError) as e:
        aeropad.Params(kmm=2e5)
    assert e.value.key == "kmm"
    assert str(e.value).startswith("unknown parameter `kmm` (known: km, xn, ")


def test_bad_url_names_every_bad_key():
    with pytest.raises(aeropad.ParamError) as e:
        aeropad.Params.from_url("https://example.invalid/?km=abc&xn=-25&zz=1")
    assert e.value.key == "km"
    assert "`km`: `abc` is not a number" in str(e.value)
    assert "unknown parameter `zz`" in str(e.value)
    with pytest.raises(aeropad.ParamError, match="`xn` = 500 µm is outside"):
        aeropad.Params.from_url("?xn=500")


def test_load_no_equilibrium_carries_is_an_input_error_as_the_cli(cli):
    with pytest.raises(aeropad.InputError) as e:
        aeropad.point(aeropad.Params(), 1e6)
    assert e.value.key == "--load"
    assert str(e.value) == cli.error("point", "--load", "1e6")


def test_tolerance_errors_are_the_cli_ones(cli):
    cases = [
        ({"km": -1}, ["--tol", "km=-1"]),
        ({"bogus": 1}, ["--tol", "bogus=1"]),
        ({"km": "200%"}, ["--tol", "km=200%"]),
        ({"n": 1}, ["--tol", "n=1"]),
    ]
    for tol, flags in cases:
        with pytest.raises(aeropad.InputError) as e:
            aeropad.tolerance(aeropad.Params(), tol, samples=10, load_min=150, load_max=250, spec_um=1)
        assert str(e.value) == cli.error(
            "tolerance", *flags, "--samples", "10", "--load-min", "150", "--load-max", "250", "--spec-um", "1"
        )
    with pytest.raises(aeropad.InputError, match="samples"):
        aeropad.tolerance(aeropad.Params(), {"km": "5%"}, samples=0, load_min=150, load_max=250, spec_um=1)
    with pytest.raises(aeropad.InputError, match="spec"):
        aeropad.tolerance(aeropad.Params(), {"km": "5%"}, samples=10, load_min=150, load_max=250, spec_um=-1)


def test_method_and_film_are_checked():
    with pytest.raises(aeropad.InputError, match="`--method`"):
        aeropad.curve(aeropad.Params(), method="slow")
    with pytest.raises(aeropad.InputError, match="`--film`"):
        aeropad.curve(aeropad.Params(), film="foam")
    with pytest.raises(aeropad.InputError, match="`n`: must be"):
        aeropad.curve(aeropad.Params(), n=1)


def test_a_rust_panic_is_a_python_exception_and_the_interpreter_goes_on():
    code = (
        "import aeropad\n"
        "try:\n"
        "    aeropad._native._panic('model invariant broken')\n"
        "except BaseException as e:\n"
        "    print(type(e).__name__, e)\n"
        "print(aeropad.point(aeropad.Params(), 150)['load_n'])\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[0] == "PanicException model invariant broken"
    assert float(r.stdout.splitlines()[1]) == pytest.approx(150)
