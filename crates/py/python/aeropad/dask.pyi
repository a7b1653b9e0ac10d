"""Type stubs of `aeropad.dask`."""

from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np

from . import Params, Table, Width

Client = Any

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
    client: Union[None, str, Client] = None,
    chunks: Optional[int] = None,
) -> dict[str, Any]:
    """`aeropad.tolerance` on a Dask cluster: the same result."""

def map(
    params: Params,
    *,
    cells: int = 48,
    tol_um: float = 0.2,
    client: Union[None, str, Client] = None,
    chunks: Optional[int] = None,
) -> dict[str, np.ndarray]:
    """`aeropad.map` on a Dask cluster: the same result."""
