"""walker.ode results laid out as scipy.integrate.solve_ivp's: the same problems, the same
``t_eval`` output times and event functions solved by both, compared field by field (shapes,
values to the tolerances, ``status``, ``message``, ``t_events``, ``y_events``), and the event
times also against their closed forms."""
from __future__ import annotations

import numpy as np
import pytest
import scipy.integrate

from walker import ode

RTOL, ATOL = 1e-11, 1e-13           # walker (CVODE)
REF = dict(method="DOP853", rtol=1e-13, atol=1e-15)  # scipy reference, tighter


def oscillator(_t, y):
    """y'' = -y: y = (cos t, -sin t) from (1, 0)."""
    return [y[1], -y[0]]


def scipy_event(fun, direction=0, terminal=False):
    """One scalar event function in solve_ivp's convention."""
    def g(t, y):
        return fun(t, y)
    g.direction = direction
    g.terminal = terminal
    return g


def walker_solve(f, t_eval, y0, funs, directions, terminal):
    """walker.ode.solve with the event functions `funs` (one callable returning them all);
    on_event stops at an event of a terminal function, as solve_ivp does."""
    kw = {}
    if funs:
        kw = dict(events=lambda t, y: [g(t, y) for g in funs], n_events=len(funs),
                  directions=directions,
                  on_event=lambda ev: "stop" if any(terminal[i] for i in ev.functions) else None)
    return ode.solve(f, t_eval, y0, rtol=RTOL, atol=ATOL, **kw)


def scipy_solve(f, t_eval, y0, funs, directions, terminal):
    events = [scipy_event(g, d, term) for g, d, term in zip(funs, directions, terminal)] or None
    ref = scipy.integrate.solve_ivp(f, (t_eval[0], t_eval[-1]), y0, t_eval=t_eval, events=events,
                                    **REF)
    assert ref.success, ref.message
    return ref


def assert_same_layout(sol, ref, n_funs: int, n: int) -> None:
    assert sol.t.shape == ref.t.shape and sol.y.shape == ref.y.shape == (n, len(ref.t))
    np.testing.assert_array_equal(sol.t, ref.t)
    np.testing.assert_allclose(sol.y, ref.y, rtol=0, atol=1e-8)
    assert sol.status == ref.status and sol.success is True and sol.message == ref.message
    if n_funs == 0:
        assert sol.t_events is None and ref.t_events is None
        assert sol.y_events is None and ref.y_events is None
        return
    assert len(sol.t_events) == len(ref.t_events) == n_funs == sol.num_event_functions
    assert len(sol.y_events) == len(ref.y_events) == n_funs
    for te, te_ref, ye, ye_ref in zip(sol.t_events, ref.t_events, sol.y_events, ref.y_events):
        assert te.ndim == 1 and te.shape == te_ref.shape
        np.testing.assert_allclose(te, te_ref, rtol=0, atol=1e-8)
        assert ye.shape == (len(te), n)  # solve_ivp's empty entries are shape (0,), walker's (0, n)
        if len(te):
            np.testing.assert_allclose(ye, ye_ref, rtol=0, atol=1e-8)


def test_no_events_y_is_n_by_nt_and_matches_solve_ivp() -> None:
    t = np.linspace(0.0, 6.0, 25)
    sol = walker_solve(oscillator, t, [1.0, 0.0], [], [], [])
    ref = scipy_solve(oscillator, t, [1.0, 0.0], [], [], [])
    assert_same_layout(sol, ref, 0, 2)
    assert sol.status == 0 and "reached the end" in sol.message
    np.testing.assert_allclose(sol.y, [np.cos(t), -np.sin(t)], rtol=0, atol=1e-8)  # closed form


def test_solve_linear_trajectory_layout_matches_solve_ivp() -> None:
    A = np.array([[0.0, 1.0], [-4.0, -0.4]])
    t = np.linspace(0.0, 5.0, 21)
    tr = ode.solve_linear(A, [1.0, 0.0], t, rtol=RTOL, atol=ATOL)
    ref = scipy.integrate.solve_ivp(lambda _t, y: A @ y, (0.0, 5.0), [1.0, 0.0], t_eval=t, **REF)
    assert tr.y.shape == ref.y.shape == (2, 21)
    np.testing.assert_allclose(tr.y, ref.y, rtol=0, atol=1e-8)
    assert tr.status == ref.status == 0 and tr.success and tr.message == ref.message


