"""Reference helpers shared by the walker Python tests (each test seeds its own generator).

Coefficients are highest degree first everywhere (the walker.poly / numpy convention).
"""
from __future__ import annotations

import numpy as np
from scipy.optimize import linear_sum_assignment

EPS = float(np.finfo(np.float64).eps)


def match_roots(reference: np.ndarray, computed: np.ndarray) -> np.ndarray:
    """``computed`` permuted to best match ``reference`` as multisets.

    Optimal assignment (scipy.optimize.linear_sum_assignment) on the distance matrix, so a
    wrong multiplicity or a missing root cannot hide behind a greedy nearest match.
    """
    reference = np.asarray(reference, dtype=complex)
    computed = np.asarray(computed, dtype=complex)
    assert reference.shape == computed.shape, (reference.shape, computed.shape)
    cost = np.abs(reference[:, None] - computed[None, :])
    rows, cols = linear_sum_assignment(cost)
    out = np.empty_like(computed)
    out[rows] = computed[cols]
    return out


def horner_long(coeffs: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(|p(z)|, sum_i |a_i| |z|^i) in extended precision (numpy.longdouble), vectorised in z.

    The residual is computed in longdouble so that the measured backward error is that of
    the root, not the rounding noise of evaluating p in float64.
    """
    c = np.asarray(coeffs, dtype=np.longdouble)
    zl = np.asarray(z, dtype=np.clongdouble)
    az = np.abs(zl)
    val = np.zeros_like(zl)
    mag = np.zeros(zl.shape, dtype=np.longdouble)
    for a in c:
        val = val * zl + a
        mag = mag * az + abs(a)
    return np.abs(val), mag


def backward_error(coeffs: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Per-root normwise backward error |p(z)| / sum_i |a_i| |z|^i (Higham 2002, §5.1)."""
    res, mag = horner_long(coeffs, z)
    return np.asarray(res / mag, dtype=np.float64)


def root_condition(coeffs: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Absolute condition number of simple roots: sum_i |a_i| |z|^i / |p'(z)|.

    A relative coefficient perturbation of size e moves the root by about e * condition.
    """
    _, mag = horner_long(coeffs, z)
    dp = np.polyder(np.asarray(coeffs, dtype=np.longdouble))
    dres, _ = horner_long(dp, z)
    with np.errstate(divide="ignore"):
        return np.asarray(mag / dres, dtype=np.float64)


# --------------------------------------------------------------------------- matrices, QEPs


def random_spd(rng: np.random.Generator, n: int, scale: float = 1.0,
               cond: float = 10.0) -> np.ndarray:
    """Symmetric positive definite Q diag(d) Q' with d log-uniform in [scale, scale * cond]
    and Q a Haar-ish orthogonal matrix (QR of a Gaussian matrix)."""
    Q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    d = scale * np.exp(rng.uniform(0.0, np.log(cond), n))
    X = (Q * d) @ Q.T
    return 0.5 * (X + X.T)


def qep_pencil(M: np.ndarray, D: np.ndarray, K: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The linearisation (A, B) of z^2 M + z D + K: A = [[0, E], [-K, -D]], B = [[E, 0], [0, M]];
    A x = z B x with x = (v, z v)."""
    n = M.shape[0]
    E, Z = np.eye(n), np.zeros((n, n))
    return np.block([[Z, E], [-K, -D]]), np.block([[E, Z], [Z, M]])


def scipy_qep(M: np.ndarray, D: np.ndarray, K: np.ndarray, scale: bool = True) -> np.ndarray:
    """All 2n eigenvalues of the QEP by scipy.linalg.eig (LAPACK QZ) on the pencil; infinite
    ones (beta = 0) come back as inf (or a huge finite number when beta is only tiny).

    scale=True first applies the Fan-Lin-Van Dooren (2004) scaling in numpy (z = g mu,
    g = sqrt(||K||/||M||), d = 2/(||K|| + g||D||), 2-norms): without it the QZ of the
    linearisation is not backward stable for the QEP when ||K|| >> ||M|| (measured: backward
    error ~ 3e-11 on the stiff-leg problems, vs ~ 1e-16 scaled)."""
    import scipy.linalg

    g, d = 1.0, 1.0
    if scale:
        nM, nD, nK = (np.linalg.norm(X, 2) for X in (M, D, K))
        if nM > 0 and nK > 0:
            g = np.sqrt(nK / nM)
        if nK + g * nD > 0:
            d = 2.0 / (nK + g * nD)
    A, B = qep_pencil(g * g * d * M, g * d * D, d * K)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        return g * scipy.linalg.eig(A, B, right=False)


def qep_residual(M: np.ndarray, D: np.ndarray, K: np.ndarray, z: np.ndarray,
                 V: np.ndarray, side: str = "right") -> np.ndarray:
    """||Q(z_j) v_j||_2 (side='right') or ||v_j^H Q(z_j)||_2 (side='left') per column, in
    extended precision (numpy.longdouble) so that the evaluation's own rounding does not mask
    the eigenpair's error."""
    Ml, Dl, Kl = (np.asarray(X, dtype=np.longdouble) for X in (M, D, K))
    out = np.empty(len(z))
    for j, zj in enumerate(z):
        v = np.asarray(V[:, j], dtype=np.clongdouble)
        zl = np.clongdouble(zj)
        Q = (zl * zl) * Ml + zl * Dl + Kl
        r = Q @ v if side == "right" else np.conj(v) @ Q
        out[j] = float(np.sqrt(np.sum(np.abs(r) ** 2)))
    return out


def qep_backward_error(M: np.ndarray, D: np.ndarray, K: np.ndarray, z: np.ndarray,
                       V: np.ndarray, norm: object = 2) -> np.ndarray:
    """Normwise backward error ||Q(z)v|| / ((|z|^2||M|| + |z|||D|| + ||K||)||v||) of each
    eigenpair (Tisseur 2000), matrix norms `norm` (2 or 'fro'), residual in longdouble."""
    nM, nD, nK = (np.linalg.norm(X, norm) for X in (M, D, K))
    az = np.abs(z)
    vn = np.linalg.norm(V, axis=0)
    return qep_residual(M, D, K, z, V) / ((az * az * nM + az * nD + nK) * vn)


def qep_condition(M: np.ndarray, D: np.ndarray, K: np.ndarray, z: np.ndarray, X: np.ndarray,
                  Y: np.ndarray, norm: object = 2) -> np.ndarray:
    """Relative eigenvalue condition numbers (Tisseur 2000)
    kappa(z) = (|z|^2||M|| + |z|||D|| + ||K||) ||y|| ||x|| / (|z| |y^H (2zM + D) x|)."""
    nM, nD, nK = (np.linalg.norm(A, norm) for A in (M, D, K))
    out = np.empty(len(z))
    for j, zj in enumerate(z):
        x, y = X[:, j], Y[:, j]
        den = abs(zj) * abs(np.conj(y) @ ((2 * zj * M + D) @ x))
        num = (abs(zj) ** 2 * nM + abs(zj) * nD + nK) * np.linalg.norm(x) * np.linalg.norm(y)
        out[j] = num / den if den > 0 else np.inf
    return out


# --------------------------------------------------------------------------- hexapod models

LEG_MATRICES = ("A", "A0", "B", "B0", "C", "G")


def rectangle_feet(rng: np.random.Generator, N: int, length: float = 0.7, width: float = 0.5,
                   height: float = 0.2, jitter: float = 0.03) -> np.ndarray:
    """(N, 3) foot positions on a rough rectangle below the body: N/2 rows (N even) or the
    tripod (N = 3), x along the body, y = +-width/2, z = -height, all jittered."""
    if N == 3:
        feet = np.array([[length / 2, width / 2, -height], [0.0, -width / 2, -height],
                         [-length / 2, width / 2, -height]])
    else:
        rows = np.linspace(length / 2, -length / 2, N // 2)
        feet = np.array([[x, s * width / 2, -height] for x in rows for s in (1.0, -1.0)])
    return feet + jitter * rng.standard_normal(feet.shape)


def random_model_data(rng: np.random.Generator, N: int, *, stiffness: float = 1.0,
                      damping: float = 1.0, a_star: float = 0.5,
                      leg_mass: float = 0.5) -> dict:
    """Keyword data of a random admissible small-motion model (hexapod.md §1 table), SI:
    body inertia ~ 10 kg / 0.1-1 kg m^2; per leg a random PSD 9x9 kinetic-energy block W
    (trace ~ leg_mass) in (q', y_i'), split as A_i = W_yy, A_i^* = a_star W_yq (a_star in
    [0, 1] keeps (1.2) positive: a convex combination of W and its block diagonal) and
    W_qq added to A; A_i^0 ~ 3 kg, C_i ~ 1e4 N/m * stiffness, B_i ~ 30 N s/m * damping,
    B_i^0 ~ 100 N s/m, G_i ~ 3e3 N/m; feet on a rough rectangle (rectangle_feet).
    Returns {'A': ..., 'legs': [dict(r=..., A=..., A0=..., A_star=..., ...)]}."""
    Q, _ = np.linalg.qr(rng.standard_normal((6, 6)))
    d = np.concatenate([rng.uniform(8.0, 12.0, 3), rng.uniform(0.1, 1.0, 3)])
    A = (Q * d) @ Q.T
    feet = rectangle_feet(rng, N)
    legs = []
    for i in range(N):
        X = rng.standard_normal((9, 9)) * np.sqrt(leg_mass / 9.0)
        W = X @ X.T
        A = A + W[:6, :6]
        leg = dict(
            r=feet[i],
            A=0.5 * (W[6:, 6:] + W[6:, 6:].T),
            A0=random_spd(rng, 3, 2.0, 3.0),
            A_star=a_star * W[6:, :6],
            B=random_spd(rng, 3, 20.0 * damping, 3.0),
            B0=random_spd(rng, 3, 60.0, 3.0),
            C=random_spd(rng, 3, 1e4 * stiffness, 3.0),
            G=random_spd(rng, 3, 2e3, 3.0),
        )
        legs.append(leg)
    return {"A": 0.5 * (A + A.T), "legs": legs}


def make_model(data: dict, **kwargs: object):
    """walker.hexapod.SmallMotionModel from random_model_data()'s dict."""
    from walker import hexapod

    legs = [hexapod.Leg(**leg) for leg in data["legs"]]
    return hexapod.SmallMotionModel(data["A"], legs, **kwargs)


def L_of(r: np.ndarray) -> np.ndarray:
    """L_i = [E, -[r]x] (1.1), in numpy."""
    x, y, z = r
    cross = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return np.hstack([np.eye(3), -cross])


def numpy_matrices(data: dict, k: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The symmetric-form (M_s, D_s, K_s(k)) of hexapod.md §3, assembled in numpy from the
    model data (an independent assembly of the tables)."""
    legs = data["legs"]
    N = len(legs)
    n = 6 + 3 * N
    M, D, K = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
    M[:6, :6] = data["A"]
    for i, leg in enumerate(legs):
        L = L_of(leg["r"])
        s = slice(6 + 3 * i, 9 + 3 * i)
        A0, Ai, As, B, B0, C, G = (leg[x] for x in ("A0", "A", "A_star", "B", "B0", "C", "G"))
        M[:6, :6] += L.T @ A0 @ L
        M[:6, s] = As.T - L.T @ A0
        M[s, :6] = As - A0 @ L
        M[s, s] = Ai + A0
        D[:6, :6] += L.T @ B0 @ L
        D[:6, s] = -L.T @ B0
        D[s, :6] = -B0 @ L
        D[s, s] = B + B0
        K[:6, :6] += L.T @ G @ L
        K[:6, s] = -L.T @ (G + k * C)
        K[s, :6] = -G @ L
        K[s, s] = (1 + k) * C + G
    return M, D, K


# --------------------------------------------------------------------------- hypothesis profiles
# (the property-based tests, tests/python/test_properties_*.py.) Reproducible: a fixed
# seed (derandomize=True) and no example database (database=None): the examples depend only on
# the test code, so a CI failure replays exactly on any machine, and a run writes no files into
# the tree. "walker-ci" (default) gives each registry entry weight * 115 examples (> 10^4 calls
# in all, ~85 s on 2 loaded cores); "fuzz" (WALKER_HYPOTHESIS_PROFILE=fuzz, `make fuzz`) ten times as many. A hang is
# caught per call by faulthandler (test_properties_common.HANG_S), so no deadline is set (a
# deadline on a loaded 2-core machine only makes the suite flaky).
import os as _os

from hypothesis import HealthCheck as _HealthCheck, settings as _settings

_settings.register_profile(
    "walker-ci", max_examples=115, derandomize=True, database=None, deadline=None,
    print_blob=True, suppress_health_check=[_HealthCheck.too_slow, _HealthCheck.data_too_large])
_settings.register_profile(
    "fuzz", max_examples=1150, derandomize=True, database=None, deadline=None,
    print_blob=True, suppress_health_check=[_HealthCheck.too_slow, _HealthCheck.data_too_large])
_settings.load_profile(_os.environ.get("WALKER_HYPOTHESIS_PROFILE", "walker-ci"))


def pytest_terminal_summary(terminalreporter):
    """The number of calls the property-based tests made (the reliability requirement counts them)."""
    import sys

    common = sys.modules.get("test_properties_common")
    if common is not None and common.CASES["calls"]:
        terminalreporter.write_line(
            f"hypothesis: {common.CASES['calls']} generated calls of walker's public API "
            f"(profile {_os.environ.get('WALKER_HYPOTHESIS_PROFILE', 'walker-ci')})")
