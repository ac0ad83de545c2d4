"""The compiled part of coated_contact (flat float64 columns of one length; see __init__.py)."""

from typing import Any, Dict, List, Optional, Tuple, Union

import numpy as np

MAX_THREADS: int
MAX_ONE_RUN: int

def query(
    name: str,
    arrays: Dict[str, Optional[np.ndarray]],
    method: Optional[str] = ...,
    approximation: Optional[str] = ...,
    threads: Optional[int] = ...,
    record: bool = ...,
) -> Tuple[Dict[str, Union[np.ndarray, List[str]]], float]: ...
def queries_spec() -> Dict[str, Dict[str, List[str]]]: ...
def solve(scene: Union[str, Dict[str, Any]], out_dir: str, stem: str) -> str: ...
def check_scene(scene: Union[str, Dict[str, Any]]) -> None: ...
def sweep_axes(sweep: Union[str, Dict[str, Any]]) -> Tuple[int, List[Tuple[str, list]]]: ...
def sweep(
    sweep: Union[str, Dict[str, Any]],
    designs: Optional[List[int]] = ...,
    threads: Optional[int] = ...,
    out_dir: str = ...,
    stem: str = ...,
) -> Dict[str, list]: ...
