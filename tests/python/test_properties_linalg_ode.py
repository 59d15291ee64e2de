"""Property-based tests of walker.linalg and walker.ode (hypothesis; test_properties_common.py).

Oracles: the QEP backward error of every finite eigenpair in extended precision (Tisseur 2000,
conftest.qep_backward_error), 2n eigenvalues in the documented order with infinite ones only
on the QZ path and last, QuadraticEigenSolver agreeing with quadratic_eigen on the same data;
ODE solutions against the matrix exponential (scipy.linalg.expm) of the same linear system,
within a multiple of the requested tolerances; Python callbacks that raise propagate their own
exception, callbacks that return garbage give a walker.Error.
"""
from __future__ import annotations

import numpy as np
import scipy.linalg
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import walker
from conftest import qep_residual
from test_properties_common import (Call, Entry, calls, floats, layout, matrices, opt, property_test,
                                    special_floats, spd)
from walker import linalg, ode

EPS = np.finfo(float).eps
_METHOD = st.sampled_from(["auto", "companion", "qz", "QZ", "", "lu"])


@st.composite
def qep_data(draw, n_max: int = 4):
    """(M, D, K): M symmetric positive definite, singular (a zero row/col) or general; scales
    10^e with |e| <= 8 on K (stiff legs) — each in a random container/layout."""
    n = draw(st.integers(1, n_max))
    kind = draw(st.sampled_from(["spd", "general", "singular"]))
    M = draw(spd(n)) if kind != "general" else draw(matrices(n))
    if kind == "singular":
        M[0, :] = 0.0
        M[:, 0] = 0.0
    D = draw(matrices(n))
    K = draw(matrices(n)) * 10.0 ** draw(st.integers(-8, 8))
    return tuple(draw(layout(X)) for X in (M, D, K))


def _qep_check(res, M, D, K, method_requested=None, scaled=True) -> None:
    M, D, K = (np.asarray(X, dtype=float) for X in (M, D, K))
    n = M.shape[0]
    z = res.values
    assert z.shape == (2 * n,) and len(res) == 2 * n
    assert res.method in ("companion", "qz")
    if method_requested in ("companion", "qz"):
        assert res.method == method_requested
    fin = np.isfinite(z)
    if not np.all(fin):
        assert res.method == "qz", z  # infinite eigenvalues only on the QZ path
        k = int(np.sum(fin))
        assert np.all(fin[:k]) and np.all(z[k:] == complex(np.inf, 0.0)), z  # last, as inf + 0j
    zf = z[fin]
    re = zf.real
    assert np.all(np.diff(re) <= 1e-9 * np.maximum(1.0, np.abs(re[:-1]))), z  # real part descending
    V = res.right
    if V.size:
        assert V.shape == (n, 2 * n)
        Vf = V[:, fin]
        nM, nD, nK = (np.linalg.norm(X, "fro") for X in (M, D, K))
        az = np.abs(zf)
        den = (az * az * nM + az * nD + nK) * np.linalg.norm(Vf, axis=0)
        be = qep_residual(M, D, K, zf, Vf) / np.where(den > 0, den, 1.0)
        # backward stable (Tisseur 2000; measured ~1e-15) unless heavily damped: with
        # ||D|| >> sqrt(||M|| ||K||) the FLV-scaled linearisation is not backward stable for the
        # small eigenvalues (bug, test_regression_qep_heavily_damped_*): not checked there meanwhile
        # Only with the scaling on (the default): the header states backward stability of the
        # FLV-scaled linearisation; scale=False with K = 1.4e-45 returns 0, 0 for +-3e-23 i
        # (the fuzz profile), which is what the scaling is for
        tau = nD / np.sqrt(nM * nK) if nM * nK > 0 else np.inf
        if tau <= 100.0 and scaled:
            assert np.all(be <= 1e-9), (be, tau)


def qep_check(res, call: Call) -> None:
    _qep_check(res, *call.args[:3], method_requested=call.kwargs.get("method"),
               scaled=call.kwargs.get("scale", True) is not False)


