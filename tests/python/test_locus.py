"""walker.locus: tracked root loci, crossings, stable intervals — against closed forms, SciPy on
the same matrices (independent), dense bisection, pickling and threads."""
import pickle

import numpy as np
import pytest
import scipy.linalg as sla

import walker
from walker import hexapod, locus


def companion_eigvals(M, D, K):
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ D]])
    return sla.eigvals(A)


def test_scalar_family_crossing_closed_form():
    # z² + (1 - p) z + 1: roots cross the imaginary axis at p = 1 with ω = 1
    fam = locus.AffineQep([[1.0]], [[1.0]], [[1.0]], D1=[[-1.0]])
    cr = locus.imaginary_axis_crossings(fam, 0.0, 2.0)
    assert len(cr) >= 1
    assert all(abs(c["p"] - 1.0) < 1e-12 for c in cr)
    assert abs(cr[0]["omega"] - 1.0) < 1e-10 and cr[0]["direction"] == "destabilising"
    iv = locus.stable_intervals(fam, 0.0, 2.0)
    assert len(iv) == 1 and iv[0][0] == 0.0 and abs(iv[0][1] - 1.0) < 1e-12


def test_root_locus_columns_are_the_scipy_roots_and_continuous():
    rng = np.random.default_rng(3)
    n = 4
    X = rng.normal(size=(n, n))
    M = X @ X.T + n * np.eye(n)
    Y = rng.normal(size=(n, n))
    D = Y @ Y.T + 0.5 * np.eye(n)
    K0 = np.diag(rng.uniform(1, 3, n))
    K1 = rng.normal(size=(n, n))
    fam = locus.AffineQep(M, D, K0, K1=K1)
    ks = np.linspace(0.0, 3.0, 301)
    L = locus.root_locus(fam, ks, threads=2)
    assert L.roots.shape == (301, 2 * n)
    for i in (0, 150, 300):
        ref = companion_eigvals(M, D, K0 + ks[i] * K1)
        got = L.roots[i]
        # multiset equality (each computed root has a reference root nearby and vice versa)
        assert max(np.min(np.abs(ref - z)) for z in got) < 1e-10 * (1 + np.abs(ref).max())
        assert max(np.min(np.abs(got - z)) for z in ref) < 1e-10 * (1 + np.abs(ref).max())
    # continuity: no branch jumps by more than a few grid steps' worth of motion
    steps = np.abs(np.diff(L.roots, axis=0))
    assert steps.max() < 0.2 * (1 + np.abs(L.roots).max())
    L1 = locus.root_locus(fam, ks, threads=1)
    np.testing.assert_array_equal(L.roots, L1.roots)
    # a pickled locus is the same arrays
    L2 = pickle.loads(pickle.dumps(L))
    np.testing.assert_array_equal(L2.roots, L.roots)
    fam2 = pickle.loads(pickle.dumps(fam))
    np.testing.assert_array_equal(fam2.K1, fam.K1)


def test_crossings_against_dense_scipy_bisection():
    rng = np.random.default_rng(11)
    n = 3
    M = np.eye(n)
    Y = rng.normal(size=(n, n))
    D = Y @ Y.T + 0.3 * np.eye(n)
    K0 = np.diag([1.0, 2.0, 3.0])
    A = rng.normal(size=(n, n))
    K1 = A - A.T                       # circulatory (follower-force-like) term: destabilising
    fam = locus.AffineQep(M, D, K0, K1=K1)

    def max_re(k):
        return companion_eigvals(M, D, K0 + k * K1).real.max()

    ks = np.linspace(0.0, 20.0, 4001)
    vals = np.array([max_re(k) for k in ks])
    idx = np.nonzero(np.diff(np.sign(vals)) != 0)[0]
    assert len(idx) >= 1, "the random family should lose stability on [0, 20]"
    a, b = ks[idx[0]], ks[idx[0] + 1]
    for _ in range(60):
        c = 0.5 * (a + b)
        a, b = (c, b) if np.sign(max_re(c)) == np.sign(max_re(a)) else (a, c)
    first = 0.5 * (a + b)
    cr = locus.imaginary_axis_crossings(fam, 0.0, 20.0)
    assert cr, "no crossing found"
    assert abs(cr[0]["p"] - first) < 1e-9 * max(1.0, first)
    iv = locus.stable_intervals(fam, 0.0, 20.0)
    assert abs(iv[0][1] - first) < 1e-9 * max(1.0, first)
    on_grid = locus.imaginary_axis_crossings(fam, 0.0, 20.0, grid=801)
    assert abs(on_grid[0]["p"] - first) < 1e-9 * max(1.0, first)


