"""walker.ode.solve_linear (the lead's CVODE binding) against closed forms and its error contract."""
from __future__ import annotations

import numpy as np
import pytest

import walker
from walker import ode


def test_solve_linear_damped_oscillator_matches_closed_form() -> None:
    """x'' + 2 zeta w x' + w^2 x = 0, x(0) = 1, x'(0) = 0 (underdamped): closed form
    x = exp(-zeta w t) (cos wd t + zeta w / wd sin wd t), x' its derivative."""
    w, zeta = 3.0, 0.1
    A = np.array([[0.0, 1.0], [-w * w, -2 * zeta * w]])
    t = np.linspace(0.0, 4.0, 41)
    traj = ode.solve_linear(A, [1.0, 0.0], t, rtol=1e-10, atol=1e-12)
    wd = w * np.sqrt(1 - zeta**2)
    x = np.exp(-zeta * w * t) * (np.cos(wd * t) + zeta * w / wd * np.sin(wd * t))
    v = -np.exp(-zeta * w * t) * (w**2 / wd) * np.sin(wd * t)
    assert traj.y.shape == (2, 41) and np.array_equal(traj.t, t)  # (n, len(t)) as solve_ivp
    assert np.max(np.abs(traj.y[0] - x)) < 1e-7
    assert np.max(np.abs(traj.y[1] - v)) < 1e-6
    assert traj.status == 0 and traj.success and "end of the integration interval" in traj.message
    assert traj.steps > 10 and traj.jac_evals >= 1 and traj.rhs_evals > traj.steps
    assert "Trajectory" in repr(traj)


def test_solve_linear_stiff_decay_matches_exp() -> None:
    A = np.diag([-1.0, -50.0])
    traj = ode.solve_linear(A, [1.0, 1.0], [0.0, 2.0])
    assert abs(traj.y[0, 1] - np.exp(-2.0)) <= 1e-6 * np.exp(-2.0)
    assert abs(traj.y[1, 1]) < 1e-8


@pytest.mark.parametrize("args,kwargs,exc,msg", [
    ((np.ones((2, 3)), [1.0, 0.0], [0.0, 1.0]), {}, walker.DimensionError, r"'A'"),
    ((np.eye(2), [1.0, 0.0, 0.0], [0.0, 1.0]), {}, walker.DimensionError, r"'y0'"),
    ((np.eye(2), [np.nan, 0.0], [0.0, 1.0]), {}, walker.InvalidArgumentError, r"'y0'.*not finite"),
    ((np.eye(2), [1.0, 0.0], [0.0, 2.0, 1.0]), {}, walker.InvalidArgumentError,
     r"'times'.*strictly increasing"),
    ((np.eye(2), [1.0, 0.0], [0.0, 1.0]), {"rtol": -1.0}, walker.InvalidArgumentError, r"'rtol'"),
    ((np.eye(2), [1.0, 0.0], [0.0, 1.0]), {"max_steps": 0}, walker.InvalidArgumentError,
     r"'max_steps'"),
], ids=["A_not_square", "y0_size", "y0_nan", "times_not_increasing", "rtol_negative",
        "max_steps_zero"])
def test_solve_linear_bad_input_raises_invalid_argument(args, kwargs, exc, msg) -> None:
    with pytest.raises(exc, match=msg) as info:
        ode.solve_linear(*args, **kwargs)
    assert isinstance(info.value, ValueError)


def test_solve_linear_max_steps_5_raises_solver_error_cv_too_much_work() -> None:
    A = np.array([[0.0, 1.0], [-1e4, 0.0]])  # fast oscillation: 5 steps cannot reach t = 10
    with pytest.raises(walker.SolverError) as info:
        ode.solve_linear(A, [1.0, 0.0], [0.0, 10.0], max_steps=5)
    assert info.value.flag_name == "CV_TOO_MUCH_WORK"
    assert info.value.flag == -1  # CVODE's CV_TOO_MUCH_WORK
    assert isinstance(info.value, walker.NumericalError) and isinstance(info.value, RuntimeError)
