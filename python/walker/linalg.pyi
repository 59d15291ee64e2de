"""Type stubs of walker.linalg."""
from typing import Literal

import numpy as np
import numpy.typing as npt

_FloatArray = npt.NDArray[np.float64]
_ComplexArray = npt.NDArray[np.complex128]

__all__ = [
    "QepResult",
    "QuadraticEigenSolver",
    "quadratic_eigen",
]

class QepResult:
    """Eigenvalues (and optionally eigenvectors) of z^2 M + z D + K."""

    @property
    def values(self) -> _ComplexArray: ...
    @property
    def right(self) -> _ComplexArray: ...
    @property
    def left(self) -> _ComplexArray: ...
    @property
    def backward_error(self) -> _FloatArray: ...
    @property
    def condition(self) -> _FloatArray: ...
    @property
    def method(self) -> Literal["companion", "qz"]: ...
    @property
    def mass_rcond(self) -> float: ...
    def __len__(self) -> int: ...

def quadratic_eigen(
    M: npt.ArrayLike,
    D: npt.ArrayLike,
    K: npt.ArrayLike,
    *,
    eigenvectors: bool = ...,
    left_eigenvectors: bool = ...,
    method: Literal["auto", "companion", "qz"] = ...,
    scale: bool = ...,
    balance: bool = ...,
    condition_numbers: bool = ...,
) -> QepResult: ...

class QuadraticEigenSolver:
    """Reusable QEP workspace for sweeps (calls on one object are serialised)."""

    def __init__(self, n: int = ...) -> None: ...
    def set_mass_damping(self, M: npt.ArrayLike, D: npt.ArrayLike) -> None: ...
    def compute_stiffness(
        self, K: npt.ArrayLike, *, eigenvectors: bool = ..., left_eigenvectors: bool = ...,
        method: Literal["auto", "companion", "qz"] = ..., scale: bool = ...
    ) -> QepResult: ...
    def compute_affine(
        self, K0: npt.ArrayLike, K1: npt.ArrayLike, k: float, *, eigenvectors: bool = ...,
        left_eigenvectors: bool = ..., method: Literal["auto", "companion", "qz"] = ...,
        scale: bool = ...
    ) -> QepResult: ...
    def compute(
        self, M: npt.ArrayLike, D: npt.ArrayLike, K: npt.ArrayLike, *, eigenvectors: bool = ...,
        left_eigenvectors: bool = ..., method: Literal["auto", "companion", "qz"] = ...,
        scale: bool = ...
    ) -> QepResult: ...
    @property
    def size(self) -> int: ...
    @property
    def mass_rcond(self) -> float: ...