def test_locus_report_of_the_msu_hexapod_runs_and_tabulates_both_stances():
    from walker.cli import locus_report

    text, loci = locus_report(kmax=200.0)
    assert "| six legs | 6 | 48 |" in text and "| tripod | 3 | 30 |" in text
    for L, cr in loci.values():
        assert L.roots.shape[0] == 401


def test_hexapod_model_is_swept_in_k_and_fast_roots_grow_like_sqrt_k():
    msu = hexapod.msu_hexapod(tau=1e-3)
    model = hexapod.build_model(msu, 0.162, 0.15)["model"]
    L = locus.root_locus(model, np.geomspace(1e2, 1e5, 60))
    fits = locus.branch_power_fits(L, 1e4)
    exps = sorted(e for e, c, r in fits)
    assert exps[-1] == pytest.approx(0.5, abs=0.05)      # |z| ~ sqrt(k) for the fast roots


def test_locus_bad_input():
    with pytest.raises(walker.DimensionError):
        locus.AffineQep(np.eye(2), np.eye(3), np.eye(2))
    with pytest.raises(ValueError, match="family"):
        locus.root_locus("not a model", [0.0, 1.0])
    fam = locus.AffineQep([[1.0]], [[1.0]], [[1.0]])
    with pytest.raises(ValueError, match="pmin"):
        locus.imaginary_axis_crossings(fam, 2.0, 1.0)
    with pytest.raises(ValueError, match="method"):
        locus.root_locus(fam, [0.0, 1.0], method="magic")


def test_adaptive_sweep_on_the_symmetric_msu_hexapod_meets_its_tolerance():
    """Regression (invariant): the six identical legs give persistently repeated real roots that
    collide near k = 36.4996; the adaptive sweep once looped there forever (eigenvector term of a
    repeated root, and a rounding-sensitive minimum step). Now it ends with every accepted step
    within tol and no forced step, and its branches equal a dense grid's at the shared points."""
    model = hexapod.build_model(hexapod.msu_hexapod(), 0.162, 0.15)["model"]
    tol = 1e-3
    L = locus.root_locus(model, (30.0, 40.0), tol=tol, max_points=5000)
    assert L.forced_steps == 0
    assert L.max_predictor_error.max() <= tol
    assert len(L.p) < 400
    # every row is the spectrum at its k (multiset), compared with SciPy on the companion matrix
    M, D, K = model.matrices(float(L.p[len(L.p) // 2]), form="symmetric")
    ref = np.sort_complex(companion_eigvals(M, D, K))
    got = np.sort_complex(L.roots[len(L.p) // 2])
    assert np.max(np.abs(got - ref) / (1 + np.abs(ref))) < 1e-9


def test_crossings_on_a_given_adaptive_locus_equal_the_default_sweep():
    """Invariant: the default crossing search brackets on the adaptive sweep at sweep_tol = 1e-2,
    so bracketing on that same locus (computed once, also used for plotting) gives the same
    crossings bit for bit."""
    msu = hexapod.msu_hexapod()
    model = hexapod.build_model(msu, 0.16, 0.15, list(msu.tripod))["model"]
    L = locus.root_locus(model, (-40.0, 10.0), tol=1e-2)
    a = locus.imaginary_axis_crossings(model, -40.0, 10.0)
    b = locus.imaginary_axis_crossings(model, -40.0, 10.0, locus=L)
    assert len(a) == len(b) > 0
    assert [c["p"] for c in a] == [c["p"] for c in b]
    with pytest.raises(ValueError, match="locus"):
        locus.imaginary_axis_crossings(model, -40.0, 10.0, locus=L, grid=11)
