"""Property-based tests of walker.locus (hypothesis; machinery in test_properties_common.py).

Oracles: every row of a root locus is, as a multiset, the eigenvalues of the same QEP at that
parameter from walker.linalg.quadratic_eigen (an independent call per point); every reported
imaginary-axis crossing has an eigenvalue on the axis at its p (quadratic_eigen again); the
midpoint of every stable interval is stable; the batch and executor paths return what the
per-family calls return; stance_boundaries' boundaries are crossings and lie on the right side
of k_ref.
"""
from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
from hypothesis import strategies as st

import walker
from conftest import match_roots
from test_properties_common import (Call, Entry, calls, floats, garbage, layout, matrices, opt, property_test,
                                    spd)
from walker import hexapod, linalg, locus

MSU = hexapod.msu_hexapod()
EXECUTOR = ThreadPoolExecutor(2)


@st.composite
def families(draw):
    n = draw(st.integers(1, 3))
    M0 = draw(spd(n))
    D0 = draw(spd(n, 0.01, 1.0))
    K0 = draw(spd(n, 0.5, 10.0))
    kw = {}
    for name, strat in (("M1", matrices(n, lo=-0.1, hi=0.1).map(lambda X: 0.5 * (X + X.T))),
                        ("D1", matrices(n, lo=-1.0, hi=1.0)), ("K1", matrices(n))):
        if draw(st.booleans()):
            kw[name] = draw(layout(strat.example() if False else draw(strat)))
    return locus.AffineQep(draw(layout(M0)), draw(layout(D0)), draw(layout(K0)), **kw)


def _Q(f, p):
    return f.M0 + p * f.M1, f.D0 + p * f.D1, f.K0 + p * f.K1


def _finite_ps(ps):
    return np.atleast_1d(np.asarray(ps, dtype=float))


