"""Type stubs of coated_contact (see the module docstring for units and semantics)."""

import os
from typing import Any, Dict, Iterable, List, Literal, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from ._errors import InvalidInputError as InvalidInputError
from ._errors import NotConvergedError as NotConvergedError
from ._errors import TooLargeError as TooLargeError
from .bodies import Body as Body
from .bodies import Coating as Coating
from .bodies import Elastic as Elastic
from .bodies import Pair as Pair

__version__: str
MAX_DESIGNS: int

ArrayLike = npt.ArrayLike
OnError = Literal["raise", "record"]
PathLike = Union[str, os.PathLike[str]]
Scene = Union[str, os.PathLike[str], Mapping[str, Any]]

def queries() -> Dict[str, Dict[str, List[str]]]: ...
def query(
    name: str,
    *,
    threads: Optional[int] = ...,
    on_error: OnError = ...,
    method: Optional[Literal["nystrom", "galerkin"]] = ...,
    approximation: Optional[Literal["soft", "stiff"]] = ...,
    **params: Optional[ArrayLike],
) -> Dict[str, np.ndarray]: ...
def normal(
    mu_ratio: ArrayLike,
    nu1: ArrayLike,
    nu0: Optional[ArrayLike],
    a_over_h: ArrayLike,
    tolerance: ArrayLike = ...,
    method: Literal["nystrom", "galerkin"] = ...,
    *,
    threads: Optional[int] = ...,
    on_error: OnError = ...,
) -> Dict[str, np.ndarray]:
    """keys: c1, c2, c3, error_estimate, peak_location (float64), nodes (int64), method, route (str)."""

def tangential(
    mu_ratio: ArrayLike,
    nu1: ArrayLike,
    nu0: Optional[ArrayLike],
    a_over_h: ArrayLike,
    tolerance: ArrayLike = ...,
    method: Literal["nystrom", "galerkin"] = ...,
    *,
    threads: Optional[int] = ...,
    on_error: OnError = ...,
) -> Dict[str, np.ndarray]:
    """keys: compliance, error_estimate (float64), nodes (int64), route (str)."""

def slip(
    mu_ratio: ArrayLike,
    nu1: ArrayLike,
    nu0: Optional[ArrayLike],
    a_over_h: ArrayLike,
    stick_ratio: ArrayLike,
    approximation: Literal["soft", "stiff"] = ...,
    tolerance: ArrayLike = ...,
    *,
    threads: Optional[int] = ...,
    on_error: OnError = ...,
) -> Dict[str, np.ndarray]:
    """keys: stick_ratio, stick_aspect (1 for the approximations), approximation (str),
    px_over_f_pz, delta_mu1_a_over_px, center_symmetric_shear, delta_over_f, error_estimate
    (float64), nodes (int64), route (str)."""

def fretting(
    mu_ratio: ArrayLike,
    nu1: ArrayLike,
    nu0: Optional[ArrayLike],
    a_over_h: ArrayLike,
    cycle_amplitude: ArrayLike,
    approximation: Literal["soft", "stiff"] = ...,
    tolerance: ArrayLike = ...,
    *,
    threads: Optional[int] = ...,
    on_error: OnError = ...,
) -> Dict[str, np.ndarray]:
    """keys: cycle_amplitude, approximation (str), energy_per_cycle, displacement_amplitude,
    reversal_stiffness, secant_stiffness, stick_ratio, error_estimate."""

def solve(scene: Scene, out_dir: Optional[PathLike] = ...) -> Dict[str, Any]:
    """the dict of `solve --json` (SI units)."""

def check_scene(scene: Scene) -> None: ...
def sweep_axes(sweep: Scene) -> Tuple[int, List[Tuple[str, list]]]: ...
def sweep(
    sweep: Scene,
    designs: Optional[Iterable[int]] = ...,
    *,
    threads: Optional[int] = ...,
    out_dir: Optional[PathLike] = ...,
) -> Dict[str, list]:
    """the table of `coated-contact sweep` as a dict of columns."""

def concat_tables(tables: Iterable[Mapping[str, Sequence[Any]]]) -> Dict[str, list]: ...
def read_sweep_csv(path_or_text: PathLike) -> Dict[str, list]: ...
def write_sweep_csv(table: Mapping[str, Sequence[Any]], path: PathLike) -> None:
    """the CSV of `coated-contact sweep`, byte for byte, written whole then renamed."""
def _query_timed(
    name: str,
    *,
    threads: Optional[int] = ...,
    on_error: OnError = ...,
    method: Optional[str] = ...,
    approximation: Optional[str] = ...,
    **params: Optional[ArrayLike],
) -> Tuple[Dict[str, np.ndarray], float]: ...
