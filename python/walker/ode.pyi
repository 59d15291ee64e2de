"""Type stubs of walker.ode."""
from typing import Callable, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__all__ = [
    "Event",
    "Solution",
    "Statistics",
    "Trajectory",
    "solve",
    "solve_linear",
    "sundials_version",
]

sundials_version: str

class Trajectory:
    """The result of solve_linear, laid out as scipy.integrate.solve_ivp's: y[:, j] is the
    state at t[j], y has shape (n, len(t))."""

    @property
    def t(self) -> npt.NDArray[np.float64]: ...
    @property
    def y(self) -> npt.NDArray[np.float64]: ...
    @property
    def status(self) -> int: ...
    @property
    def message(self) -> str: ...
    @property
    def success(self) -> bool: ...
    @property
    def steps(self) -> int: ...
    @property
    def rhs_evals(self) -> int: ...
    @property
    def jac_evals(self) -> int: ...

class Statistics:
    """CVODE's counters of one solve (over restarts)."""

    @property
    def steps(self) -> int: ...
    @property
    def rhs_evals(self) -> int: ...
    @property
    def jac_evals(self) -> int: ...
    @property
    def linear_setups(self) -> int: ...
    @property
    def error_test_failures(self) -> int: ...
    @property
    def nonlinear_iterations(self) -> int: ...
    @property
    def nonlinear_failures(self) -> int: ...
    @property
    def root_evals(self) -> int: ...
    @property
    def restarts(self) -> int: ...
    @property
    def last_order(self) -> int: ...
    @property
    def last_step(self) -> float: ...

class Event:
    """One located event."""

    @property
    def t(self) -> float: ...
    @property
    def y(self) -> npt.NDArray[np.float64]: ...
    @property
    def functions(self) -> list[int]: ...
    @property
    def directions(self) -> list[int]: ...
    @property
    def by_monitor(self) -> bool: ...

class Solution:
    """The result of solve, laid out as scipy.integrate.solve_ivp's: y[:, j] is the state at
    t[j] (the output times reached), y has shape (n, len(t)); status 0 (end reached) or 1
    (a 'stop' event); t_events / y_events one entry per event function (None without events)."""

    @property
    def t(self) -> npt.NDArray[np.float64]: ...
    @property
    def y(self) -> npt.NDArray[np.float64]: ...
    @property
    def status(self) -> int: ...
    @property
    def message(self) -> str: ...
    @property
    def success(self) -> bool: ...
    @property
    def t_events(self) -> Optional[list[npt.NDArray[np.float64]]]: ...
    @property
    def y_events(self) -> Optional[list[npt.NDArray[np.float64]]]: ...
    @property
    def num_event_functions(self) -> int: ...
    @property
    def events(self) -> list[Event]: ...
    @property
    def stopped_by_event(self) -> bool: ...
    @property
    def t_final(self) -> float: ...
    @property
    def y_final(self) -> npt.NDArray[np.float64]: ...
    @property
    def event_min_abs(self) -> npt.NDArray[np.float64]: ...
    @property
    def event_min_time(self) -> npt.NDArray[np.float64]: ...
    @property
    def stats(self) -> Statistics: ...

_Vec = Callable[[float, npt.NDArray[np.float64]], npt.ArrayLike]
_Action = Union[None, str, Tuple[str, npt.ArrayLike]]

def solve(
    f: _Vec,
    times: npt.ArrayLike,
    y0: npt.ArrayLike,
    *,
    t0: Optional[float] = ...,
    jac: Optional[_Vec] = ...,
    method: str = ...,
    rtol: float = ...,
    atol: Union[float, npt.ArrayLike] = ...,
    max_step: float = ...,
    initial_step: float = ...,
    max_order: int = ...,
    max_steps: int = ...,
    events: Optional[_Vec] = ...,
    n_events: int = ...,
    directions: Optional[Sequence[int]] = ...,
    on_event: Optional[Callable[[Event], _Action]] = ...,
    event_samples: int = ...,
    breakpoints: Optional[npt.ArrayLike] = ...,
    stability_limit_detection: bool = ...,
) -> Solution: ...

def solve_linear(
    A: npt.ArrayLike,
    y0: npt.ArrayLike,
    times: npt.ArrayLike,
    *,
    rtol: float = ...,
    atol: float = ...,
    max_steps: int = ...,
) -> Trajectory: ...
