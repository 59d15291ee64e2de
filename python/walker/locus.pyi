"""Type stubs of walker.locus."""
from concurrent.futures import Executor
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from .hexapod import SmallMotionModel

__all__ = ["AffineQep", "RootLocus", "gain_family", "root_locus", "root_locus_batch",
           "imaginary_axis_crossings", "imaginary_axis_crossings_batch", "stable_intervals",
           "branch_power_fits", "crossings_over", "loci_over", "StanceBoundaries",
           "stance_boundaries"]

class AffineQep:
    def __init__(self, M0: npt.ArrayLike, D0: npt.ArrayLike, K0: npt.ArrayLike, *,
                 M1: Optional[npt.ArrayLike] = ..., D1: Optional[npt.ArrayLike] = ...,
                 K1: Optional[npt.ArrayLike] = ...) -> None: ...
    M0: npt.NDArray[np.float64]
    M1: npt.NDArray[np.float64]
    D0: npt.NDArray[np.float64]
    D1: npt.NDArray[np.float64]
    K0: npt.NDArray[np.float64]
    K1: npt.NDArray[np.float64]

class RootLocus:
    p: npt.NDArray[np.float64]
    roots: npt.NDArray[np.complex128]
    slope: npt.NDArray[np.complex128]
    predictor_error: npt.NDArray[np.float64]
    max_predictor_error: npt.NDArray[np.float64]
    forced_steps: int
    rejected_steps: int
    internal_steps: int

_Family = Union[AffineQep, SmallMotionModel]

def gain_family(model: SmallMotionModel) -> AffineQep: ...
def root_locus(family: _Family, ps: npt.ArrayLike, *, tol: float = ..., threads: int = ...,
               vector_weight: float = ..., method: str = ..., vectors: bool = ...,
               max_points: int = ...) -> RootLocus: ...
def imaginary_axis_crossings(family: _Family, pmin: float, pmax: float, *, threads: int = ...,
                             crossing_rtol: float = ..., grid: int = ...,
                             sweep_tol: float = ...,
                             locus: Optional[RootLocus] = ...) -> List[Dict[str, Any]]: ...
def stable_intervals(family: _Family, pmin: float, pmax: float, *,
                     threads: int = ...,
                     crossings: Optional[Sequence[Dict[str, Any]]] = ...) -> List[Tuple[float, float, bool, bool]]: ...
def branch_power_fits(locus: RootLocus, p_from: float) -> List[Tuple[float, float, float]]: ...

def root_locus_batch(families: List[_Family], ps: npt.ArrayLike, *, tol: float = ...,
                     threads: int = ..., vectors: bool = ...) -> List[RootLocus]: ...
def imaginary_axis_crossings_batch(families: List[_Family], pmin: float, pmax: float, *,
                                   threads: int = ..., crossing_rtol: float = ...,
                                   sweep_tol: float = ...) -> List[List[Dict[str, Any]]]: ...


def crossings_over(families: List[_Family], pmin: float, pmax: float, *,
                   executor: Optional[Executor] = ..., threads: int = ...,
                   progress: Optional[Callable[[int, int], None]] = ..., **kw: Any) -> List[List[Dict[str, Any]]]: ...
def loci_over(families: List[_Family], ps: npt.ArrayLike, *, executor: Optional[Executor] = ...,
              threads: int = ..., progress: Optional[Callable[[int, int], None]] = ...,
              **kw: Any) -> List[RootLocus]: ...

class StanceBoundaries:
    reaches: npt.NDArray[np.float64]
    depths: npt.NDArray[np.float64]
    kmin: float
    kmax: float
    k_ref: float
    crossings: List[List[Optional[List[Dict[str, Any]]]]]
    workspace: npt.NDArray[np.bool_]
    n_crossings: npt.NDArray[np.int64]
    stable_at_ref: npt.NDArray[np.bool_]
    lower_boundary: npt.NDArray[np.float64]
    upper_boundary: npt.NDArray[np.float64]

def stance_boundaries(machine: Any, reaches: npt.ArrayLike, depths: npt.ArrayLike, kmin: float,
                      kmax: float, *, k_ref: float = ..., stance_legs: Optional[List[int]] = ...,
                      executor: Optional[Executor] = ..., threads: int = ...,
                      progress: Optional[Callable[[int, int], None]] = ..., **kw: Any) -> StanceBoundaries: ...