def test_non_terminal_event_times_and_states_match_solve_ivp_and_closed_form() -> None:
    """cos t = 0 at pi/2 + k pi, both directions, the run continues to the end."""
    t = np.linspace(0.0, 10.0, 41)
    funs, dirs, term = [lambda _t, y: y[0]], [0], [False]
    sol = walker_solve(oscillator, t, [1.0, 0.0], funs, dirs, term)
    ref = scipy_solve(oscillator, t, [1.0, 0.0], funs, dirs, term)
    assert_same_layout(sol, ref, 1, 2)
    assert sol.status == 0 and not sol.stopped_by_event
    k = np.arange(3)
    np.testing.assert_allclose(sol.t_events[0], np.pi / 2 + k * np.pi, rtol=0, atol=1e-8)
    np.testing.assert_allclose(sol.y_events[0][:, 1], -np.sin(np.pi / 2 + k * np.pi), atol=1e-8)
    assert len(sol.events) == 3  # the Event objects stay beside t_events


def test_terminal_event_stops_like_solve_ivp_status_1() -> None:
    """A falling body y'' = -9.81 from height 1: terminal event y = 0 (falling) at sqrt(2/9.81)."""
    f = lambda _t, y: [y[1], -9.81]  # noqa: E731
    t = np.linspace(0.0, 1.0, 11)
    funs, dirs, term = [lambda _t, y: y[0]], [-1], [True]
    sol = walker_solve(f, t, [1.0, 0.0], funs, dirs, term)
    ref = scipy_solve(f, t, [1.0, 0.0], funs, dirs, term)
    assert_same_layout(sol, ref, 1, 2)
    assert sol.status == 1 and sol.message == "A termination event occurred."
    t1 = np.sqrt(2 / 9.81)
    assert sol.t_events[0] == pytest.approx([t1], abs=1e-8)
    assert sol.y_events[0][0] == pytest.approx([0.0, -9.81 * t1], abs=1e-7)
    assert sol.t_final == sol.t_events[0][-1] and sol.y.shape == (2, 5)  # outputs 0 .. 0.4


def test_two_functions_only_the_second_fires_first_array_empty() -> None:
    """g0 = y0 - 5 never vanishes (|cos t| <= 1); g1 = y0 - 0.5 rising: cos t = 0.5 on the way
    up at t = 5 pi / 3 only, in [0, 10]."""
    t = np.linspace(0.0, 10.0, 11)
    funs, dirs, term = [lambda _t, y: y[0] - 5.0, lambda _t, y: y[0] - 0.5], [0, 1], [False, False]
    sol = walker_solve(oscillator, t, [1.0, 0.0], funs, dirs, term)
    ref = scipy_solve(oscillator, t, [1.0, 0.0], funs, dirs, term)
    assert_same_layout(sol, ref, 2, 2)
    assert sol.t_events[0].shape == (0,) and sol.y_events[0].shape == (0, 2)
    np.testing.assert_allclose(sol.t_events[1], [5 * np.pi / 3], rtol=0, atol=1e-8)
    assert all(ev.functions == [1] and ev.directions == [1] for ev in sol.events)


def test_mixed_terminal_and_non_terminal_functions_match_solve_ivp() -> None:
    """g0 = y0 (non-terminal) fires at pi/2 and 3 pi/2; g1 = y0 - 0.5 rising (terminal) stops the
    run at 5 pi / 3; the t_eval outputs after it are dropped by both."""
    t = np.linspace(0.0, 10.0, 21)
    funs, dirs, term = [lambda _t, y: y[0], lambda _t, y: y[0] - 0.5], [0, 1], [False, True]
    sol = walker_solve(oscillator, t, [1.0, 0.0], funs, dirs, term)
    ref = scipy_solve(oscillator, t, [1.0, 0.0], funs, dirs, term)
    assert_same_layout(sol, ref, 2, 2)
    assert sol.status == 1 and len(sol.t) == 11  # 0, 0.5, ..., 5.0 < 5 pi / 3 = 5.236
    np.testing.assert_allclose(sol.t_events[0], [np.pi / 2, 3 * np.pi / 2], rtol=0, atol=1e-8)
    np.testing.assert_allclose(sol.t_events[1], [5 * np.pi / 3], rtol=0, atol=1e-8)
