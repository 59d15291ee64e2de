"""Type stubs of walker.locus."""
from typing import Any, Dict, List, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

from .hexapod import SmallMotionModel

__all__ = ["AffineQep", "RootLocus", "gain_family", "root_locus", "imaginary_axis_crossings",
           "stable_intervals", "branch_power_fits"]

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

_Family = Union[AffineQep, SmallMotionModel]

def gain_family(model: SmallMotionModel) -> AffineQep: ...
def root_locus(family: _Family, ps: npt.ArrayLike, *, tol: float = ..., threads: int = ...,
               vector_weight: float = ..., method: str = ..., vectors: bool = ...,
               max_points: int = ...) -> RootLocus: ...
def imaginary_axis_crossings(family: _Family, pmin: float, pmax: float, *, threads: int = ...,
                             crossing_rtol: float = ..., grid: int = ...,
                             sweep_tol: float = ...) -> List[Dict[str, Any]]: ...
def stable_intervals(family: _Family, pmin: float, pmax: float, *,
                     threads: int = ...) -> List[Tuple[float, float, bool, bool]]: ...
def branch_power_fits(locus: RootLocus, p_from: float) -> List[Tuple[float, float, float]]: ...
