#!/usr/bin/env python3
"""walker.hexapod.stability_map against the same computation written with numpy/scipy: a
60 x 60 map of the six-leg MSU machine (hexapod.md §6-§7) at four force-feedback gains, on 1 and
2 threads, with the ratios measured in one run; prints a markdown table.

    .venv/bin/python benchmarks/bench_hexapod_map.py [--grid N] [--sample N] [--repeat N]
        [--blas-threads 1|default] [--peer companion|pencil|both] [--numpy-full] [--out FILE]
    .venv/bin/python benchmarks/bench_hexapod_map.py --numpy-only   # the peer alone

Per grid point (reach rho, depth h; (u, v) = (rho - l0, -h), points outside the open workspace
|l1 - l2| < s < l1 + l2, rho > 0 (or within 1e-6 (l1 + l2) of its boundary, as walker's
leg_stance) are skipped) and per gain k in (40, 160, 320, 1000), both sides compute:

* the model: §6.2 inverse kinematics (knee up), the §6.3 kinetic-energy decomposition (A, A_i,
  A_i^*, A_i^0), the §6.4 drives (G_i, B_i^0) and sensor model (a) with c_a = c_l = 5e4 N/m,
  B_i = 0.6 s C_i, all six legs in stance, assembled into the symmetric-form M_s, D_s,
  K_s(k) = K_0 + k K_1 of §3 (n = 24);
* the stability degree -max Re z over all 48 roots;
* the fast reduced problem (2.4)/(2.5) (3N = 18; Lambda, M, N; 36 roots, -max Re w) with the
  Metelitsyn margins (2.7): rho (matrix form), rho_scalar and the exact per-eigenvector test;
* the slow reduced problem (2.10) (12 roots, -max Re z) with the margins (2.12) (matrix and
  scalar form, exact test) on S X S, S = diag(E3, E3/l), l = l_d = l0 + l1 + a/2.

The numpy/scipy peer (written here, independent of walker): the per-leg work is vectorised over
the six legs (batched numpy); everything that does not depend on k is computed once per point
(Cholesky solves with M_s, Lambda and S G_q S, the extreme eigenvalues of the k-independent
matrices). The roots are eigenvalues of the companion matrices [[0, E], [-X^-1 Z, -X^-1 Y]] of
det(X z^2 + Y z + Z) by scipy.linalg.eig (LAPACK dgeev, which balances; the standard problem:
same roots as the QZ pencil in less time; --peer pencil|both times the pencil
[[0, E], [-Z, -Y]] - z [[E, 0], [0, X]] as well): eigenvalues only for the 48 full roots; with
right eigenvectors (the top block of [u; w u]) for the fast problem and for the slow problem in
its w = 1/z form (2.11), where the exact tests need them. The 12 slow roots are z = 1/w (G_q > 0,
so (2.11) always has a regular leading coefficient, whereas A_q + k A_F of (2.10) can be
singular). BLAS/LAPACK is limited to one thread by default (--blas-threads 1, the
single-threaded comparison: multithreaded OpenBLAS on these 12..48-sized matrices is several
times slower on a loaded machine).
The full numpy map takes a while, so by default it is timed on an evenly spread subsample of
the workspace points (--sample) and scaled per point to the whole map (the output says so);
--numpy-full runs it on every point instead.

Cross-check (printed, not asserted): the numpy values against walker's map at the sampled points
(relative differences), the workspace masks, and threads=1 against threads=2 (bit for bit).
Without walker.hexapod.stability_map (binding pending) the script says so and exits 0;
--numpy-only runs and times the peer on a few stances and checks it against walker's existing
per-model functions (characteristic_roots, fast/slow_reduced, fast/slow_metelitsyn) on the
numpy-built model.
"""
from __future__ import annotations

import argparse
import os
import time
from typing import Optional

import numpy as np
import scipy
import scipy.linalg as sla

from bench_common import blas_limiter, emit, environment, fmt, median_time
from walker import hexapod

# --------------------------------------------------------------------------- §7 parameters

P = {"l0": 0.075, "l1": 0.1, "l2": 0.174, "a": 0.7, "b": 0.21, "d": 0.05,
     "Mc": 4.0, "Ix": 0.02, "Iy": 0.16, "Iz": 0.18,
     "m1": 0.3, "m2": 0.3, "m3": 0.3, "M1": 0.7, "M2": 0.7, "M3": 0.7,
     "n1": 1e3, "n2": 2e3, "n3": 1.5e3, "J": 2.9e-6, "gamma0": 0.82, "b0": 7.25e-5}
C_AXIAL = C_LATERAL = 5e4          # §6.4 model (a), c_a = c_l, c_a c_l = 25e8
TAU = 0.6                          # B_i = tau C_i
ELL = P["l0"] + P["l1"] + P["a"] / 2  # l_d, the length unit of (2.12)
GAINS = (40.0, 160.0, 320.0, 1000.0)
SIX = (0, 1, 2, 3, 4, 5)           # 0-based legs, all in stance
MIN_DISTANCE = 1e-6                # walker's StanceOptions.min_distance, units of l1 + l2
GRID_MARGIN = 0.01                 # grid from margin*l2 (as walker.hexapod.workspace_grid)
PEER_LABEL = {"companion": "scipy.linalg.eig(companion matrix) (dgeev)",
              "pencil": "scipy.linalg.eig(companion pencil) (QZ)"}