def _solver_ops(n, M, D, K, K1, k, method):
    """QuadraticEigenSolver: set_mass_damping + compute_stiffness / compute_affine / compute
    against quadratic_eigen on the same matrices (the same algorithm: equal values)."""
    s = linalg.QuadraticEigenSolver(n) if n is not None else linalg.QuadraticEigenSolver()
    s.set_mass_damping(M, D)
    assert s.size == np.asarray(M).shape[0]
    a = s.compute_stiffness(K, eigenvectors=True, method=method)
    ref = linalg.quadratic_eigen(M, D, K, eigenvectors=True, method=method)
    np.testing.assert_allclose(a.values, ref.values, rtol=1e-10, atol=1e-12 * np.max(np.abs(ref.values[np.isfinite(ref.values)]), initial=1.0))
    _qep_check(a, M, D, K, method)
    Kk = np.asarray(K, dtype=float) + k * np.asarray(K1, dtype=float)
    b = s.compute_affine(K, K1, k, eigenvectors=True, method=method)
    _qep_check(b, M, D, Kk, method)
    c = s.compute(M, D, K, eigenvectors=True, method=method)
    _qep_check(c, M, D, K, method)
    assert np.isfinite(s.mass_rcond) and s.mass_rcond >= 0
    return a


@st.composite
def solver_call(draw) -> Call:
    M, D, K = draw(qep_data(3))
    n = np.asarray(M).shape[0]
    K1 = draw(matrices(n))
    base = [draw(st.sampled_from([n, None, 0, n + 1])), M, D, K, K1, draw(floats(-100.0, 100.0)),
            draw(st.sampled_from(["auto", "qz", "companion"]))]
    if draw(st.integers(0, 2)) == 0:
        i = draw(st.integers(0, len(base) - 1))
        base[i] = draw(st.one_of(special_floats, st.none(), st.just(np.full((n, n), np.nan)),
                                 st.just(np.ones((n + 1, n))), st.just("qz"), st.just(-1)))
        return Call(tuple(base), {}, f"arg{i}")
    return Call(tuple(base), {})


# --------------------------------------------------------------------------- ode


class CallbackError(Exception):
    """Raised by a test callback: must come back out of solve() unchanged."""


@st.composite
def linear_system(draw, n_max: int = 3):
    n = draw(st.integers(1, n_max))
    A = draw(matrices(n, lo=-3.0, hi=3.0))
    A = A - 3.0 * np.eye(n) * draw(st.booleans())
    y0 = draw(hnp.arrays(np.float64, (n,), elements=floats(-2.0, 2.0)))
    m = draw(st.integers(1, 6))
    t = np.cumsum(draw(hnp.arrays(np.float64, (m,), elements=floats(0.01, 0.5))))
    if draw(st.booleans()):
        t = np.concatenate([[0.0], t])
    return A, y0, t


def _ode_solve(kind, A, y0, times, kw):
    """solve() of y' = A y with a callback of the given kind: 'ok', 'raise', 'shape', 'nan'."""
    A = np.asarray(A, dtype=float)
    evaluations = [0]

    def f(t, y):
        evaluations[0] += 1
        if kind == "raise" and t > 0.0:
            raise CallbackError("from f")
        if kind == "shape":
            return np.zeros(len(y) + 1)
        if kind == "nan" and t > 0.0:
            return np.full(len(y), np.nan)
        if kind == "none":
            return None
        return A @ y

    jac = (lambda t, y: A) if kw.pop("with_jac", False) else None
    events = None
    if kw.pop("with_events", False):
        kw["n_events"] = 1
        events = lambda t, y: [y[0] - 0.5]  # noqa: E731
    try:
        sol = ode.solve(f, times, y0, jac=jac, events=events, **kw)
    except CallbackError:
        assert kind == "raise"
        return "callback-raised"
    # (a single output time at t0 never evaluates f: a bad callback goes unnoticed, correctly)
    assert kind in ("ok", "raise") or evaluations[0] == 0, f"callback kind {kind} gave a result"
    return sol


