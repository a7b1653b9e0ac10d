"""Shared fixtures: the repository root and the `aeropad` command line built from the
same sources (AEROPAD_CLI, else target/release/aeropad, else target/debug/aeropad)."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]


def cli_path():
    given = os.environ.get("AEROPAD_CLI")
    if given:
        return pathlib.Path(given)
    for profile in ("release", "debug"):
        p = ROOT / "target" / profile / "aeropad"
        if p.exists():
            return p
    raise RuntimeError(
        "no aeropad binary: build it (cargo build --release -p aeropad-cli) or set AEROPAD_CLI"
    )


class Cli:
    """Runs `aeropad ARGS…` and returns stdout (or the failure's stderr)."""

    def __init__(self, path):
        self.path = path

    def run(self, *args):
        return subprocess.run(
            [str(self.path), *map(str, args)], capture_output=True, text=True
        )

    def out(self, *args):
        r = self.run(*args)
        assert r.returncode == 0, r.stderr
        return r.stdout

    def json(self, *args):
        return json.loads(self.out(*args))

    def error(self, *args):
        """The one-line message of a failing run, without its `error: ` prefix."""
        r = self.run(*args)
        assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
        line = r.stderr.strip()
        assert line.startswith("error: ") and "\n" not in line, line
        return line[len("error: "):]


@pytest.fixture(scope="session")
def cli():
    return Cli(cli_path())


@pytest.fixture(scope="session")
def root():
    return ROOT


def read_csv(text):
    """The CLI's CSV as (header, rows of text fields); no field of these tables is quoted."""
    lines = text.strip("\n").split("\n")
    return lines[0].split(","), [line.split(",") for line in lines[1:]]


def assert_columns_equal_csv(columns, text):
    """Every column of a Python result equals the CLI's CSV text, value for value: a
    float column's value reads back from the printed text to the same float (the CLI
    prints the shortest text that does), an empty field is NaN."""
    header, rows = read_csv(text)
    assert list(columns) == header
    for c, name in enumerate(header):
        values = columns[name]
        assert len(values) == len(rows), name
        for row, v in zip(rows, values):
            field = row[c]
            if values.dtype.kind == "f":
                if field == "":
                    assert v != v, (name, field, v)
                else:
                    assert float(field) == v, (name, field, v)
            elif values.dtype.kind == "b":
                assert field == ("true" if v else "false"), (name, field, v)
            elif values.dtype.kind == "i":
                assert int(field) == v, (name, field, v)
            else:
                assert field == v, (name, field, v)
