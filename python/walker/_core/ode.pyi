"""
Time-domain integration on SUNDIALS CVODE
"""
from __future__ import annotations
import numpy
import numpy.typing
import typing
__all__: list[str] = ['Event', 'Solution', 'Statistics', 'Trajectory', 'solve', 'solve_linear', 'sundials_version']
class Trajectory:
    """
    The result of solve_linear, laid out as scipy.integrate.solve_ivp's:
    y[:, j] is the state at t[j].
    """
    def __repr__(self) -> str:
        ...
    @property
    def jac_evals(self) -> int:
        """
        Jacobian evaluations.
        """
    @property
    def message(self) -> str:
        """
        solve_ivp's sentence for status 0.
        """
    @property
    def rhs_evals(self) -> int:
        """
        Right-hand side evaluations.
        """
    @property
    def status(self) -> int:
        """
        0: the last output time was reached (solve_ivp's code; failures raise).
        """
    @property
    def steps(self) -> int:
        """
        CVODE steps taken.
        """
    @property
    def success(self) -> bool:
        """
        Always True: a failed solve raises SolverError instead.
        """
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The output times (the `times` argument).
        """
    @property
    def y(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        States, (n, len(t)) as solve_ivp: y[:, j] = y(t[j]).
        """
class Statistics:
    """
    CVODE's counters of one solve (over restarts).
    """
    def __repr__(self) -> str:
        ...
    @property
    def error_test_failures(self) -> int:
        """
        Local error test failures.
        """
    @property
    def jac_evals(self) -> int:
        """
        Jacobian evaluations.
        """
    @property
    def last_order(self) -> int:
        """
        Method order of the last step.
        """
    @property
    def last_step(self) -> float:
        """
        Size of the last step (time units of t).
        """
    @property
    def linear_setups(self) -> int:
        """
        Linear solver setups (Newton matrix factorisations).
        """
    @property
    def nonlinear_failures(self) -> int:
        """
        Nonlinear solver convergence failures.
        """
    @property
    def nonlinear_iterations(self) -> int:
        """
        Nonlinear (Newton) iterations.
        """
    @property
    def restarts(self) -> int:
        """
        CVodeReInit calls (events with 'restart', breakpoints).
        """
    @property
    def rhs_evals(self) -> int:
        """
        right-hand side evaluations (not those of difference-quotient Jacobians)
        """
    @property
    def root_evals(self) -> int:
        """
        Event-function evaluations by CVODE.
        """
    @property
    def steps(self) -> int:
        """
        Internal steps taken.
        """