def check_locus(L, call: Call) -> None:
    f = call.args[0]
    ps = L.p
    if "tol" not in call.kwargs:
        np.testing.assert_array_equal(ps, _finite_ps(call.args[1]))
    assert L.roots.shape[0] == len(ps)
    for j in range(0, len(ps), max(1, len(ps) // 3)):
        ref = linalg.quadratic_eigen(*_Q(f, ps[j])).values
        fin = np.isfinite(ref)
        z = L.roots[j]
        if np.all(fin) and np.all(np.isfinite(z)):
            m = match_roots(ref, z)
            assert np.all(np.abs(m - ref) <= 1e-7 * np.maximum(1.0, np.abs(ref))), (ps[j], z, ref)


def check_crossings(cr, call: Call) -> None:
    f, pmin, pmax = call.args[:3]
    for c in cr:
        assert pmin - 1e-9 * max(1.0, abs(pmin)) <= c["p"] <= pmax + 1e-9 * max(1.0, abs(pmax)), c
        z = linalg.quadratic_eigen(*_Q(f, c["p"])).values
        z = z[np.isfinite(z)]
        scale = max(1.0, float(np.max(np.abs(z))))
        assert np.min(np.abs(z.real)) <= 1e-6 * scale, (c, z, [getattr(f, n).tolist() for n in ("M0", "D0", "K0", "M1", "D1", "K1")])
        assert c["direction"] in ("stabilising", "destabilising", "touching", "tangent") or c["direction"], c


def check_intervals(iv, call: Call) -> None:
    f = call.args[0]
    for a, b, _, _ in iv:
        assert a <= b
        if b - a > 1e-6 * max(1.0, abs(a)):
            z = linalg.quadratic_eigen(*_Q(f, 0.5 * (a + b))).values
            assert np.all(z.real < 0), (a, b, z)


def _power_fits(f, p_from):
    L = locus.root_locus(f, np.linspace(0.0, 100.0, 12))
    fits = locus.branch_power_fits(L, p_from)
    assert len(fits) == L.roots.shape[1]
    return fits


def _batch_vs_single(fams, pmin, pmax, which):
    if which == "crossings":
        a = locus.imaginary_axis_crossings_batch(fams, pmin, pmax, threads=2)
        b = [locus.imaginary_axis_crossings(f, pmin, pmax, threads=1) for f in fams]
        assert [[c["p"] for c in x] for x in a] == [[c["p"] for c in x] for x in b]
    else:
        ps = np.linspace(pmin, pmax, 6)
        a = locus.root_locus_batch(fams, ps, threads=2)
        b = [locus.root_locus(f, ps, threads=1) for f in fams]
        for x, y in zip(a, b):
            np.testing.assert_array_equal(x.roots, y.roots)
    return a


def _over(fams, pmin, pmax, which, use_executor, progress):
    seen = []
    prog = (lambda d, t: seen.append((d, t))) if progress else None
    ex = EXECUTOR if use_executor else None
    if which == "crossings":
        out = locus.crossings_over(fams, pmin, pmax, executor=ex, progress=prog)
        ref = locus.imaginary_axis_crossings_batch(fams, pmin, pmax)
        assert [[c["p"] for c in x] for x in out] == [[c["p"] for c in x] for x in ref]
    else:
        ps = np.linspace(pmin, pmax, 5)
        out = locus.loci_over(fams, ps, executor=ex, progress=prog)
        for x, y in zip(out, locus.root_locus_batch(fams, ps)):
            np.testing.assert_array_equal(x.roots, y.roots)
    if progress and len(fams):
        assert seen[-1] == (len(fams), len(fams))
    return out


def check_stance(sb, call: Call) -> None:
    machine, reaches, depths, kmin, kmax = call.args[:5]
    k_ref = call.kwargs.get("k_ref", 0.0)
    shape = (len(np.ravel(depths)), len(np.ravel(reaches)))
    assert sb.workspace.shape == sb.lower_boundary.shape == shape
    lo, up = sb.lower_boundary, sb.upper_boundary
    assert np.all(np.isnan(lo[~sb.workspace])) and np.all(sb.n_crossings[~sb.workspace] == -1)
    assert np.all((lo[np.isfinite(lo)] >= kmin) & (lo[np.isfinite(lo)] < k_ref))
    assert np.all((up[np.isfinite(up)] <= kmax) & (up[np.isfinite(up)] > k_ref))


# a 0-d array as the list of families: bare TypeError from pybind11 (bug, regression test below)
NO_0D = garbage().filter(lambda g: not (isinstance(g, np.ndarray) and g.ndim == 0))
_ps = st.one_of(st.lists(floats(-5.0, 5.0), min_size=1, max_size=6).map(sorted), st.just([0.0, 1.0, 2.0]))
_range = st.tuples(floats(-2.0, 0.0), floats(0.1, 5.0))
_LOCUS_NONFINITE = (r"result\.slope", r"result\.predictor_error", r"result\.max_predictor_error")

REGISTRY = {
    "walker.locus.AffineQep": Entry(lambda *a, **k: locus.AffineQep(*a, **k), st.integers(1, 3).flatmap(lambda n: calls(
        spd(n).flatmap(layout), matrices(n).flatmap(layout), matrices(n).flatmap(layout),
        M1=opt(matrices(n)), D1=opt(matrices(n)), K1=opt(matrices(n))))),
    "walker.locus.gain_family": Entry(locus.gain_family, calls(st.sampled_from([hexapod.build_model(MSU, 0.162, 0.1507)["model"]]))),
    "walker.locus.root_locus": Entry(locus.root_locus, calls(
        families(), _ps, vector_weight=opt(floats(0.0, 10.0)), method=opt(st.sampled_from(["auto", "qz", "companion", "x"])),
        vectors=opt(st.booleans()), threads=opt(st.integers(0, 2))), check_locus, nonfinite_ok=_LOCUS_NONFINITE),
    "walker.locus.root_locus.adaptive": Entry(locus.root_locus, calls(
        families(), _range, tol=st.sampled_from([1e-2, 1e-3]), max_points=opt(st.sampled_from([200000, 3]))),
        check_locus, nonfinite_ok=_LOCUS_NONFINITE, weight=0.5),
    "walker.locus.imaginary_axis_crossings": Entry(locus.imaginary_axis_crossings, families().flatmap(lambda f: _range.flatmap(
        lambda r: calls(st.just(f), st.just(r[0]), st.just(r[1]), crossing_rtol=opt(st.sampled_from([1e-12, 1e-6])),
                        grid=opt(st.sampled_from([16, 64])), threads=opt(st.integers(0, 2))))), check_crossings, weight=0.6),
    "walker.locus.stable_intervals": Entry(locus.stable_intervals, families().flatmap(lambda f: _range.flatmap(
        lambda r: calls(st.just(f), st.just(r[0]), st.just(r[1])))), check_intervals, weight=0.6),
    "walker.locus.branch_power_fits": Entry(_power_fits, calls(families(), floats(1.0, 90.0)), weight=0.5),
    "walker.locus.root_locus_batch": Entry(_batch_vs_single, calls(st.lists(families(), max_size=3), st.just(0.0), floats(0.5, 3.0),
                                                                   st.just("loci"), bad=NO_0D, corruptible=(0,)), weight=0.4,
                                           nonfinite_ok=(r"result\[\d+\]\.(slope|predictor_error|max_predictor_error)",)),
    "walker.locus.imaginary_axis_crossings_batch": Entry(_batch_vs_single, calls(st.lists(families(), max_size=3), st.just(0.0),
                                                                                 floats(0.5, 3.0), st.just("crossings"), bad=NO_0D,
                                                                                 corruptible=(0, 2)), weight=0.4),
    "walker.locus.crossings_over": Entry(_over, calls(st.lists(families(), max_size=3), st.just(0.0), floats(0.5, 3.0), st.just("crossings"),
                                                      st.booleans(), st.booleans(), corruptible=(0, 1, 2), bad=NO_0D), weight=0.3),
    "walker.locus.loci_over": Entry(_over, calls(st.lists(families(), max_size=3), st.just(0.0), floats(0.5, 3.0), st.just("loci"),
                                                 st.booleans(), st.booleans(), corruptible=(0,), bad=NO_0D), weight=0.3,
                                    nonfinite_ok=(r"result\[\d+\]\.(slope|predictor_error|max_predictor_error)",)),
    "walker.locus.stance_boundaries": Entry(locus.stance_boundaries, calls(
        st.just(MSU), st.sampled_from([[0.162], [0.5]]), st.sampled_from([[0.1507]]), st.just(0.0), st.sampled_from([50.0, 200.0]),
        k_ref=opt(st.sampled_from([0.0, 10.0]))), check_stance,
        nonfinite_ok=(r"result\.(lower|upper)_boundary",), weight=0.03,
        notes="NaN boundaries are documented (none in range / outside the workspace); check_stance checks where"),
}

RESULT_TYPES = {
    "walker.locus.RootLocus": "walker.locus.root_locus",
    "walker.locus.StanceBoundaries": "walker.locus.stance_boundaries",
}

test_property = property_test(REGISTRY)
_ = walker


# --------------------------------------------------------------------------- regression tests
import pytest  # noqa: E402


def test_regression_stance_boundaries_no_stance_in_workspace_is_all_outside():
    """Was: ValueError 'range() arg 3 must not be zero' (step = len(models) = 0); fixed in locus.py."""
    sb = locus.stance_boundaries(MSU, [0.5], [0.1507], 0.0, 50.0)
    assert not sb.workspace.any() and sb.n_crossings.tolist() == [[-1]] and np.isnan(sb.lower_boundary).all()


@pytest.mark.parametrize("fn", [lambda: locus.crossings_over(None, 0.0, 1.0), lambda: locus.loci_over(None, [0.0, 1.0])],
                         ids=["crossings_over", "loci_over"])
def test_regression_over_non_iterable_families_names_argument(fn):
    """Was: TypeError "'NoneType' object is not iterable" naming nothing; fixed in locus.py."""
    with pytest.raises(TypeError, match="families"):
        fn()


@pytest.mark.parametrize("bad", [dict(kmin=None), dict(kmax="x"), dict(k_ref=[1.0, 2.0])])
def test_regression_stance_boundaries_gain_wrong_type_names_argument(bad):
    """Was: numpy's TypeError "ufunc 'isfinite' not supported" naming nothing; fixed in locus.py."""
    kw = dict(kmin=0.0, kmax=50.0)
    kw.update(bad)
    k_ref = kw.pop("k_ref", 0.0)
    with pytest.raises(walker.InvalidArgumentError, match="kmin|kmax|k_ref"):
        locus.stance_boundaries(MSU, [0.162], [0.1507], kw["kmin"], kw["kmax"], k_ref=k_ref)


@pytest.mark.parametrize("fn", [lambda: locus.imaginary_axis_crossings_batch(np.array(np.nan), 0.0, 1.0),
                                lambda: locus.root_locus_batch(np.array(1.0), [0.0, 1.0])], ids=["crossings", "loci"])
def test_regression_batch_0d_array_names_argument(fn):
    with pytest.raises((TypeError, walker.InvalidArgumentError), match="families"):
        fn()


@pytest.mark.parametrize("grid", [16, 64, 256])
def test_regression_crossing_real_root_through_zero_refined(grid):
    """Was: AffineQep(M0=1.5, D0=0.01, K0=0.5, D1=-1, K1=-10) on [-2, 0.1]: the real root through 0 at p = 0.05
    (K(p) = 0, 2.5e-5 after a real-axis collision) reported at p = 0.062585 with grid=64, 0.050507 with grid=256 and
    missed with grid=16 (found by the fuzz profile); fixed in locus/crossings.hpp (wide grid steps with an event are
    swept again, the refinement predicts from the real end of a bracket with a collision)."""
    f = locus.AffineQep([[1.5]], [[0.01]], [[0.5]], M1=[[0.0]], D1=[[-1.0]], K1=[[-10.0]])
    ps = sorted(c["p"] for c in locus.imaginary_axis_crossings(f, -2.0, 0.1, grid=grid))
    # closed forms: the pair crosses at D(p) = 0 (p = 0.01), the real root at K(p) = 0 (p = 0.05)
    assert len(ps) == 2 and abs(ps[0] - 0.01) <= 1e-12 and abs(ps[1] - 0.05) <= 1e-12, ps


def test_regression_crossing_real_root_through_zero_2x2_coarse_grid():
    """Was: M0 = K0 = [[1.5, 1], [1, 1.5]], D0 = [[1.01, 1], [1, 1.01]], K1 = [[-10, 10], [10, 10]] on [-2, 0.1] with
    grid=16 reported the real crossing at p = 0.0999 instead of 0.043541 (found by the property tests); fixed with
    test_regression_crossing_real_root_through_zero_refined."""
    A = [[1.5, 1.0], [1.0, 1.5]]
    f = locus.AffineQep(A, [[1.01, 1.0], [1.0, 1.01]], A, K1=[[-10.0, 10.0], [10.0, 10.0]])
    ref = sorted(c["p"] for c in locus.imaginary_axis_crossings(f, -2.0, 0.1))
    got = sorted(c["p"] for c in locus.imaginary_axis_crossings(f, -2.0, 0.1, grid=16))
    assert any(abs(p - 0.043541) <= 1e-5 for p in ref), ref  # the reference finds the crossing
    assert len(got) == len(ref) and all(abs(a - b) <= 1e-10 * (1 + abs(b)) for a, b in zip(got, ref)), (got, ref)
