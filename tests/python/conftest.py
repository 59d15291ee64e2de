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