FIELDS = ("stability_degree", "fast_degree", "slow_degree", "fast_rho", "fast_rho_scalar",
          "slow_rho", "slow_rho_scalar", "fast_exact", "slow_exact")

E3 = np.eye(3)


def skew(p: np.ndarray) -> np.ndarray:
    """[p]x for p of shape (..., 3)."""
    x, y, z = p[..., 0], p[..., 1], p[..., 2]
    o = np.zeros_like(x)
    return np.stack([np.stack([o, -z, y], -1), np.stack([z, o, -x], -1),
                     np.stack([-y, x, o], -1)], -2)


def L_of(p: np.ndarray) -> np.ndarray:
    """L = [E, -[p]x] (1.1), for p of shape (..., 3): (..., 3, 6)."""
    E = np.broadcast_to(E3, p.shape[:-1] + (3, 3))
    return np.concatenate([E, -skew(p)], -1)


def tr(X: np.ndarray) -> np.ndarray:
    return np.swapaxes(X, -1, -2)


def sym(X: np.ndarray) -> np.ndarray:
    return 0.5 * (X + tr(X))


# machine constants (§6.1), legs 0-based: x0 = a/2, a/2, 0, 0, -a/2, -a/2; sigma = +, -, ...
_X0 = np.array([1, 1, 0, 0, -1, -1]) * P["a"] / 2
_SIG = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])
_S = np.column_stack([_X0, _SIG * P["b"] / 2, np.zeros(6)])       # suspension points s_i
_EO = np.column_stack([np.zeros(6), _SIG, np.zeros(6)])           # outward e_o
_EZ = np.tile([0.0, 0.0, 1.0], (6, 1))
_NAX = np.column_stack([_SIG, np.zeros(6), np.zeros(6)])          # joint-2/3 axis n
_GEAR = np.array([P["n1"], P["n2"], P["n3"]])
_ROT = _GEAR**2 * P["J"]           # A0 = J_f^-T diag(n_j^2 J) J_f^-1
_SERVO = _GEAR * P["gamma0"]       # G = J_f^-T diag(n_j gamma0) J_f^-1
_MDAMP = _GEAR**2 * P["b0"]        # B0 = J_f^-T diag(n_j^2 b0) J_f^-1
# bodies of one leg (§6.3): rod m1 (joint 1), point M2 (joint 1), rod m2 and point M3
# (joints 1, 2), rod m3 (joints 1, 2, 3)
_BODY_MASS = np.array([P["m1"], P["M2"], P["m2"], P["M3"], P["m3"]])
_BODY_JOINTS = np.array([[1, 0, 0], [1, 0, 0], [1, 1, 0], [1, 1, 0], [1, 1, 1]], dtype=float)
_ROD = np.array([1.0, 0.0, 1.0, 0.0, 1.0])
_ROD_LEN = np.array([P["l0"], 0.0, P["l1"], 0.0, P["l2"]])


def _fixed_inertia() -> np.ndarray:
    """A_body + sum over all six legs of M1 L_s'L_s (independent of the stance)."""
    Lc = L_of(np.array([0.0, 0.0, P["d"]]))
    A = P["Mc"] * Lc.T @ Lc
    A[3:, 3:] += np.diag([P["Ix"], P["Iy"], P["Iz"]])
    Ls = L_of(_S)
    return A + P["M1"] * np.einsum("lki,lkj->ij", Ls, Ls)


_A_FIXED = _fixed_inertia()


# --------------------------------------------------------------------------- the numpy model


def in_workspace(rho: float, h: float) -> bool:
    """The open workspace of §6.2, minus walker's near-singular band (same for every leg)."""
    l0, l1, l2 = P["l0"], P["l1"], P["l2"]
    s = np.hypot(rho - l0, -h)
    tol = MIN_DISTANCE * (l1 + l2)
    return bool(rho > tol and l1 + l2 - s > tol and s - abs(l1 - l2) > tol)