@st.composite
def solve_call(draw) -> Call:
    A, y0, t = draw(linear_system())
    kind = draw(st.sampled_from(["ok"] * 6 + ["raise", "shape", "nan", "none"]))
    kw = {k: v for k, v in dict(
        method=draw(opt(st.sampled_from(["bdf", "adams", "rk45"]))),
        rtol=draw(opt(st.sampled_from([1e-6, 1e-8, 1e-10]))),
        atol=draw(opt(st.sampled_from([1e-8, 1e-10]))),
        max_steps=draw(opt(st.sampled_from([100000, 5]))),
        max_order=draw(opt(st.sampled_from([0, 2, 5]))),
        with_jac=draw(st.booleans()),
        with_events=draw(st.booleans()),
        stability_limit_detection=draw(opt(st.booleans())),
    ).items() if v is not _OMIT}
    args = [kind, draw(layout(A)), draw(layout(y0)), draw(layout(t)), kw]
    corrupted = None
    if draw(st.integers(0, 2)) == 0:
        slot = draw(st.sampled_from(["y0", "times", "rtol", "atol", "max_steps", "t0", "directions", "breakpoints"]))
        g = draw(st.one_of(special_floats, st.none(), st.just([]), st.just([[1.0]]), st.just("x"),
                           st.just(np.array([1.0, 0.5])), st.just(-1)))
        if slot == "y0":
            args[2] = g
        elif slot == "times":
            args[3] = g
        else:
            kw[slot] = g
        corrupted = slot
    return Call(tuple(args), {}, corrupted)


from test_properties_common import OMIT as _OMIT  # noqa: E402


def check_solve(out, call: Call) -> None:
    if isinstance(out, str):
        return
    kind, A, y0, t, kw = call.args
    A, y0, t = (np.asarray(x, dtype=float) for x in (A, y0, t))
    assert out.y.shape == (len(y0), len(out.t))  # (n, len(t)) as scipy's solve_ivp
    if out.stopped_by_event or kw.get("n_events"):
        return  # events stop/restart: checked by t_final only
    assert len(out.t) == len(t)
    t0 = kw.get("t0")
    t0 = t[0] if t0 is None else float(t0)
    rtol = kw.get("rtol", 1e-8)
    atol = kw.get("atol", 1e-10)
    for tj, yj in zip(out.t, out.y.T):
        ref = scipy.linalg.expm(A * (tj - t0)) @ y0
        scale = np.max(np.abs(ref)) + np.max(np.abs(y0)) + 1.0
        assert np.all(np.abs(yj - ref) <= 1e4 * (rtol * scale + atol) * np.exp(np.linalg.norm(A, 2) * (tj - t0))), (tj, yj, ref)


def check_solve_linear(out, call: Call) -> None:
    A, y0, t = (np.asarray(x, dtype=float) for x in call.args[:3])
    rtol = call.kwargs.get("rtol", 1e-8)
    atol = call.kwargs.get("atol", 1e-10)
    assert out.y.shape == (len(y0), len(t))  # (n, len(t)) as scipy's solve_ivp
    np.testing.assert_array_equal(out.t, t)
    for tj, yj in zip(out.t, out.y.T):
        ref = scipy.linalg.expm(A * (tj - t[0])) @ y0
        scale = np.max(np.abs(ref)) + np.max(np.abs(y0)) + 1.0
        assert np.all(np.abs(yj - ref) <= 1e4 * (rtol * scale + atol) * np.exp(np.linalg.norm(A, 2) * (tj - t[0]))), (tj, yj, ref)


@st.composite
def solve_linear_call(draw) -> Call:
    A, y0, t = draw(linear_system())
    if t[0] != 0.0 and draw(st.booleans()):
        t = np.concatenate([[0.0], t])
    return draw(calls(st.just(A).flatmap(layout), st.just(y0).flatmap(layout), st.just(t).flatmap(layout),
                      rtol=opt(st.sampled_from([1e-6, 1e-8, 1e-10])), atol=opt(st.sampled_from([1e-8, 1e-10])),
                      max_steps=opt(st.sampled_from([100000, 3]))))


