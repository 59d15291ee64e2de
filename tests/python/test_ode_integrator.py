"""walker.ode.solve (CVODE with Python callables) against closed forms, SciPy on the same
problems, event chains with restarts, and its error contract."""
from __future__ import annotations

import threading

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

import walker
from walker import ode


def random_stable(rng: np.random.Generator, n: int) -> np.ndarray:
    X = rng.standard_normal((n, n))
    return X - X.T - (X @ X.T / n + 0.5 * np.eye(n))


@pytest.mark.parametrize("method", ["bdf", "adams"])
@pytest.mark.parametrize("with_jac", [True, False])
def test_solve_linear_system_matches_scipy_expm(method: str, with_jac: bool) -> None:
    rng = np.random.default_rng(3)
    A = random_stable(rng, 6)
    y0 = rng.standard_normal(6)
    t = np.linspace(0.0, 2.0, 21)
    sol = ode.solve(lambda _t, y: A @ y, t, y0, jac=(lambda _t, _y: A) if with_jac else None,
                    method=method, rtol=1e-10, atol=1e-12)
    exact = np.array([scipy.linalg.expm(A * s) @ y0 for s in t])
    assert sol.y.shape == (6, 21) and np.array_equal(sol.t, t)  # (n, len(t)) as solve_ivp
    assert np.max(np.abs(sol.y.T - exact)) < 1e-7 * max(1.0, np.max(np.abs(exact)))
    st = sol.stats
    assert st.steps > 0 and st.rhs_evals >= st.steps and st.last_order >= 1
    if with_jac and method == "bdf":
        assert st.jac_evals >= 1
    assert sol.t_final == 2.0 and np.array_equal(sol.y_final, sol.y[:, -1])
    assert sol.status == 0 and sol.t_events is None and sol.y_events is None


def test_robertson_matches_scipy_radau_reference() -> None:
    """Robertson's stiff kinetics: BDF at rtol 1e-6 against scipy's Radau at rtol 1e-11."""
    def f(_t, y):
        return [-0.04 * y[0] + 1e4 * y[1] * y[2],
                0.04 * y[0] - 1e4 * y[1] * y[2] - 3e7 * y[1] ** 2,
                3e7 * y[1] ** 2]

    def jac(_t, y):
        return [[-0.04, 1e4 * y[2], 1e4 * y[1]],
                [0.04, -1e4 * y[2] - 6e7 * y[1], -1e4 * y[1]],
                [0.0, 6e7 * y[1], 0.0]]

    t = np.array([0.4, 4.0, 40.0, 400.0])
    atol = np.array([1e-8, 1e-14, 1e-6])
    sol = ode.solve(f, t, [1.0, 0.0, 0.0], t0=0.0, jac=jac, rtol=1e-6, atol=atol)
    ref = scipy.integrate.solve_ivp(f, (0.0, 400.0), [1.0, 0.0, 0.0], method="Radau",
                                    t_eval=t, rtol=1e-11, atol=[1e-16, 1e-20, 1e-14], jac=jac)
    assert ref.success
    assert sol.y.shape == ref.y.shape
    err = np.abs(sol.y - ref.y)
    assert np.all(err <= 1e-4 * np.abs(ref.y) + 10 * atol[:, None])
    assert np.allclose(sol.y.sum(axis=0), 1.0, atol=1e-6)  # mass (invariant)
    assert sol.stats.steps < 500


def test_bouncing_ball_event_times_match_closed_form_without_double_firing() -> None:
    g, e, h0 = 9.81, 0.7, 2.0
    impacts = []

    def on_event(ev):
        impacts.append(ev.t)
        return ("restart", [0.0, -e * ev.y[1]])

    sol = ode.solve(lambda _t, y: [y[1], -g], [0.0, 3.0], [h0, 0.0],
                    jac=lambda _t, _y: [[0.0, 1.0], [0.0, 0.0]], rtol=1e-11, atol=1e-13,
                    events=lambda _t, y: [y[0]], n_events=1, directions=[-1], on_event=on_event)
    v1 = np.sqrt(2 * g * h0)
    expect = [v1 / g]
    k = 1
    while expect[-1] + 2 * e**k * v1 / g < 3.0:  # Zeno point: 3.62 s
        expect.append(expect[-1] + 2 * e**k * v1 / g)
        k += 1
    assert len(sol.events) == len(expect) == len(impacts)
    np.testing.assert_allclose([ev.t for ev in sol.events], expect, rtol=1e-8)
    assert all(ev.functions == [0] and ev.directions == [-1] for ev in sol.events)
    assert sol.stats.restarts == len(expect) and not sol.stopped_by_event