def numpy_model(rho: float, h: float, stance=SIX) -> Optional[dict]:
    """§6.2-§6.4 for all legs at once: A (6x6) and the stance legs' r, A_i, A_i^*, A_i^0, G_i,
    B_i^0, C_i, B_i (stacked over the stance legs); None outside the workspace."""
    if not in_workspace(rho, h):
        return None
    l0, l1, l2 = P["l0"], P["l1"], P["l2"]
    u, v = rho - l0, -h
    s = np.hypot(u, v)
    psi = np.arctan2(v, u)
    beta = np.arccos(np.clip((l1 * l1 + s * s - l2 * l2) / (2 * l1 * s), -1.0, 1.0))
    th2 = psi + beta                                   # knee up
    p2 = _S + l0 * _EO
    p3 = p2 + l1 * (np.cos(th2) * _EO + np.sin(th2) * _EZ)
    f = _S + rho * _EO - h * _EZ
    et = (f - p3) / np.linalg.norm(f - p3, axis=1, keepdims=True)
    e1 = (p3 - p2) / l1
    # five bodies per leg: centres (6, 5, 3), rod axes (6, 5, 3)
    c = np.stack([0.5 * (_S + p2), p2, 0.5 * (p2 + p3), p3, 0.5 * (p3 + f)], 1)
    eb = np.stack([_EO, _EO, e1, e1, et], 1)
    I = ((_BODY_MASS * _ROD * _ROD_LEN**2 / 12.0)[None, :, None, None]
         * (E3 - eb[..., :, None] * eb[..., None, :]))
    axes = np.stack([_EZ, _NAX, _NAX], 1)              # (6, 3 joints, 3)
    origins = np.stack([_S, p2, p3], 1)
    Jv = np.zeros((6, 5, 3, 9))
    Jw = np.zeros((6, 5, 3, 9))
    Jv[..., :3] = E3
    Jv[..., 3:6] = -skew(c)
    Jw[..., 3:6] = E3
    lever = c[:, :, None, :] - origins[:, None, :, :]  # (6, 5, 3 joints, 3)
    Jv[..., 6:] = tr(np.cross(axes[:, None, :, :], lever) * _BODY_JOINTS[None, :, :, None])
    Jw[..., 6:] = tr(np.broadcast_to(axes[:, None], (6, 5, 3, 3)) * _BODY_JOINTS[None, :, :, None])
    Mleg = np.einsum("b,lbki,lbkj->lij", _BODY_MASS, Jv, Jv) + np.einsum(
        "lbki,lbkm,lbmj->lij", Jw, I, Jw)
    # foot Jacobian and the coordinate change theta' = J_f^-1 (y' - L q')
    Jf = np.stack([np.cross(_EZ, f - _S), np.cross(_NAX, f - p2), np.cross(_NAX, f - p3)], -1)
    Ji = np.linalg.inv(Jf)
    L = L_of(f)
    T = np.zeros((6, 9, 9))
    T[:, :6, :6] = np.eye(6)
    T[:, 6:, :6] = -Ji @ L
    T[:, 6:, 6:] = Ji
    Mqy = tr(T) @ Mleg @ T
    st = np.asarray(stance)
    swing = np.setdiff1d(np.arange(6), st)
    A = _A_FIXED + Mqy[st, :6, :6].sum(0) + Mleg[swing, :6, :6].sum(0)
    Jis = Ji[st]
    JiT = tr(Jis)
    C = C_AXIAL * et[st, :, None] * et[st, None, :] + C_LATERAL * (
        E3 - et[st, :, None] * et[st, None, :])
    return {"A": sym(A), "r": f[st], "L": L[st], "A_leg": sym(Mqy[st, 6:, 6:]),
            "A_star": Mqy[st, 6:, :6], "A0": sym((JiT * _ROT) @ Jis),
            "G": sym((JiT * _SERVO) @ Jis), "B0": sym((JiT * _MDAMP) @ Jis),
            "C": sym(C), "B": TAU * sym(C)}


def _blocks(qq: np.ndarray, qy: np.ndarray, yq: np.ndarray, yy: np.ndarray) -> np.ndarray:
    """[[qq, [qy_1 .. qy_N]], [[yq_1; ..; yq_N], diag(yy_1 .. yy_N)]] (n = 6 + 3N)."""
    N = yy.shape[0]
    n = 6 + 3 * N
    X = np.zeros((n, n))
    X[:6, :6] = qq
    X[:6, 6:] = qy.transpose(1, 0, 2).reshape(6, 3 * N)
    X[6:, :6] = yq.reshape(3 * N, 6)
    D = np.zeros((N, 3, N, 3))
    ar = np.arange(N)
    D[ar, :, ar, :] = yy
    X[6:, 6:] = D.reshape(3 * N, 3 * N)
    return X


def _blockdiag(yy: np.ndarray) -> np.ndarray:
    N = yy.shape[0]
    D = np.zeros((N, 3, N, 3))
    ar = np.arange(N)
    D[ar, :, ar, :] = yy
    return D.reshape(3 * N, 3 * N)


def _companion_template(m: int) -> np.ndarray:
    Cm = np.zeros((2 * m, 2 * m))
    Cm[:m, m:] = np.eye(m)
    return Cm


class _Margins:
    """The k-independent part of metelitsyn(𝒜, ℬ, ·) (hexapod.md §4.3): b0 = λmin(ℬ),
    λmax(𝒜) and the inverse Cholesky factor of 𝒜 for λmin(𝒫_s, 𝒜)."""

    def __init__(self, Acal: np.ndarray, Bcal: np.ndarray, chol_A: np.ndarray, b0: float):
        self.A, self.B = Acal, Bcal
        self.Li = sla.solve_triangular(chol_A, np.eye(Acal.shape[0]), lower=True,
                                       check_finite=False)
        self.a_max = float(np.linalg.eigvalsh(Acal)[-1])
        self.b0 = b0

    def __call__(self, Pcal: np.ndarray, U: np.ndarray) -> tuple[float, float, bool]:
        """(rho, rho_scalar, exact) for 𝒫 and the QEP eigenvectors U (columns)."""
        Ps, Pa = sym(Pcal), 0.5 * (Pcal - Pcal.T)
        e0sq = max(float(np.linalg.eigvalsh(Pa.T @ Pa)[-1]), 0.0)   # σmax(𝒫_a)²
        ps_min = float(np.linalg.eigvalsh(Ps)[0])
        gmin = float(np.linalg.eigvalsh(self.Li @ Ps @ self.Li.T)[0])  # λmin(𝒫_s, 𝒜)
        b0sq = self.b0 * self.b0
        if e0sq > 0:
            rho = b0sq * gmin / e0sq
            rho_scalar = b0sq * ps_min / (e0sq * self.a_max)
        else:
            rho = np.inf if gmin > 0 else -np.inf
            rho_scalar = np.inf if ps_min > 0 else -np.inf
        # exact per-eigenvector test: a, b, p > 0 and b^2 p > e^2 a, u normalised
        U = U / np.linalg.norm(U, axis=0)
        Uc = U.conj()
        a = np.einsum("ij,ij->j", Uc, self.A @ U).real
        b = np.einsum("ij,ij->j", Uc, self.B @ U).real
        p = np.einsum("ij,ij->j", Uc, Ps @ U).real
        e = np.einsum("ij,ij->j", Uc, Pa @ U).imag          # u*𝒫_a u = i e
        exact = bool(np.all((a > 0) & (b > 0) & (p > 0) & (b * b * p - e * e * a > 0)))
        return rho, rho_scalar, exact


