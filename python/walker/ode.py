"""Time-domain integration on SUNDIALS CVODE (C++ ``walker::ode``).

* :func:`solve` — y' = f(t, y) with Python callables (convenience; every evaluation calls
  Python, so it is slow: C++ models such as :func:`walker.hexapod.simulate` never do);
  BDF or Adams, analytic or difference-quotient Jacobian, output from CVODE's interpolant,
  events with stop/restart, breakpoints, statistics.
* :func:`solve_linear` — y' = A y entirely in C++ (BDF, exact Jacobian).

Tolerances: ``rtol`` and ``atol`` must be positive and finite (``atol=0`` too raises
:class:`walker.InvalidArgumentError` naming the option). A positive ``rtol`` below machine
epsilon is accepted (the test ``rtol |y| + atol`` is then in effect absolute); tolerances
beyond what double precision can deliver (``rtol=1e-300, atol=1e-300``) raise
:class:`walker.SolverError` ``CV_TOO_MUCH_ACC`` at once, naming ``rtol`` and ``atol``.
"""
from ._core.ode import (  # noqa: F401
    Event,
    Solution,
    Statistics,
    Trajectory,
    solve,
    solve_linear,
    sundials_version,
)

__all__ = ["Event", "Solution", "Statistics", "Trajectory", "solve", "solve_linear",
           "sundials_version"]
