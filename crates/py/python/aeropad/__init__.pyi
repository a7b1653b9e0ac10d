"""Type stubs of the `aeropad` package (the native module and its pure-Python parts)."""

from os import PathLike
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

Number = Union[float, int]
Width = Union[float, int, str]
Table = Union[Mapping[str, Sequence[float]], Any]

class Error(ValueError):
    """Any error of an Aeropad call: bad input or a model failure."""
    key: Optional[str]

class ParamError(Error):
    """A model parameter is invalid; `key` names it."""

class InputError(Error):
    """An argument of the call is invalid; `key` names it as the CLI's flag."""

class SolveError(Error):
    """Valid input the model found no result for."""

class Params:
    """A parameter set, by the key table's names in display units."""
    def __init__(self, **keys: Union[Number, str]) -> None: ...
    @staticmethod
    def preset(name: str, **keys: Union[Number, str]) -> "Params": ...
    @staticmethod
    def from_url(url: str) -> "Params": ...
    def to_url(self) -> str: ...
    def replace(self, **keys: Union[Number, str]) -> "Params": ...
    def to_dict(self) -> dict[str, Number]: ...
    def __getattr__(self, key: str) -> Number: ...
    def __eq__(self, other: object) -> bool: ...

class Study:
    """A tolerance study, checked as `aeropad tolerance` checks its flags."""
    def __init__(
        self,
        params: Params,
        tol: Optional[Mapping[str, Width]],
        *,
        samples: int = 2000,
        seed: int = 1,
        load_min: float,
        load_max: float,
        spec_um: float,
        dist: str = "uniform",
        sobol: bool = True,
        samples_csv: Optional[str] = None,
    ) -> None: ...
    @property
    def total(self) -> int: ...
    def evaluate(self, start: int, stop: int) -> npt.NDArray[np.float64]: ...
    def summarise(self, chunks: Sequence[npt.NDArray[np.float64]]) -> dict[str, Any]: ...
    def run(self) -> dict[str, Any]: ...

def keys() -> list[dict[str, Any]]:
    """The key table: key, symbol, label, unit, default, min, max, slider, step, integer, group."""

def curve(
    params: Params,
    *,
    n: Optional[int] = None,
    passive: bool = False,
    method: str = "fast",
    film: str = "lumped",
) -> dict[str, np.ndarray]:
    """The load–gap characteristic, keyed by the CLI's CSV columns."""

def point(params: Params, load: float) -> dict[str, Any]:
    """The equilibrium at one external load [N], as `aeropad point`."""

def design(
    params: Params,
    load_min: float,
    load_max: float,
    *,
    tol_um: float = 0.2,
    robust: bool = False,
    tol: Optional[Mapping[str, Width]] = None,
    spec_um: Optional[float] = None,
    samples: int = 400,
    seed: int = 1,
    dist: str = "uniform",
) -> dict[str, Any]:
    """The (k_m, x_n) minimising the gap spread over a load range, as `aeropad design`."""

def map(params: Params, *, cells: int = 48, tol_um: float = 0.2) -> dict[str, np.ndarray]:
    """The k_m × x_n design map, keyed by `aeropad map`'s CSV columns."""

def tolerance(
    params: Params,
    tol: Optional[Mapping[str, Width]] = None,
    *,
    samples: Union[int, Table] = 2000,
    seed: int = 1,
    load_min: float,
    load_max: float,
    spec_um: float,
    dist: str = "uniform",
    sobol: bool = True,
    keys: Optional[Sequence[str]] = None,
) -> dict[str, Any]:
    """A tolerance study on all cores, as `aeropad tolerance`, with per-sample arrays."""

def fit(
    params: Params,
    data: Union[str, PathLike[str], Table],
    keys: Union[str, Sequence[str]] = ("km", "xn", "xbp"),
    *,
    starts: int = 8,
    seed: int = 1,
) -> dict[str, Any]:
    """Fit parameters to rig measurements; the fit's JSON report."""