class Event:
    """
    One located event.
    """
    def __repr__(self) -> str:
        ...
    @property
    def by_monitor(self) -> bool:
        """
        found by the interior-sample monitor (event_samples > 0), not by CVODE
        """
    @property
    def directions(self) -> list[int]:
        """
        +1: increasing through zero, -1: decreasing (one per function)
        """
    @property
    def functions(self) -> list[int]:
        """
        indices of the event functions with a root at t
        """
    @property
    def t(self) -> float:
        """
        Time of the event.
        """
    @property
    def y(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        State at t (before any on_event change).
        """
class Solution:
    """
    The result of solve, laid out as scipy.integrate.solve_ivp's: y[:, j] is
    the state at t[j] (the output times reached); t_events / y_events per
    event function; status, message, success.
    """
    def __repr__(self) -> str:
        ...
    @property
    def event_min_abs(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        smallest |g_i| seen by the monitor (event_samples > 0), else empty
        """
    @property
    def event_min_time(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Where event_min_abs was seen (else empty).
        """
    @property
    def events(self) -> list[Event]:
        """
        The located events (Event objects), in time order.
        """
    @property
    def message(self) -> str:
        """
        solve_ivp's sentence for the status.
        """
    @property
    def num_event_functions(self) -> int:
        """
        n_events of the solve (0 without events): len(t_events).
        """
    @property
    def stats(self) -> Statistics:
        """
        CVODE counters (Statistics) of the whole solve.
        """
    @property
    def status(self) -> int:
        """
        solve_ivp's codes: 0 the last output time was reached, 1 a termination event
        (on_event returned 'stop') ended the run; failures raise SolverError instead of -1.
        """
    @property
    def stopped_by_event(self) -> bool:
        """
        True when on_event returned 'stop'.
        """
    @property
    def success(self) -> bool:
        """
        Always True (status >= 0): a failed solve raises SolverError instead.
        """
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The output times reached (a prefix of `times` if stopped).
        """
    @property
    def t_events(self) -> typing.Any:
        """
        One 1-D array per event function (index i of the `events` values), the times of its
        located events in time order, the stopping one included; None without `events`.
        """
    @property
    def t_final(self) -> float:
        """
        Where the integration ended.
        """
    @property
    def y(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        States, (n, len(t)) as solve_ivp: y[:, j] = y(t[j]).
        """
    @property
    def y_events(self) -> typing.Any:
        """
        One (len(t_events[i]), n) array per event function: the states at those times
        (before any on_event change); None without `events`.
        """
    @property
    def y_final(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        State at t_final.
        """
def solve(f: typing.Any, times: typing.Any, y0: typing.Any, *, t0: typing.Any = None, jac: typing.Any = None, method: str = 'bdf', rtol: typing.SupportsFloat | typing.SupportsIndex = 1e-08, atol: typing.Any = 1e-10, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.0, initial_step: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_order: typing.SupportsInt | typing.SupportsIndex = 0, max_steps: typing.SupportsInt | typing.SupportsIndex = 100000, events: typing.Any = None, n_events: typing.SupportsInt | typing.SupportsIndex = 0, directions: typing.Any = None, on_event: typing.Any = None, event_samples: typing.SupportsInt | typing.SupportsIndex = 0, breakpoints: typing.Any = None, stability_limit_detection: bool = False) -> Solution:
    """
    Integrate y' = f(t, y) with CVODE and return the states at `times` (CVODE's
    interpolant) as a Solution laid out as scipy.integrate.solve_ivp's result (y is
    (n, len(t)); status, message, t_events, y_events). SLOW: f, jac and events are Python callables called once per
    evaluation; models defined in C++ (walker.hexapod.simulate) do not call Python.
    
    times: increasing output times; y0: initial state (length n) at t0 (None: times[0]);
    rtol / atol: relative / absolute tolerances; max_step, initial_step (0: CVODE's
    choice) in time units; max_order: the largest method order (0: CVODE's default,
    5 for BDF, 12 for Adams).
    f(t, y) -> dy/dt; jac(t, y) -> n x n (None: CVODE's difference quotients);
    method 'bdf' (stiff) or 'adams'; atol scalar or per component; max_steps: steps of
    the whole solve. events(t, y) -> n_events values, roots located by CVODE, directions
    (+1 rising, -1 falling, 0 both); on_event(event) returns None / 'continue', 'stop',
    'restart' or ('restart', new_y). event_samples > 0 samples the event functions inside
    every step to catch double crossings and grazes (Solution.event_min_abs).
    breakpoints: discontinuities of f; the integration stops and restarts there.
    stability_limit_detection: CVODE's BDF order reduction for lightly damped modes.
    """
def solve_linear(A: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], y0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], times: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], *, rtol: typing.SupportsFloat | typing.SupportsIndex = 1e-08, atol: typing.SupportsFloat | typing.SupportsIndex = 1e-10, max_steps: typing.SupportsInt | typing.SupportsIndex = 100000) -> Trajectory:
    """
    Integrate y' = A y from y(times[0]) = y0 with CVODE (BDF, exact Jacobian) and return
    the states at every entry of the strictly increasing `times` as a Trajectory
    (y is (n, len(times)), as scipy.integrate.solve_ivp).
    
    A: n x n constant matrix; y0: initial state (length n); rtol, atol: CVODE's relative
    and absolute tolerances; max_steps: steps allowed for the whole solve (SolverError
    beyond). Releases the GIL.
    """
sundials_version: str
