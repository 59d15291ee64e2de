"""Time-domain integration on SUNDIALS CVODE (C++ ``walker::ode``)."""
from ._core.ode import Trajectory, solve_linear, sundials_version  # noqa: F401

__all__ = ["Trajectory", "solve_linear", "sundials_version"]