class _AffineQep:
    """det(X z^2 + Y z + Z0 + k Z1) = 0, X symmetric positive definite, linearised as the
    companion matrix [[0, E], [-X^-1 Z, -X^-1 Y]] (method "companion": X^-1 applied once, by the
    Cholesky factor cX) or as the pencil [[0, E], [-Z, -Y]] - z [[E, 0], [0, X]] (method
    "pencil", QZ); eigenvectors are [u; z u], u the top block."""

    def __init__(self, X, Y, Z0, Z1, cX, method: str):
        m = X.shape[0]
        self.m, self.method = m, method
        self.T = _companion_template(m)
        if method == "companion":
            if cX is None:
                cX = np.linalg.cholesky(X)
            R = sla.cho_solve((cX, True), np.hstack([Y, Z0, Z1]), check_finite=False)
            self.T[m:, m:] = -R[:, :m]
            self.Z0, self.Z1 = -R[:, m:2 * m], -R[:, 2 * m:]
        else:
            self.T[m:, m:] = -Y
            self.Z0, self.Z1 = -Z0, -Z1
            self.Bp = np.eye(2 * m)
            self.Bp[m:, m:] = X

    def solve(self, k: float, vectors: bool):
        m = self.m
        A = self.T.copy()
        A[m:, :m] = self.Z0 + k * self.Z1
        if self.method == "companion":
            return sla.eig(A, right=vectors, check_finite=False, overwrite_a=True)
        return sla.eig(A, self.Bp, right=vectors, check_finite=False, overwrite_a=True)


def aggregates(mdl: dict) -> dict:
    """The per-leg products L_i'X_i and the aggregates A_q, B_q, G_q, A_F of (2.10)."""
    A, L = mdl["A"], mdl["L"]
    Lt = tr(L)
    g = {x: mdl[x] for x in ("A", "L", "A0", "A_leg", "A_star", "G", "B0", "C", "B")}
    g.update(N=L.shape[0], Lt=Lt, LtA0=Lt @ mdl["A0"], LtB0=Lt @ mdl["B0"], LtG=Lt @ mdl["G"],
             LtC=Lt @ mdl["C"])
    g.update(Aq=A + (g["LtA0"] @ L).sum(0), Bq=(g["LtB0"] @ L).sum(0), Gq=(g["LtG"] @ L).sum(0),
             AF=A + (Lt @ mdl["A_star"]).sum(0))
    return g


def full_qep(mdl: dict, method: str = "companion", agg: Optional[dict] = None) -> "_AffineQep":
    """The full problem (1.6) in symmetric form (§3), K_s = K0 + k K1, ready per k."""
    g = agg if agg is not None else aggregates(mdl)
    N, L, A0, Al, As, G, B0, C, B = (g[x] for x in ("N", "L", "A0", "A_leg", "A_star", "G", "B0", "C", "B"))
    LtA0, LtB0, LtG, LtC, Aq, Bq, Gq = (g[x] for x in ("LtA0", "LtB0", "LtG", "LtC", "Aq", "Bq", "Gq"))
    Ms = _blocks(Aq, tr(As) - LtA0, As - A0 @ L, Al + A0)
    Ds = _blocks(Bq, -LtB0, -B0 @ L, B + B0)
    K0 = _blocks(Gq, -LtG, -G @ L, C + G)
    K1 = _blocks(np.zeros((6, 6)), -LtC, np.zeros((N, 3, 6)), C)
    return _AffineQep(Ms, Ds, K0, K1, None, method)


def numpy_degree_point(rho: float, h: float, gains=GAINS, stance=SIX) -> Optional[np.ndarray]:
    """The peer of a stability-degree-only map at one point: the model, then the 48 roots
    (eigenvalues only) per gain; None outside the workspace."""
    mdl = numpy_model(rho, h, stance)
    if mdl is None:
        return None
    q = full_qep(mdl)
    return np.array([-float(np.max(q.solve(float(k), False).real)) for k in gains])


