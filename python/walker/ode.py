"""Time-domain integration on SUNDIALS CVODE (C++ ``walker::ode``).

* :func:`solve` — y' = f(t, y) with Python callables (convenience; every evaluation calls
  Python, so it is slow: C++ models such as :func:`walker.hexapod.simulate` never do);
  BDF or Adams, analytic or difference-quotient Jacobian, output from CVODE's interpolant,
  events with stop/restart, breakpoints, statistics.
* :func:`solve_linear` — y' = A y entirely in C++ (BDF, exact Jacobian).

Results are laid out as :func:`scipy.integrate.solve_ivp`'s: ``y`` has shape ``(n, len(t))``
(``y[:, j]`` is the state at ``t[j]``), ``status`` is 0 (the last output time was reached) or
1 (an ``on_event`` returned ``'stop'``), with solve_ivp's ``message`` and ``success``
(always True: failures raise). :class:`Solution` adds ``t_events`` / ``y_events``, one 1-D
array of event times and one ``(len(t_events[i]), n)`` array of states per event function
(``None`` without ``events``; an event function that never fired has an empty entry), beside
the :class:`Event` objects of ``events``.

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