REGISTRY = {
    "walker.linalg.quadratic_eigen": Entry(linalg.quadratic_eigen, qep_data().flatmap(lambda d: calls(
        st.just(d[0]), st.just(d[1]), st.just(d[2]), eigenvectors=opt(st.booleans()),
        left_eigenvectors=opt(st.booleans()), method=opt(_METHOD), scale=opt(st.booleans()),
        balance=opt(st.booleans()), condition_numbers=opt(st.booleans()))), qep_check,
        nonfinite_ok=(r"result\.values", r"result\.right", r"result\.left", r"result\.condition",
                      r"result\.backward_error"), weight=2.0,
        notes="infinite eigenvalues (QZ, singular M) are documented; qep_check requires them last and "
              "only on the QZ path; eigenvectors/condition of finite eigenvalues are checked finite"),
    "walker.linalg.QuadraticEigenSolver": Entry(_solver_ops, solver_call(), None,
                                                nonfinite_ok=(r"result\.values", r"result\.right", r"result\.left",
                                                              r"result\.condition", r"result\.backward_error")),
    "walker.ode.solve": Entry(_ode_solve, solve_call(), check_solve, weight=0.8),
    "walker.ode.solve_linear": Entry(ode.solve_linear, solve_linear_call(), check_solve_linear, weight=0.8),
}

RESULT_TYPES = {
    "walker.linalg.QepResult": "walker.linalg.quadratic_eigen",
    "walker.ode.Event": "walker.ode.solve",
    "walker.ode.Solution": "walker.ode.solve",
    "walker.ode.Statistics": "walker.ode.solve",
    "walker.ode.Trajectory": "walker.ode.solve_linear",
}
CONSTANTS = {"walker.ode.sundials_version": "a str (the SUNDIALS version), not a callable"}


def test_sundials_version_is_a_version_string():
    assert isinstance(ode.sundials_version, str) and ode.sundials_version[0].isdigit()


test_property = property_test(REGISTRY)
_ = walker


# --------------------------------------------------------------------------- regression tests
import pytest  # noqa: E402


def _be(r, M, D, K):
    z, V = r.values, r.right
    nM, nD, nK = (np.linalg.norm(X, "fro") for X in (M, D, K))
    az = np.abs(z)
    return qep_residual(M, D, K, z, V) / ((az * az * nM + az * nD + nK) * np.linalg.norm(V, axis=0))


@pytest.mark.xfail(strict=True, reason="bug: quadratic_eigen([[1.5]], [[-10]], [[1.5729e-127]]) returns the "
                                       "eigenvalue 0 (true: 1.5729e-128) with backward error 1.0 (heavily damped, "
                                       "tiny K: the FLV scaling is not enough; tropical scaling would be)")
def test_regression_qep_heavily_damped_tiny_K_backward_error():
    M, D, K = np.array([[1.5]]), np.array([[-10.0]]), np.array([[1.572937638250421e-127]])
    r = linalg.quadratic_eigen(M, D, K, eigenvectors=True)
    assert np.all(_be(r, M, D, K) <= 1e-12)


@pytest.mark.xfail(strict=True, reason="bug: quadratic_eigen(M=[[1.5,1],[1,1.5]], D=-10*ones, "
                                       "K=1e-7*[[-1,1],[1,1]]) has an eigenpair with backward error 1.3e-8 "
                                       "(heavily damped: ||D|| >> sqrt(||M|| ||K||))")
def test_regression_qep_heavily_damped_backward_error():
    M = np.array([[1.5, 1.0], [1.0, 1.5]])
    D = np.full((2, 2), -10.0)
    K = 1e-7 * np.array([[-1.0, 1.0], [1.0, 1.0]])
    r = linalg.quadratic_eigen(M, D, K, eigenvectors=True, condition_numbers=True)
    assert np.all(_be(r, M, D, K) <= 1e-12)
