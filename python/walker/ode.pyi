"""Type stubs of walker.ode."""
import numpy as np
import numpy.typing as npt

__all__ = [
    "Trajectory",
    "solve_linear",
    "sundials_version",
]

sundials_version: str

class Trajectory:
    """Solution samples: y[j, :] is the state at t[j]."""

    @property
    def t(self) -> npt.NDArray[np.float64]: ...
    @property
    def y(self) -> npt.NDArray[np.float64]: ...
    @property
    def steps(self) -> int: ...
    @property
    def rhs_evals(self) -> int: ...
    @property
    def jac_evals(self) -> int: ...

def solve_linear(
    A: npt.ArrayLike,
    y0: npt.ArrayLike,
    times: npt.ArrayLike,
    *,
    rtol: float = ...,
    atol: float = ...,
    max_steps: int = ...,
) -> Trajectory: ...