class NumpyPoint:
    """Everything at one stance that does not depend on k; .gain(k) does the rest.
    method: "companion" (default, dgeev on the companion matrix) or "pencil" (QZ)."""

    def __init__(self, mdl: dict, ell: float = ELL, method: str = "companion"):
        g = aggregates(mdl)
        N, A0, Al, As, C, B = (g[x] for x in ("N", "A0", "A_leg", "A_star", "C", "B"))
        LtA0, LtC, Aq, Bq, Gq, AF = (g[x] for x in ("LtA0", "LtC", "Aq", "Bq", "Gq", "AF"))
        self.N = N
        self.full = full_qep(mdl, method, g)
        self.n = self.full.m
        # fast (2.4)/(2.5), C^1 = C, B^1 = B: 𝓝 = N0 + k N1
        m = 3 * N
        self.m = m
        U = (LtA0 - tr(As)).transpose(1, 0, 2).reshape(6, m)    # [U_1 .. U_N]
        V = LtC.transpose(1, 0, 2).reshape(6, m)                # [L_1'C_1 .. L_N'C_N]
        X = sla.cho_solve(sla.cho_factor(Aq, check_finite=False), U, check_finite=False)
        Lam = _blockdiag(A0 + Al) - U.T @ X
        Lam = 0.5 * (Lam + Lam.T)
        Mcal = _blockdiag(B)
        self.N0 = _blockdiag(C)
        self.N1 = self.N0 - X.T @ V
        cL = np.linalg.cholesky(Lam)
        self.fast = _AffineQep(Lam, Mcal, self.N0, self.N1, cL, method)
        self.fast_margins = _Margins(Lam, Mcal, cL, float(np.linalg.eigvalsh(B).min()))
        # slow (2.10), via (2.11) w = 1/z with S = diag(E3, E3/l)
        sd = np.array([1.0, 1.0, 1.0, 1 / ell, 1 / ell, 1 / ell])
        SS = sd[:, None] * sd[None, :]
        Gs, Bs, self.Aqs, self.AFs = Gq * SS, Bq * SS, Aq * SS, AF * SS
        cG = np.linalg.cholesky(Gs)
        self.slow = _AffineQep(Gs, Bs, self.Aqs, self.AFs, cG, method)
        self.slow_margins = _Margins(Gs, Bs, cG, float(np.linalg.eigvalsh(Bs)[0]))

    def full_part(self, k: float) -> dict:
        """All 48 roots (eigenvalues only) -> the stability degree."""
        z = self.full.solve(k, False)
        return {"stability_degree": -float(np.max(z.real))}

    def fast_part(self, k: float) -> dict:
        """The 36 roots w of (2.4) with eigenvectors -> degree, margins (2.7), exact test."""
        w, Vw = self.fast.solve(k, True)
        out = {"fast_degree": -float(np.max(w.real))}
        (out["fast_rho"], out["fast_rho_scalar"],
         out["fast_exact"]) = self.fast_margins(self.N0 + k * self.N1, Vw[:self.m])
        return out

    def slow_part(self, k: float) -> dict:
        """(2.11) in the l-scaled units: 12 roots w = 1/z with eigenvectors -> degree of
        (2.10) (finite z), margins (2.12), exact test."""
        ws, Vs = self.slow.solve(k, True)
        nz = ws != 0
        out = {"slow_degree": -float(np.max((1.0 / ws[nz]).real)) if np.any(nz) else np.nan}
        (out["slow_rho"], out["slow_rho_scalar"],
         out["slow_exact"]) = self.slow_margins(self.Aqs + k * self.AFs, Vs[:6])
        return out

    def gain(self, k: float) -> dict:
        return {**self.full_part(k), **self.fast_part(k), **self.slow_part(k)}


def numpy_point(rho: float, h: float, gains=GAINS, stance=SIX,
                method: str = "companion") -> Optional[dict]:
    """The peer at one grid point: {field: array over gains}, None outside the workspace."""
    mdl = numpy_model(rho, h, stance)
    if mdl is None:
        return None
    pt = NumpyPoint(mdl, method=method)
    per = [pt.gain(float(k)) for k in gains]
    return {f: np.array([float(d[f]) for d in per]) for f in FIELDS}


def grid(n_reach: int, n_depth: int) -> tuple[np.ndarray, np.ndarray]:
    """Reach from margin*l2 to l0 + l1 + l2, depth from margin*l2 to l1 + l2."""
    l0, l1, l2 = P["l0"], P["l1"], P["l2"]
    return (np.linspace(GRID_MARGIN * l2, l0 + l1 + l2, n_reach),
            np.linspace(GRID_MARGIN * l2, l1 + l2, n_depth))


# --------------------------------------------------------------------------- comparison


