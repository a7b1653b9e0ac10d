"""Params: the key table's names and display units, presets, the page's links, pickling."""

import pickle
import re

import pytest

import aeropad


def test_display_units_reach_the_model_as_the_cli_flags_do(cli):
    p = aeropad.Params(km=2.5e5, xn=-25, ps="0.6")
    assert (p.km, p.xn, p.ps) == (2.5e5, -25.0, 0.6)
    assert aeropad.point(p, 150) == cli.json("point", "--km", "2.5e5", "--xn", "-25", "--ps", "0.6", "--load", "150")


def test_unnamed_keys_keep_their_defaults():
    d = aeropad.Params().to_dict()
    assert list(d) == [k["key"] for k in aeropad.keys()]
    assert d == {k["key"]: k["default"] for k in aeropad.keys()}
    assert isinstance(d["n"], int)


def test_presets_are_the_cli_presets_with_keys_after_them(cli):
    p = aeropad.Params.preset("fig11", xn=-18)
    assert (p.km, p.xn) == (1.15e5, -18.0)
    assert aeropad.point(p, 100) == cli.json("point", "--preset", "fig11", "--xn", "-18", "--load", "100")
    with pytest.raises(aeropad.InputError, match="unknown preset `fig99`"):
        aeropad.Params.preset("fig99")


def test_links_round_trip_as_the_page_writes_them():
    assert aeropad.Params().to_url() == ""
    p = aeropad.Params(km=250000, xn=-25)
    assert p.to_url() == "km=250000&xn=-25"
    assert aeropad.Params.from_url("?" + p.to_url()) == p
    assert aeropad.Params.from_url("https://example.invalid/aeropad/?km=250000&xn=-25#lab") == p


def test_a_preset_link_starts_from_the_preset_and_given_keys_override_it():
    p = aeropad.Params.from_url("?preset=fig11&km=180000&load=120&pin=km%3D2e5")
    assert (p.km, p.xn) == (180000.0, -17.5)
    assert p == aeropad.Params.preset("fig11", km=180000)


def test_the_page_view_entries_ignored_are_the_pages_own(root):
    """The page's list of non-parameter link entries (crates/web/src/core/state/mod.rs)
    is the list from_url accepts besides the keys and `preset`."""
    src = (root / "crates/web/src/core/state/mod.rs").read_text(encoding="utf-8")
    block = re.search(r"pub const EXTRA_KEYS: &\[&str\] = &\[(.*?)\];", src, re.S).group(1)
    page = re.findall(r'"(\w+)"', block)
    assert ["preset", *aeropad._native._PAGE_VIEW_KEYS] == page


def test_replace_checks_like_the_constructor():
    p = aeropad.Params().replace(km=3e5)
    assert p.km == 3e5 and p.xn == aeropad.Params().xn
    with pytest.raises(aeropad.ParamError):
        p.replace(km=0)


def test_params_pickle_to_the_same_bits():
    p = aeropad.Params(km=123456.789, xn=-17.123456789, ps=0.61)
    q = pickle.loads(pickle.dumps(p))
    assert q == p and q.to_dict() == p.to_dict()


def test_attributes_name_unknown_keys():
    with pytest.raises(AttributeError, match="no key `kmm`"):
        aeropad.Params().kmm


def test_repr_shows_what_differs_from_the_defaults():
    assert repr(aeropad.Params.preset("fig11")) == "Params(km=115000, xn=-17.5)"