def test_stop_event_truncates_output_and_double_crossing_needs_the_monitor() -> None:
    sol = ode.solve(lambda _t, y: [y[1], -9.81], np.linspace(0, 1, 11), [1.0, 0.0],
                    events=lambda _t, y: [y[0]], n_events=1, on_event=lambda _ev: "stop")
    t1 = np.sqrt(2 / 9.81)
    assert sol.stopped_by_event and sol.t_final == pytest.approx(t1, rel=1e-7)
    assert sol.t.shape == (5,) and sol.y.shape == (2, 5) and sol.status == 1
    np.testing.assert_allclose(sol.t_events[0], [t1], rtol=1e-7)
    # g = (t-1)^2 - 1e-4 has two roots inside one long step of y' = 0
    g = lambda t, _y: [(t - 1.0) ** 2 - 1e-4]  # noqa: E731
    blind = ode.solve(lambda _t, _y: [0.0], [0.0, 3.0], [0.0], events=g, n_events=1)
    assert blind.events == []
    seen = ode.solve(lambda _t, _y: [0.0], [0.0, 3.0], [0.0], events=g, n_events=1,
                     event_samples=300)
    assert [round(ev.t, 10) for ev in seen.events] == [0.99, 1.01]
    assert seen.events[0].by_monitor and seen.event_min_abs.shape == (1,)


def test_breakpoint_step_force_matches_closed_form() -> None:
    t = np.linspace(0.0, 3.0, 7)
    sol = ode.solve(lambda s, y: [-y[0] + (1.0 if s >= 1.0 else 0.0)], t, [0.0],
                    breakpoints=[1.0])
    exact = np.where(t >= 1.0, 1.0 - np.exp(-(t - 1.0)), 0.0)
    np.testing.assert_allclose(sol.y[0], exact, atol=1e-7)
    assert sol.stats.restarts == 1


def test_errors_raise_the_documented_exceptions() -> None:
    def nan_after_half(t, y):
        return [-y[0], np.nan if t > 0.5 else -y[1]]

    with pytest.raises(walker.NumericalError, match="right-hand side is not finite"):
        ode.solve(nan_after_half, [0.0, 1.0], [1.0, 1.0])
    with pytest.raises(walker.SolverError) as info:
        ode.solve(lambda _t, y: [y[1], -100 * y[0]], [0.0, 10.0], [1.0, 0.0], max_steps=5)
    assert info.value.flag_name == "CV_TOO_MUCH_WORK"
    with pytest.raises(walker.SolverError) as info:
        ode.solve(lambda _t, y: [y[1], -100 * y[0]], [0.0, 1.0], [1.0, 0.0], rtol=1e-30,
                  atol=1e-300)
    assert info.value.flag_name == "CV_TOO_MUCH_ACC"

    class ModelLeftDomain(Exception):
        pass

    def raising(t, y):
        if t > 0.1:
            raise ModelLeftDomain("boom")
        return [1.0]

    with pytest.raises(ModelLeftDomain, match="boom"):
        ode.solve(raising, [0.0, 1.0], [0.0])
    with pytest.raises(walker.DimensionError, match=r"solve: argument 'f'.*returned 3 values"):
        ode.solve(lambda _t, _y: [0.0, 0.0, 0.0], [0.0, 1.0], [0.0, 0.0])
    with pytest.raises(walker.InvalidArgumentError, match="'method'"):
        ode.solve(lambda _t, y: -y, [0.0, 1.0], [1.0], method="rk4")
    with pytest.raises(walker.InvalidArgumentError, match="'rtol'"):
        ode.solve(lambda _t, y: -y, [0.0, 1.0], [1.0], rtol=-1.0)
    with pytest.raises(walker.InvalidArgumentError, match="'times'.*non-decreasing"):
        ode.solve(lambda _t, y: -y, [1.0, 0.5], [1.0])
    with pytest.raises(walker.InvalidArgumentError, match="'y0'"):
        ode.solve(lambda _t, y: -y, [0.0, 1.0], [np.inf])
    with pytest.raises(walker.InvalidArgumentError, match="'f'.*callable"):
        ode.solve(3.0, [0.0, 1.0], [1.0])  # type: ignore[arg-type]
    with pytest.raises(walker.InvalidArgumentError, match="'n_events'"):
        ode.solve(lambda _t, y: -y, [0.0, 1.0], [1.0], events=lambda _t, y: [y[0]])
    with pytest.raises(walker.InvalidArgumentError, match="'on_event'"):
        ode.solve(lambda _t, y: [1.0], [0.0, 2.0], [0.0], events=lambda _t, y: [y[0] - 1],
                  n_events=1, on_event=lambda _ev: 42)
    with pytest.raises(walker.DimensionError, match="'atol'"):
        ode.solve(lambda _t, y: -y, [0.0, 1.0], [1.0, 1.0], atol=[1e-8, 1e-8, 1e-8])


def test_solves_from_several_python_threads_agree_with_serial() -> None:
    A = random_stable(np.random.default_rng(5), 4)
    t = np.linspace(0.0, 3.0, 31)
    serial = ode.solve(lambda _t, y: A @ y, t, np.ones(4), rtol=1e-9).y
    out: list[np.ndarray] = [None] * 4  # type: ignore[list-item]

    def work(i: int) -> None:
        out[i] = ode.solve(lambda _t, y: A @ y, t, np.ones(4), rtol=1e-9).y

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for y in out:
        np.testing.assert_array_equal(y, serial)