def rel_diff(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """|a - b| / max(|a|, |b|) elementwise; 0 where equal (incl. equal infinities), inf where one
    is NaN/inf and the other not."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    out = np.full(np.broadcast(a, b).shape, np.inf)
    same = (a == b) | (np.isnan(a) & np.isnan(b))
    fin = np.isfinite(a) & np.isfinite(b) & ~same
    den = np.maximum(np.abs(a), np.abs(b))
    out[same] = 0.0
    out[fin] = np.abs(a - b)[fin] / np.where(den[fin] > 0, den[fin], 1.0)
    return out


def walker_model(mdl: dict) -> "hexapod.SmallMotionModel":
    legs = [hexapod.Leg(r=mdl["r"][i], A=mdl["A_leg"][i], A0=mdl["A0"][i],
                        A_star=mdl["A_star"][i], B=mdl["B"][i], B0=mdl["B0"][i], C=mdl["C"][i],
                        G=mdl["G"][i]) for i in range(mdl["r"].shape[0])]
    return hexapod.SmallMotionModel(mdl["A"], legs)


def walker_pieces(mdl: dict, gains) -> dict:
    """The same quantities from walker's existing per-model functions on the numpy model."""
    model = walker_model(mdl)
    out: dict = {f: [] for f in FIELDS}
    for k in gains:
        out["stability_degree"].append(hexapod.characteristic_roots(model, k).stability_degree)
        fm = hexapod.fast_metelitsyn(model, k)
        out["fast_degree"].append(-np.max(np.asarray(fm.roots).real))
        out["fast_rho"].append(fm.rho)
        out["fast_rho_scalar"].append(fm.rho_scalar)
        out["fast_exact"].append(float(fm.exact_condition))
        z = np.asarray(hexapod.slow_reduced(model, k).roots)
        z = z[np.isfinite(z)]
        out["slow_degree"].append(-np.max(z.real))
        sm = hexapod.slow_metelitsyn(model, k, ELL)
        out["slow_rho"].append(sm.rho)
        out["slow_rho_scalar"].append(sm.rho_scalar)
        out["slow_exact"].append(float(sm.exact_condition))
    return {f: np.array(v, dtype=float) for f, v in out.items()}


def diff_table(pairs: list[tuple[dict, dict]], out: list[str], what: str,
               fields=FIELDS) -> None:
    out.append(f"| quantity | max rel. diff ({what}) | median rel. diff | values |")
    out.append("|---|---:|---:|---|")
    for f in fields:
        a = np.concatenate([p[f] for p, _ in pairs])
        b = np.concatenate([q[f] for _, q in pairs])
        if f.endswith("exact"):
            out.append(f"| {f} | {int(np.sum(a != b))} of {a.size} differ | | "
                       f"{int(np.sum(b == 1))} true |")
            continue
        r = rel_diff(a, b)
        fin = b[np.isfinite(b)]
        rng = f"{fin.min():.3g} .. {fin.max():.3g}" if fin.size else "-"
        out.append(f"| {f} | {np.max(r):.1e} | {np.median(r):.1e} | {rng} |")


# --------------------------------------------------------------------------- main


def numpy_only(args, out: list[str]) -> None:
    stances = [(0.2, 0.15), (0.15, 0.1), (0.25, 0.12), (0.3, 0.05), (0.12, 0.2)]
    out.append("# numpy/scipy peer of walker.hexapod.stability_map (standalone)")
    out.append("")
    out.extend(environment(args.blas_threads, f", scipy {scipy.__version__}"))
    out.append(f"- six-leg MSU machine, gains {', '.join(f'{k:g}' for k in GAINS)}, "
               f"l = l_d = {ELL:g} m; times: median of {args.repeat} repeats")
    out.append("")
    out.append("| roots by | stance (rho, h) [m] | numpy_point (4 gains) | model build | "
               "k-independent setup | per gain (k = 160): 48 roots | fast (2.4)+(2.7) | "
               "slow (2.10)+(2.12) |")
    out.append("|---|---|---:|---:|---:|---:|---:|---:|")
    pairs = []
    tot: dict = {}
    for method in args.methods:
        for rho, h in stances:
            mdl = numpy_model(rho, h)
            pt = NumpyPoint(mdl, method=method)
            kw = dict(repeat=args.repeat, min_time=0.1)
            t_all = median_time(lambda: numpy_point(rho, h, method=method), repeat=args.repeat)
            t_build = median_time(lambda: numpy_model(rho, h), **kw)
            t_prep = median_time(lambda: NumpyPoint(mdl, method=method), **kw)
            t_full = median_time(lambda: pt.full_part(160.0), **kw)
            t_fast = median_time(lambda: pt.fast_part(160.0), **kw)
            t_slow = median_time(lambda: pt.slow_part(160.0), **kw)
            tot.setdefault(method, []).append(t_all)
            out.append(f"| {PEER_LABEL[method]} | ({rho:g}, {h:g}) | {fmt(t_all)} | "
                       f"{fmt(t_build)} | {fmt(t_prep)} | {fmt(t_full)} | {fmt(t_fast)} | "
                       f"{fmt(t_slow)} |")
            pairs.append((numpy_point(rho, h, method=method), walker_pieces(mdl, GAINS)))
    out.append("")
    reach, depth = grid(60, 60)
    n_in = sum(in_workspace(r, h) for r in reach for h in depth)
    for method, ts in tot.items():
        out.append(f"- {PEER_LABEL[method]}: mean numpy_point time per workspace point (4 gains) "
                   f"{fmt(float(np.mean(ts)))}; × {n_in} workspace points of the 60 × 60 grid "
                   f"≈ {fmt(float(np.mean(ts)) * n_in)} for the whole map.")
    out.append("")
    out.append("Check of the peer against walker's existing functions (characteristic_roots, "
               "fast_metelitsyn, slow_reduced, slow_metelitsyn) on the numpy-built models, "
               f"{len(stances)} stances x {len(GAINS)} gains x {len(args.methods)} "
               f"linearisation(s):")
    out.append("")
    diff_table(pairs, out, "numpy vs walker per-model")
    skipped = numpy_point(0.5, 0.2) is None and numpy_point(0.075, 0.0) is None
    out.append("")
    out.append(f"Points outside the workspace ((0.5, 0.2), (0.075, 0)) skipped: "
               f"{'yes' if skipped else 'NO'}.")


def main(argv: Optional[list[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--grid", type=int, default=60, help="grid points per axis (default 60)")
    ap.add_argument("--sample", type=int, default=200,
                    help="workspace points the numpy peer is timed on (default 200)")
    ap.add_argument("--numpy-full", action="store_true",
                    help="run the numpy peer on the whole map instead of a subsample")
    ap.add_argument("--numpy-only", action="store_true",
                    help="only time and check the numpy peer on a few stances")
    ap.add_argument("--repeat", type=int, default=3, help="timeit repeats (median reported)")
    ap.add_argument("--blas-threads", choices=["1", "default"], default="1",
                    help="limit BLAS/LAPACK threads of the numpy peer in-process (default 1: "
                         "the single-threaded comparison)")
    ap.add_argument("--peer", choices=["companion", "pencil", "both"], default="companion",
                    help="the peer's linearisation: scipy.linalg.eig on the companion matrix "
                         "(default, dgeev), on the pencil (QZ), or both (the targets use the "
                         "first)")
    ap.add_argument("--out", metavar="FILE", help="also write the markdown report here")
    args = ap.parse_args(argv)
    args.methods = ["companion", "pencil"] if args.peer == "both" else [args.peer]

    out: list[str] = []
    t_start = time.perf_counter()
    with blas_limiter(args.blas_threads):
        if args.numpy_only:
            numpy_only(args, out)
            out.append("")
            out.append(f"Total: {time.perf_counter() - t_start:.1f} s.")
            emit(out, args.out)
            return 0
        if not hasattr(hexapod, "stability_map") or not hasattr(hexapod, "msu_hexapod"):
            print("bench_hexapod_map: walker.hexapod.stability_map / msu_hexapod are not in this "
                  "build of walker (binding pending); nothing to compare. Run with --numpy-only "
                  "to time the numpy/scipy peer alone.")
            return 0
        machine = hexapod.msu_hexapod()
        reach, depth = grid(args.grid, args.grid)
        G = len(GAINS)

        def run(threads: int):
            return hexapod.stability_map(machine, reach, depth, gains=list(GAINS),
                                         stance_legs=None, threads=threads, length_unit=None,
                                         progress=None)

        load0 = os.getloadavg()
        res1 = run(1)
        res2 = run(2)
        t_w1 = median_time(lambda: run(1), repeat=args.repeat)
        t_w2 = median_time(lambda: run(2), repeat=args.repeat)

        shape = (G, len(depth), len(reach))
        bad = [f for f in FIELDS if hasattr(res1, f) and np.shape(getattr(res1, f)) != shape]
        if bad or np.shape(res1.workspace) != shape[1:]:
            print(f"bench_hexapod_map: unexpected result shapes (want {shape} and {shape[1:]}): "
                  + ", ".join(f"{f} {np.shape(getattr(res1, f))}" for f in bad + ["workspace"]))
            return 1
        ws = np.asarray(res1.workspace)
        mask = np.array([[in_workspace(r, h) for r in reach] for h in depth])
        inside = np.argwhere(mask)                    # (i = depth, j = reach)
        n_in, n_all = len(inside), mask.size
        bitwise = all(np.array_equal(np.asarray(getattr(res1, f)), np.asarray(getattr(res2, f)),
                                     equal_nan=True)
                      for f in FIELDS + ("workspace",) if hasattr(res1, f))

        # the numpy peer: a spread subsample (or everything), scaled per point
        if args.numpy_full or args.sample >= n_in:
            sample = inside
        else:
            sample = inside[np.linspace(0, n_in - 1, args.sample).round().astype(int)]
        outside = np.argwhere(~mask)
        peer: dict = {}   # method -> (per point, whole map, results at the sample)
        for method in args.methods:
            results: dict = {}

            def peer_sample() -> None:
                for i, j in sample:
                    results[(i, j)] = numpy_point(reach[j], depth[i], method=method)

            def peer_outside() -> None:
                for i, j in outside:
                    numpy_point(reach[j], depth[i], method=method)

            t_ns = median_time(peer_sample, repeat=1 if args.numpy_full else args.repeat,
                               min_time=0.0)
            t_no = median_time(peer_outside, repeat=args.repeat) if len(outside) else 0.0
            peer[method] = (t_ns / len(sample), t_ns / len(sample) * n_in + t_no, results)
        t_np_point, t_np_map, results = peer[args.methods[0]]

        # the stability degree alone: walker outputs=["stability_degree"] against the peer that
        # builds the model and solves only the 48 roots per gain (same sample, scaled)
        def run_degree(threads: int):
            return hexapod.stability_map(machine, reach, depth, gains=list(GAINS), threads=threads,
                                         outputs=["stability_degree"])

        deg1 = run_degree(1)
        t_d1 = median_time(lambda: run_degree(1), repeat=args.repeat)
        deg_results: dict = {}

        def peer_degree_sample() -> None:
            for i, j in sample:
                deg_results[(i, j)] = numpy_degree_point(reach[j], depth[i])

        def peer_degree_outside() -> None:
            for i, j in outside:
                numpy_degree_point(reach[j], depth[i])

        t_dns = median_time(peer_degree_sample, repeat=1 if args.numpy_full else args.repeat,
                            min_time=0.0)
        t_dno = median_time(peer_degree_outside, repeat=args.repeat) if len(outside) else 0.0
        t_np_deg_map = t_dns / len(sample) * n_in + t_dno
        deg_diff = max(float(np.max(np.abs(np.asarray(deg1.stability_degree)[:, i, j] - v)
                                    / (1 + np.abs(v)))) for (i, j), v in deg_results.items())
        deg_same = np.array_equal(np.asarray(deg1.stability_degree), np.asarray(res1.stability_degree),
                                  equal_nan=True)

        pairs = []
        for (i, j), d in results.items():
            wv = {f: np.asarray(getattr(res1, f), dtype=float)[:, i, j]
                  for f in FIELDS if hasattr(res1, f)}
            pairs.append(({f: d[f] for f in wv}, wv))
        present = [f for f in FIELDS if hasattr(res1, f)]

        out.append(f"# walker.hexapod.stability_map vs numpy/scipy: the {len(depth)} × "
                   f"{len(reach)} × {G} MSU map")
        out.append("")
        out.extend(environment(args.blas_threads, f", scipy {scipy.__version__}"))
        out.append(f"- load average before the walker runs: {load0[0]:.2f} {load0[1]:.2f} "
                   f"{load0[2]:.2f}")
        out.append(f"- map: six-leg MSU machine (§6-§7, knee up, shank model (a) "
                   f"c_a = c_l = 5e4, τ = {TAU:g} s), grid {len(depth)} depth × "
                   f"{len(reach)} reach "
                   f"(reach {reach[0]:.4g}..{reach[-1]:.4g} m, depth {depth[0]:.4g}.."
                   f"{depth[-1]:.4g} m), {n_in} of {n_all} points in the workspace, gains "
                   f"{', '.join(f'{k:g}' for k in GAINS)}, ℓ = l_d = {ELL:g} m "
                   f"(walker reports {getattr(res1, 'length_unit', float('nan')):g})")
        out.append("- per point: model build, all 48 roots, fast (2.4) + slow (2.10) reduced "
                   "problems, margins (2.7)/(2.12) in matrix and scalar form and the exact "
                   "per-eigenvector tests, for each gain")
        if len(sample) < n_in:
            out.append(f"- the numpy/scipy peer ran on {len(sample)} evenly spread workspace "
                       f"points (median of {args.repeat} passes) and on the {len(outside)} "
                       f"outside points (skipped, timed too); its whole-map time is that "
                       f"per-point time × {n_in} + the outside pass: an ESTIMATE (run with "
                       f"--numpy-full for the measured whole map)")
        else:
            out.append(f"- the numpy/scipy peer ran on every workspace point (one pass)")
        out.append(f"- walker: median of {args.repeat} runs of the whole map")
        out.append("")
        out.append("| computation | per workspace point | whole map |")
        out.append("|---|---:|---:|")
        out.append(f"| walker stability_map, threads=1 | {fmt(t_w1 / n_in)} | {fmt(t_w1)} |")
        out.append(f"| walker stability_map, threads=2 | {fmt(t_w2 / n_in)} | {fmt(t_w2)} |")
        est = " (estimate)" if len(sample) < n_in else ""
        for method, (tp, tm, _) in peer.items():
            out.append(f"| numpy/scipy peer, roots by {PEER_LABEL[method]}{est} | {fmt(tp)} | "
                       f"{fmt(tm)} |")
        out.append(f"| walker stability_map(outputs=['stability_degree']), threads=1 | "
                   f"{fmt(t_d1 / n_in)} | {fmt(t_d1)} |")
        out.append(f"| numpy/scipy peer, stability degree only (model + 48 eigenvalues per gain)"
                   f"{est} | {fmt(t_dns / len(sample))} | {fmt(t_np_deg_map)} |")
        out.append("")
        r1 = t_np_map / t_w1
        r2 = t_w1 / t_w2
        out.append("Targets (ratios measured in this run):")
        out.append("")
        out.append("| ratio | target | measured | met |")
        out.append("|---|---|---:|---|")
        out.append(f"| numpy/scipy peer ({args.methods[0]}) / walker threads=1 (whole map) "
                   f"| ≥ 10 | {r1:.2f} | "
                   f"{'yes' if r1 >= 10 else 'no'} |")
        out.append(f"| walker threads=1 / walker threads=2 | ≥ 1.8 | {r2:.2f} | "
                   f"{'yes' if r2 >= 1.8 else 'no'} |")
        r_deg = t_np_deg_map / t_d1
        out.append(f"| stability degree only: peer / walker threads=1 (whole map) | (none) | "
                   f"{r_deg:.2f} | |")
        out.append("")
        out.append(f"Stability degree only: walker's values equal the full map's bit for bit: "
                   f"{'yes' if deg_same else 'NO'}; against the peer's at the sample points: max "
                   f"rel. diff {deg_diff:.1e}. The full map costs {t_w1 / t_d1:.2f}x the "
                   f"degree-only map.")
        out.append("")
        mism = int(np.sum(ws != mask))
        out.append(f"Cross-check: workspace masks differ at {mism} of {n_all} points; "
                   f"threads=1 and threads=2 maps identical bit for bit: "
                   f"{'yes' if bitwise else 'NO'}; numpy vs walker at the {len(pairs)} sampled "
                   f"points × {G} gains, peer {args.methods[0]} (target ~1e-8 relative):")
        out.append("")
        if present:
            diff_table(pairs, out, "numpy vs walker map", present)
        missing = [f for f in FIELDS if f not in present]
        if missing:
            out.append("")
            out.append(f"(not in walker's result: {', '.join(missing)})")
        load1 = os.getloadavg()
        out.append("")
        out.append(f"peer / walker > 1 means walker is faster. Load average at the end: "
                   f"{load1[0]:.2f} {load1[1]:.2f} {load1[2]:.2f} ({os.cpu_count()} logical "
                   f"CPUs). Total benchmark time: {time.perf_counter() - t_start:.1f} s.")
    emit(out, args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
