"""walker.linalg.quadratic_eigen against named references: scipy.linalg.eig (LAPACK QZ) on the
linearised pencil [[0, E], [-K, -D]] - z [[E, 0], [0, M]], numpy.roots on decoupled (diagonal)
problems, and eigenpair residuals / condition numbers computed in numpy from walker's own
eigenvectors (independent of the C++ formulas).
"""
from __future__ import annotations

import numpy as np
import pytest

import walker
from walker import linalg
from conftest import (EPS, match_roots, qep_backward_error, qep_condition, qep_residual,
                      random_spd, scipy_qep)

# --------------------------------------------------------------------------- problems


def random_qep(rng: np.random.Generator, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """General (non-symmetric) well-conditioned M (E + a small random part), random D, K."""
    M = np.eye(n) + 0.3 * rng.standard_normal((n, n)) / np.sqrt(n)
    D = rng.standard_normal((n, n))
    K = rng.standard_normal((n, n))
    return M, D, K


def stiff_qep(rng: np.random.Generator, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Badly scaled, stiff-leg shaped: masses ~ 10, damping ~ 1e3, stiffness C ~ 1e8 next to
    servo stiffness ~ 1e3 (eigenvalues spread over ~ 1e5 in modulus), slightly non-symmetric K
    (circulatory term) and damping."""
    M = random_spd(rng, n, 5.0, 4.0)
    D = random_spd(rng, n, 1e2, 30.0) + 10.0 * rng.standard_normal((n, n))
    Q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    kd = np.concatenate([1e8 * rng.uniform(0.5, 2.0, n // 2), 1e3 * rng.uniform(0.5, 2.0, n - n // 2)])
    K = (Q * kd) @ Q.T + 1e2 * rng.standard_normal((n, n))
    return M, D, K


def condition_scaled_tol(z: np.ndarray, kappa: np.ndarray, rel: float = 1e-9,
                         factor: float = 100.0) -> np.ndarray:
    """Per-root tolerance |z| max(rel, factor eps kappa): `rel` relative on well-conditioned
    roots, the first-order perturbation bound eps * kappa (relative condition number, both
    methods backward stable) otherwise."""
    return np.abs(z) * np.maximum(rel, factor * EPS * kappa)


def assert_matches_scipy(M, D, K, res, rel: float = 1e-9) -> None:
    ref = scipy_qep(M, D, K)
    z = np.asarray(res.values)
    got = match_roots(z, ref)
    kappa = qep_condition(M, D, K, z, np.asarray(res.right), np.asarray(res.left))
    err = np.abs(got - z)
    tol = condition_scaled_tol(z, kappa, rel)
    bad = err > tol
    assert not bad.any(), (
        f"n = {M.shape[0]}: {bad.sum()} roots differ from scipy: worst err "
        f"{err[bad].max():.3e}, tol {tol[bad][np.argmax(err[bad])]:.3e}, kappa "
        f"{kappa[bad][np.argmax(err[bad])]:.3e}")


# --------------------------------------------------------------------------- against scipy


@pytest.mark.parametrize("n", [3, 4, 6, 9, 12, 18, 24, 33, 48])
def test_eigenvalues_match_scipy_qz_on_random_problems(n: int) -> None:
    rng = np.random.default_rng(7000 + n)
    for _ in range(3):
        M, D, K = random_qep(rng, n)
        res = linalg.quadratic_eigen(M, D, K, eigenvectors=True, left_eigenvectors=True)
        assert res.values.shape == (2 * n,)
        assert_matches_scipy(M, D, K, res)


@pytest.mark.parametrize("n", [3, 6, 12, 24, 48])
def test_eigenvalues_match_scipy_qz_on_badly_scaled_stiff_problems(n: int) -> None:
    # reference: scipy QZ on the Fan-Lin-Van Dooren-scaled pencil (scaling done in numpy)
    rng = np.random.default_rng(7100 + n)
    for _ in range(3):
        M, D, K = stiff_qep(rng, n)
        res = linalg.quadratic_eigen(M, D, K, eigenvectors=True, left_eigenvectors=True)
        moduli = np.abs(res.values)
        assert moduli.max() / moduli.min() > 1e2  # really badly scaled
        assert_matches_scipy(M, D, K, res)


def test_unscaled_scipy_pencil_is_less_accurate_on_stiff_problems_and_walker_within_its_bound() -> None:
    # scipy.linalg.eig on the UNSCALED pencil: its eigenvalues differ from walker's by no more
    # than scipy's own backward error times the condition number (first-order bound), and
    # that backward error is far above walker's
    import scipy.linalg

    from conftest import qep_pencil

    rng = np.random.default_rng(7150)
    for n in (3, 12, 24):
        M, D, K = stiff_qep(rng, n)
        res = linalg.quadratic_eigen(M, D, K, eigenvectors=True, left_eigenvectors=True)
        z = np.asarray(res.values)
        w, V = scipy.linalg.eig(*qep_pencil(M, D, K))
        bw_scipy = qep_backward_error(M, D, K, w, V[:n])
        bw_walker = qep_backward_error(M, D, K, z, np.asarray(res.right))
        assert bw_walker.max() <= 1e-12 and bw_walker.max() < bw_scipy.max()
        got = match_roots(z, w)
        kappa = qep_condition(M, D, K, z, np.asarray(res.right), np.asarray(res.left))
        assert np.all(np.abs(got - z) <= 10 * (bw_scipy.max() + EPS) * kappa * np.abs(z))


@pytest.mark.parametrize("n", [3, 7, 16])
def test_eigenvalues_of_decoupled_problems_against_numpy_roots_of_the_scalar_quadratics(
        n: int) -> None:
    rng = np.random.default_rng(7200 + n)
    m = rng.uniform(0.5, 2.0, n)
    d = rng.uniform(-1.0, 3.0, n)
    k = rng.uniform(-2.0, 5.0, n)
    ref = np.concatenate([np.roots([m[i], d[i], k[i]]) for i in range(n)])
    for method in ("auto", "companion", "qz"):
        z = linalg.quadratic_eigen(np.diag(m), np.diag(d), np.diag(k), method=method).values
        got = match_roots(ref, z)
        assert np.all(np.abs(got - ref) <= 1e-12 * np.maximum(1.0, np.abs(ref))), method


# --------------------------------------------------------------------------- residuals


@pytest.mark.parametrize("n", [3, 5, 10, 24, 48])
def test_backward_errors_from_numpy_residuals_are_tiny_and_agree_with_the_reported_ones(
        n: int) -> None:
    rng = np.random.default_rng(7300 + n)
    for make in (random_qep, stiff_qep):
        M, D, K = make(rng, n)
        res = linalg.quadratic_eigen(M, D, K, eigenvectors=True, left_eigenvectors=True)
        z, X, Y = np.asarray(res.values), np.asarray(res.right), np.asarray(res.left)
        assert X.shape == (n, 2 * n) and Y.shape == (n, 2 * n)
        assert np.allclose(np.linalg.norm(X, axis=0), 1.0, atol=1e-12)
        bw2 = qep_backward_error(M, D, K, z, X, 2)
        bwf = qep_backward_error(M, D, K, z, X, "fro")
        assert bw2.max() <= 1e-12, (make.__name__, bw2.max())
        # the left eigenvectors: ||y^H Q(z)|| equally small
        nM, nD, nK = (np.linalg.norm(A, 2) for A in (M, D, K))
        az = np.abs(z)
        lbw = qep_residual(M, D, K, z, Y, side="left") / (
            (az * az * nM + az * nD + nK) * np.linalg.norm(Y, axis=0))
        assert lbw.max() <= 1e-12, (make.__name__, lbw.max())
        # the reported backward errors: same quantity, up to the rounding noise of a float64
        # residual (a few eps) and the choice of matrix norm (2-norm or Frobenius)
        rep = np.asarray(res.backward_error)
        assert rep.shape == (2 * n,)
        assert rep.max() <= 1e-12
        lo = np.minimum(bw2, bwf)
        hi = np.maximum(bw2, bwf)
        assert np.all(rep <= 2.0 * hi + 64 * EPS), (rep / hi).max()
        assert np.all(rep >= 0.5 * lo - 64 * EPS), (rep / lo).min()


def test_condition_numbers_agree_with_the_numpy_formula_on_walkers_eigenvectors() -> None:
    rng = np.random.default_rng(7400)
    for n in (3, 8, 20):
        for make in (random_qep, stiff_qep):
            M, D, K = make(rng, n)
            res = linalg.quadratic_eigen(M, D, K, eigenvectors=True, left_eigenvectors=True)
            z, X, Y = np.asarray(res.values), np.asarray(res.right), np.asarray(res.left)
            c2 = qep_condition(M, D, K, z, X, Y, 2)
            cf = qep_condition(M, D, K, z, X, Y, "fro")
            rep = np.asarray(res.condition)
            assert rep.shape == (2 * n,)
            assert np.all(rep >= 1.0 - 1e-9)  # kappa >= 1 always (relative condition number)
            ok = (np.abs(rep - c2) <= 1e-6 * c2) | (np.abs(rep - cf) <= 1e-6 * cf)
            assert ok.all(), (rep[~ok], c2[~ok], cf[~ok])


def test_condition_number_bounds_a_measured_eigenvalue_perturbation() -> None:
    # perturb K by eps_p * ||K|| * E (||E||_2 = 1): each (simple) eigenvalue moves by at most
    # ~ kappa * eps_p * |z| to first order (kappa relative, all three norms perturbed >= this)
    rng = np.random.default_rng(7450)
    n = 5
    M, D, K = random_qep(rng, n)
    res = linalg.quadratic_eigen(M, D, K, eigenvectors=True, left_eigenvectors=True)
    z = np.asarray(res.values)
    kappa = np.asarray(res.condition)
    E = rng.standard_normal((n, n))
    E /= np.linalg.norm(E, 2)
    ep = 1e-8
    zp = linalg.quadratic_eigen(M, D, K + ep * np.linalg.norm(K, 2) * E).values
    moved = np.abs(match_roots(z, zp) - z)
    assert np.all(moved <= 2.0 * kappa * ep * np.abs(z) + 1e-14), (moved / (kappa * ep * np.abs(z))).max()
    assert moved.max() > 0  # the perturbation did something (the check can fail)


# --------------------------------------------------------------------------- paths, order


@pytest.mark.parametrize("n", [3, 10, 24])
def test_companion_and_qz_paths_agree(n: int) -> None:
    rng = np.random.default_rng(7500 + n)
    for make in (random_qep, stiff_qep):
        M, D, K = make(rng, n)
        a = linalg.quadratic_eigen(M, D, K, method="companion", eigenvectors=True,
                                   left_eigenvectors=True)
        b = linalg.quadratic_eigen(M, D, K, method="qz")
        assert a.method == "companion" and b.method == "qz"
        z = np.asarray(a.values)
        got = match_roots(z, b.values)
        kappa = np.asarray(a.condition)
        tol = condition_scaled_tol(z, kappa, 1e-10)
        assert np.all(np.abs(got - z) <= tol), (np.abs(got - z) / tol).max()


def test_auto_takes_the_companion_path_for_well_conditioned_M_and_qz_for_singular_M() -> None:
    rng = np.random.default_rng(7600)
    M, D, K = random_qep(rng, 6)
    assert linalg.quadratic_eigen(M, D, K).method == "companion"
    M[:, 0] = 0.0
    M[0, :] = 0.0
    assert linalg.quadratic_eigen(M, D, K).method == "qz"


def test_values_sorted_real_part_descending_with_exact_conjugate_pairs() -> None:
    rng = np.random.default_rng(7700)
    for n in (3, 12, 30):
        M, D, K = random_qep(rng, n)
        for method in ("companion", "qz"):
            res = linalg.quadratic_eigen(M, D, K, method=method, eigenvectors=True)
            z = np.asarray(res.values)
            assert np.all(np.diff(z.real) <= 0)
            i = 0
            while i < len(z):
                if z[i].imag != 0:
                    assert z[i].imag > 0 and z[i + 1] == np.conj(z[i]), (method, z[i:i + 2])
                    # the paired eigenvectors are conjugate too (real problem)
                    assert np.allclose(res.right[:, i + 1], np.conj(res.right[:, i]), atol=1e-12)
                    i += 2
                else:
                    i += 1


def test_eigenvector_arrays_empty_unless_requested() -> None:
    rng = np.random.default_rng(7800)
    M, D, K = random_qep(rng, 4)
    res = linalg.quadratic_eigen(M, D, K)
    assert res.right.size == 0 and res.left.size == 0
    assert res.backward_error.size == 0 and res.condition.size == 0
    assert len(res) == 8
    res = linalg.quadratic_eigen(M, D, K, eigenvectors=True)
    assert res.right.shape == (4, 8) and res.backward_error.shape == (8,)
    assert res.left.size == 0 and res.condition.size == 0
    assert "QepResult" in repr(res)


def test_scaling_keeps_the_stiff_backward_error_at_rounding_level() -> None:
    # With Fan-Lin-Van Dooren scaling (the default) the backward error on the stiff-leg
    # problems stays <= 1e-12 (asserted); without it, it is reported for information only.
    rng = np.random.default_rng(7900)
    worst = {True: 0.0, False: 0.0}
    for _ in range(5):
        M, D, K = stiff_qep(rng, 24)
        for scale in (True, False):
            res = linalg.quadratic_eigen(M, D, K, eigenvectors=True, scale=scale)
            bw = qep_backward_error(M, D, K, np.asarray(res.values), np.asarray(res.right))
            worst[scale] = max(worst[scale], bw.max())
    print(f"stiff n=24 worst backward error: scaled {worst[True]:.2e}, unscaled {worst[False]:.2e}")
    assert worst[True] <= 1e-12


# --------------------------------------------------------------------------- singular M


@pytest.mark.parametrize("rank_deficiency", [1, 2, 3])
def test_singular_M_gives_infinite_eigenvalues_like_scipy(rank_deficiency: int) -> None:
    rng = np.random.default_rng(8000 + rank_deficiency)
    n = 6
    m = np.concatenate([rng.uniform(1.0, 3.0, n - rank_deficiency), np.zeros(rank_deficiency)])
    Q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    M = (Q * m) @ Q.T
    M = 0.5 * (M + M.T)
    D = random_spd(rng, n, 1.0, 5.0)
    K = random_spd(rng, n, 1.0, 5.0)
    res = linalg.quadratic_eigen(M, D, K)
    assert res.method == "qz"
    z = np.asarray(res.values)
    inf = ~np.isfinite(z)
    assert inf.sum() == rank_deficiency
    assert np.all(inf[-rank_deficiency:])  # placed last
    assert np.all(np.isinf(z[inf].real)) and np.all(z[inf].imag == 0)
    ref = scipy_qep(M, D, K)
    order = np.argsort(np.where(np.isfinite(ref), np.abs(ref), np.inf))
    ref_inf = ref[order[-rank_deficiency:]]
    # scipy's infinite eigenvalues: inf (beta = 0) or huge (beta at rounding level)
    assert np.all(~np.isfinite(ref_inf) | (np.abs(ref_inf) > 1e10))
    ref_fin = ref[order[:-rank_deficiency]]
    got = match_roots(ref_fin, z[~inf])
    assert np.all(np.abs(got - ref_fin) <= 1e-9 * np.maximum(1.0, np.abs(ref_fin)))


# --------------------------------------------------------------------------- bad input


@pytest.mark.parametrize("bad,name,exc", [
    (dict(M=np.eye(3), D=np.eye(4), K=np.eye(3)), "D", walker.DimensionError),
    (dict(M=np.eye(3), D=np.eye(3), K=np.ones((3, 2))), "K", walker.DimensionError),
    (dict(M=np.ones((2, 3)), D=np.eye(2), K=np.eye(2)), "M", walker.DimensionError),
    (dict(M=np.ones(3), D=np.eye(3), K=np.eye(3)), "M", walker.DimensionError),
    (dict(M=np.eye(3), D=np.eye(3)[None], K=np.eye(3)), "D", walker.DimensionError),
    (dict(M=np.eye(3), D=np.eye(3), K=np.diag([1.0, np.nan, 1.0])), "K",
     walker.InvalidArgumentError),
    (dict(M=np.diag([1.0, np.inf, 1.0]), D=np.eye(3), K=np.eye(3)), "M",
     walker.InvalidArgumentError),
    (dict(M=np.eye(3), D=np.full((3, 3), -np.inf), K=np.eye(3)), "D",
     walker.InvalidArgumentError),
    (dict(M=np.eye(3), D=np.eye(3) * 1j, K=np.eye(3)), "D", walker.InvalidArgumentError),
    (dict(M=[[1.0, 2.0], [3.0]], D=np.eye(2), K=np.eye(2)), "M", walker.InvalidArgumentError),
    (dict(M=np.zeros((0, 0)), D=np.zeros((0, 0)), K=np.zeros((0, 0))), "M",
     walker.InvalidArgumentError),
])
def test_bad_input_raises_naming_the_argument(bad: dict, name: str, exc: type) -> None:
    with pytest.raises(exc, match=f"'{name}'") as info:
        linalg.quadratic_eigen(bad["M"], bad["D"], bad["K"])
    assert isinstance(info.value, ValueError)
    assert "quadratic_eigen" in str(info.value)


def test_unknown_method_raises_naming_method() -> None:
    with pytest.raises(walker.InvalidArgumentError, match="'method'"):
        linalg.quadratic_eigen(np.eye(2), np.eye(2), np.eye(2), method="arnoldi")


def test_array_likes_and_integer_dtypes_are_accepted() -> None:
    z = linalg.quadratic_eigen([[1, 0], [0, 1]], [[0, 0], [0, 0]], [[4, 0], [0, 9]]).values
    assert np.allclose(sorted(z, key=lambda w: (w.imag)), [-3j, -2j, 2j, 3j], atol=1e-14)


# --------------------------------------------------------------------------- the reusable solver


def test_quadratic_eigen_solver_sweep_equals_independent_quadratic_eigen_calls() -> None:
    rng = np.random.default_rng(8100)
    n = 12
    M, D, K0 = random_qep(rng, n)
    K1 = rng.standard_normal((n, n))
    solver = linalg.QuadraticEigenSolver(n)
    solver.set_mass_damping(M, D)
    assert solver.size == n and solver.mass_rcond > 1e-3
    for k in (0.0, 0.5, 3.0, 40.0):
        a = solver.compute_affine(K0, K1, k)
        b = solver.compute_stiffness(K0 + k * K1)
        c = linalg.quadratic_eigen(M, D, K0 + k * K1)
        # same data, same algorithm: the same roots (bit-identical for the stiffness call)
        assert np.array_equal(b.values, c.values)
        assert np.allclose(a.values, c.values, rtol=1e-12, atol=0)
        assert np.allclose(match_roots(a.values, scipy_qep(M, D, K0 + k * K1)),
                           a.values, rtol=1e-9)
    d = solver.compute(M, D, K0, eigenvectors=True)
    assert d.right.shape == (n, 2 * n)
    with pytest.raises(walker.DimensionError, match="'K1'"):
        solver.compute_affine(K0, np.eye(3), 1.0)


def test_quadratic_eigen_solver_shared_by_threads_gives_the_serial_results() -> None:
    from concurrent.futures import ThreadPoolExecutor

    rng = np.random.default_rng(8200)
    n = 10
    M, D, K0 = random_qep(rng, n)
    K1 = rng.standard_normal((n, n))
    solver = linalg.QuadraticEigenSolver(n)
    solver.set_mass_damping(M, D)
    ks = np.linspace(0, 10, 64)
    serial = [np.array(solver.compute_affine(K0, K1, float(k)).values) for k in ks]
    with ThreadPoolExecutor(8) as ex:
        threaded = list(ex.map(lambda k: np.array(solver.compute_affine(K0, K1, float(k)).values), ks))
    for a, b in zip(serial, threaded):
        assert np.array_equal(a, b)
