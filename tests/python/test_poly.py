"""walker.poly against named references: numpy.roots / polyval / polyder / polymul, exact
rational arithmetic (fractions.Fraction), closed forms, textbook Routh cases, and the
isotropic-leg quartic of hexapod.md §5.

Coefficients are highest degree first throughout (the walker.poly / numpy convention).
"""
from __future__ import annotations

import pickle
import threading
from concurrent.futures import ThreadPoolExecutor
from fractions import Fraction

import numpy as np
import pytest

import walker
from walker import hexapod, poly
from conftest import EPS, backward_error, match_roots, root_condition

# --------------------------------------------------------------------------- helpers


def random_poly(rng: np.random.Generator, degree: int) -> np.ndarray:
    """Random real polynomial with N(0, 1) coefficients (leading one bounded away from 0)."""
    c = rng.standard_normal(degree + 1)
    c[0] = np.sign(c[0]) * (0.5 + abs(c[0]))
    return c


def from_roots(r: np.ndarray, lead: float = 1.0) -> np.ndarray:
    """Real coefficients of lead * prod(z - r) (r closed under conjugation)."""
    c = np.poly(r)
    assert np.max(np.abs(c.imag)) <= 1e-12 * np.max(np.abs(c))
    return lead * c.real


def assert_roots_match(coeffs: np.ndarray, computed: np.ndarray, reference: np.ndarray,
                       factor: float = 100.0) -> None:
    """Multiset match, each root within factor * n * eps * condition (plus both methods'
    backward errors): the first-order perturbation bound for simple roots."""
    n = len(coeffs) - 1
    ref = np.asarray(reference, dtype=complex)
    got = match_roots(ref, computed)
    cond = root_condition(coeffs, ref)
    tol = factor * n * EPS * cond + 4 * EPS * np.maximum(1.0, np.abs(ref))
    err = np.abs(got - ref)
    bad = err > tol
    assert not bad.any(), (
        f"degree {n}: {bad.sum()} roots off; worst err {err[bad].max():.3e} vs tol "
        f"{tol[bad][np.argmax(err[bad])]:.3e}")


def hurwitz_matrix(c: np.ndarray) -> np.ndarray:
    """Hurwitz matrix of a0 z^n + a1 z^(n-1) + ... + an: H[i, j] = a_{2j - i + 1} (0-based)."""
    n = len(c) - 1
    H = np.zeros((n, n))
    for i in range(n):
        for j in range(n):
            k = 2 * j - i + 1
            if 0 <= k <= n:
                H[i, j] = c[k]
    return H


def numpy_stable(c: np.ndarray) -> bool:
    return bool(np.all(np.roots(c).real < 0))


SECTION4 = dict(m=16.0 / 6.0, m0=1e3, c=5e4, beta=50.0, beta0=3e4, gamma=1.5e5)
MN = 10.0

# --------------------------------------------------------------------------- roots


@pytest.mark.parametrize("degree", range(1, 61))
def test_roots_match_numpy_roots_random_degree_1_to_60(degree: int) -> None:
    rng = np.random.default_rng(1000 + degree)
    for _ in range(3):
        c = random_poly(rng, degree)
        z = poly.roots(c)
        assert z.shape == (degree,) and z.dtype == np.complex128
        assert_roots_match(c, z, np.roots(c))


@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5, 8, 12, 20, 30, 45, 60])
def test_roots_backward_error_within_horner_bound_and_not_worse_than_numpy(degree: int) -> None:
    """Per-root normwise backward error |p(z)|/sum|a_i||z|^i (evaluated in longdouble) is
    at most 2 n eps — the a-priori error bound gamma_2n of Horner's rule, the noise level
    below which no iteration can push the residual — and within 4x of numpy.roots'."""
    rng = np.random.default_rng(2000 + degree)
    for _ in range(5):
        c = random_poly(rng, degree)
        bw = backward_error(c, poly.roots(c))
        bw_np = backward_error(c, np.roots(c))
        assert bw.max() <= 2 * degree * EPS, (degree, bw.max() / EPS)
        assert bw.max() <= 4 * max(bw_np.max(), EPS), (bw.max() / EPS, bw_np.max() / EPS)


def test_roots_wilkinson_20_within_condition_bound_and_ordered() -> None:
    """Wilkinson's polynomial prod_{k=1}^{20} (z - k). Its float64 coefficients are rounded
    (up to 20! > 2^53), so root k can only be expected within ~eps * cond_k of k, with
    cond_k = sum|a_i| k^i / |p'(k)| (up to ~1e13 relative near k = 15)."""
    ks = np.arange(1, 21, dtype=float)
    c = np.poly(ks)
    z = poly.roots(c)
    # documented order: real part descending -> 20, 19, ..., 1 (all reached as real roots or
    # as a pair straddling the right integer)
    assert np.all(np.diff(z.real) <= 0)
    got = match_roots(ks, z)
    cond = root_condition(c, ks)
    err = np.abs(got - ks)
    assert np.all(err <= 50 * EPS * cond + 1e-12), np.max(err / (EPS * cond))
    err_np = np.abs(match_roots(ks, np.roots(c)) - ks)
    assert err.max() <= 10 * err_np.max() + 1e-12
    # the well-conditioned end (cond_1 ~ 1e3 relative) is accurate to near machine precision
    assert err[0] <= 1e-13


def test_roots_triple_root_accuracy_eps_cube_root() -> None:
    """(z - 1)^3 (z + 2): a triple root is only determined to ~eps^(1/3) (documented in
    walker.poly); the simple root to ~eps. The inclusion radii are honest: each covers the
    exact root, and the simple root's is small."""
    c = np.poly([1.0, 1.0, 1.0, -2.0])
    z, bound = poly.roots(c, return_error=True)
    assert abs(z[-1] - (-2.0)) <= 1e-14
    triple = z[:3]
    assert np.all(np.abs(triple - 1) <= 10 * EPS ** (1 / 3)), np.abs(triple - 1)
    assert np.all(np.abs(z - np.array([1, 1, 1, -2])) <= bound)
    assert bound[-1] <= 1e-13


def test_roots_clustered_roots_match_construction() -> None:
    """Five roots on a circle of radius 1e-2 around 1 plus three well-separated ones; each
    root within the first-order condition bound of its constructed value, and no worse than
    numpy.roots by more than 10x."""
    cluster = 1 + 1e-2 * np.exp(2j * np.pi * np.arange(5) / 5)
    ref = np.concatenate([cluster, [-3.0, 0.5 + 2j, 0.5 - 2j]])
    c = from_roots(ref)
    z = poly.roots(c)
    got = match_roots(ref, z)
    cond = root_condition(c, ref)
    err = np.abs(got - ref)
    assert np.all(err <= 100 * len(ref) * EPS * cond), np.max(err / (EPS * cond))
    err_np = np.abs(match_roots(ref, np.roots(c)) - ref)
    assert err.max() <= 10 * err_np.max() + 1e-14


@pytest.mark.parametrize("scale", [1e-200, 1e-100, 1e100, 1e200])
def test_roots_coefficient_scale_1e_pm200_match_unscaled_numpy(scale: float) -> None:
    rng = np.random.default_rng(3)
    for degree in (2, 4, 7, 15):
        c = random_poly(rng, degree)
        assert_roots_match(c, poly.roots(scale * c), np.roots(c))


@pytest.mark.parametrize("s", [1e-60, 1e-20, 1e20, 1e60])
def test_roots_root_scale_1e_pm60_match_construction(s: float) -> None:
    """Roots s * r of a polynomial whose coefficients span s^n: relative accuracy."""
    r = np.array([-1.0, -2.0, 0.5 + 1j, 0.5 - 1j, 3.0])
    c = np.poly(s * r).real
    z = poly.roots(c)
    got = match_roots(s * r, z)
    assert np.all(np.abs(got - s * r) <= 1e-12 * s * np.abs(r))


def test_roots_trailing_zeros_give_exact_zero_roots() -> None:
    c = [1.0, 2.0, 3.0, 0.0, 0.0, 0.0]
    z = poly.roots(c)
    assert z.shape == (5,)
    zeros = z[np.abs(z) < 1e-3]
    assert len(zeros) == 3
    assert np.all(zeros.real == 0) and np.all(zeros.imag == 0)
    assert_roots_match(np.array([1.0, 2.0, 3.0]), z[np.abs(z) >= 1e-3], np.roots([1, 2, 3]))
    r, bound = poly.roots(c, return_error=True)
    assert np.all(bound[np.abs(r) < 1e-3] == 0)


def test_roots_conjugate_pairs_exactly_conjugate_and_real_roots_exactly_real() -> None:
    rng = np.random.default_rng(4)
    for degree in range(1, 41):
        c = random_poly(rng, degree)
        z = poly.roots(c)
        i = 0
        while i < len(z):
            if z[i].imag == 0:
                i += 1
                continue
            assert z[i].imag > 0, (degree, i, z)
            assert i + 1 < len(z) and z[i + 1] == np.conj(z[i]), (degree, i, z)
            i += 2
        # as many real roots as numpy finds clearly off the axis
        n_real_np = np.sum(np.abs(np.roots(c).imag) <= 1e-8)
        assert np.sum(z.imag == 0) == n_real_np


def test_roots_order_real_part_descending_ties_abs_imag_ascending() -> None:
    rng = np.random.default_rng(5)
    cases = [random_poly(rng, d) for d in range(1, 31)]
    # exact ties: a real root and a pair with the same real part, a double real root
    cases.append(from_roots(np.array([-1.0, -1 + 2j, -1 - 2j, -1 + 1j, -1 - 1j, 3.0])))
    cases.append(np.poly([2.0, 2.0, -5.0]))
    for c in cases:
        z = poly.roots(c)
        re, aim = z.real, np.abs(z.imag)
        for i in range(len(z) - 1):
            assert re[i] >= re[i + 1] - 1e-12 * max(1, abs(re[i])), (i, z)
            if abs(re[i] - re[i + 1]) <= 1e-9 and z[i + 1] != np.conj(z[i]):
                assert aim[i] <= aim[i + 1] + 1e-9, (i, z)
    z = poly.roots(from_roots(np.array([-1.0, -1 + 2j, -1 - 2j, -1 + 1j, -1 - 1j, 3.0])))
    ref = np.array([3.0, -1.0, -1 + 1j, -1 - 1j, -1 + 2j, -1 - 2j])
    assert np.allclose(z, ref, rtol=0, atol=1e-6), z


def test_roots_return_error_bound_contains_numpy_root() -> None:
    """error_bound[i] is an inclusion radius: a root (numpy's, up to its own error) lies
    within it."""
    rng = np.random.default_rng(6)
    for degree in (3, 4, 10, 25):
        c = random_poly(rng, degree)
        z, bound = poly.roots(c, return_error=True)
        assert bound.shape == z.shape and bound.dtype == np.float64
        assert np.all(bound >= 0)
        ref = np.roots(c)
        got = match_roots(ref, z)
        bound_matched = match_bound(ref, z, bound)
        assert np.all(np.abs(got - ref) <= bound_matched + 1e3 * EPS * np.abs(ref))


def match_bound(ref: np.ndarray, z: np.ndarray, bound: np.ndarray) -> np.ndarray:
    perm = np.array([int(np.argmin(np.abs(z - g))) for g in match_roots(ref, z)])
    return bound[perm]


def test_roots_accepts_polynomial_and_lists_alike() -> None:
    c = [2.0, -3.0, 1.0]
    a = poly.roots(c)
    b = poly.roots(poly.Polynomial(c))
    d = poly.roots(np.array(c)[::-1][::-1])
    e = poly.roots(np.array([[2.0, -3.0, 1.0]])[0, :])
    f = poly.roots(np.array([2, -3, 1]))  # integer dtype is converted
    g = poly.roots(np.array([Fraction(2), Fraction(-3), Fraction(1)], dtype=object))
    h = poly.roots(np.array(c, dtype=np.float32))
    for x in (b, d, e, f, g, h):
        assert np.array_equal(a, x)
    assert np.allclose(a, [1.0, 0.5], rtol=0, atol=1e-15)
    # a non-contiguous view
    big = np.zeros(6)
    big[::2] = c
    assert np.array_equal(poly.roots(big[::2]), a)


def test_roots_strip_leading_zeros_drops_degree() -> None:
    z = poly.roots([0.0, 0.0, 1.0, 2.0], strip_leading_zeros=True)
    assert z.shape == (1,) and z[0] == -2.0
    p = poly.Polynomial([0.0, 1.0, -3.0, 2.0])  # a Polynomial may carry leading zeros
    with pytest.raises(walker.InvalidArgumentError, match=r"leading coefficient is zero"):
        poly.roots(p)
    assert np.array_equal(poly.roots(p, strip_leading_zeros=True), poly.roots(p.trimmed()))
    with pytest.raises(walker.InvalidArgumentError, match=r"roots: argument 'p': .*constant"):
        poly.roots([0.0, 3.0], strip_leading_zeros=True)


# --------------------------------------------------------------------------- Hurwitz / Routh


def test_is_hurwitz_and_rhp_count_agree_with_numpy_roots_1e4_random() -> None:
    """10^4 random polynomials of degree 1..10 (N(0,1) coefficients); reference: the number
    of numpy.roots with positive real part. Polynomials with a root within 1e-9 of the axis
    are ambiguous for both methods and are counted, not compared (there must be few)."""
    rng = np.random.default_rng(7)
    ambiguous = compared = 0
    for _ in range(10_000):
        d = int(rng.integers(1, 11))
        c = random_poly(rng, d)
        r = np.roots(c)
        if np.min(np.abs(r.real) / np.maximum(1.0, np.abs(r))) < 1e-9:
            ambiguous += 1
            continue
        compared += 1
        rhp = int(np.sum(r.real > 0))
        assert poly.count_right_half_plane(c) == rhp, (c, r)
        assert poly.is_hurwitz(c) == (rhp == 0), (c, r)
        rc = poly.routh_count(c)
        assert (rc.left, rc.imaginary, rc.right) == (d - rhp, 0, rhp), (c, r, rc)
    assert ambiguous <= 10 and compared >= 9990


def test_is_hurwitz_agrees_with_construction_roots_within_1e8_of_axis() -> None:
    """Polynomials built from roots whose real parts are +-delta, delta in [1e-8, 1e-6],
    plus other random roots: the sign of each real part is known by construction, and the
    coefficient rounding moves the roots by far less than 1e-8."""
    rng = np.random.default_rng(8)
    for _ in range(2000):
        n_pairs = int(rng.integers(1, 5))
        n_real = int(rng.integers(0, 3))
        delta = 10 ** rng.uniform(-8, -6, n_pairs) * rng.choice([-1.0, 1.0], n_pairs)
        omega = rng.uniform(0.3, 3.0, n_pairs)
        reals = -rng.uniform(0.2, 3.0, n_real) * rng.choice([-1.0, 1.0], n_real)
        r = np.concatenate([delta + 1j * omega, delta - 1j * omega, reals])
        c = from_roots(r, lead=float(rng.uniform(0.5, 2.0)))
        assert np.all(np.abs(np.sort_complex(np.roots(c)) - np.sort_complex(r)) < 1e-9 / 2)
        rhp = int(np.sum(r.real > 0))
        assert poly.count_right_half_plane(c) == rhp, (r, c)
        assert poly.is_hurwitz(c) == (rhp == 0), (r, c)


def test_routh_textbook_zero_pivot_z4_z3_2z2_2z_3_has_two_rhp_roots() -> None:
    c = [1.0, 1.0, 2.0, 2.0, 3.0]
    assert np.sum(np.roots(c).real > 0) == 2  # the reference itself
    rc = poly.routh_count(c)
    assert (rc.left, rc.imaginary, rc.right) == (2, 0, 2)
    assert rc.degenerate
    assert poly.count_right_half_plane(c) == 2
    assert not poly.is_hurwitz(c)


def test_routh_textbook_row_of_zeros_z5_z4_4z3_4z2_3z_3_imaginary_roots() -> None:
    """(z + 1)(z^2 + 1)(z^2 + 3): a row of zeros; four roots on the imaginary axis."""
    c = [1.0, 1.0, 4.0, 4.0, 3.0, 3.0]
    assert np.allclose(np.polymul([1, 1], np.polymul([1, 0, 1], [1, 0, 3])), c)
    rc = poly.routh_count(c)
    assert (rc.left, rc.imaginary, rc.right) == (1, 4, 0)
    assert rc.degenerate
    assert poly.count_right_half_plane(c) == 0
    assert not poly.is_hurwitz(c)


def test_routh_textbook_repeated_imaginary_z2_plus_1_squared() -> None:
    c = np.polymul([1.0, 0.0, 1.0], [1.0, 0.0, 1.0])
    rc = poly.routh_count(c)
    assert (rc.left, rc.imaginary, rc.right) == (0, 4, 0)
    assert rc.degenerate
    assert not poly.is_hurwitz(c)


def test_routh_textbook_root_at_origin_z_times_z_plus_1() -> None:
    c = [1.0, 1.0, 0.0]
    rc = poly.routh_count(c)
    assert (rc.left, rc.imaginary, rc.right) == (1, 1, 0)
    assert not poly.is_hurwitz(c)
    assert poly.count_right_half_plane(c) == 0


def test_routh_count_repr_and_fields() -> None:
    rc = poly.routh_count([1.0, 3.0, 2.0])
    assert (rc.left, rc.imaginary, rc.right, rc.degenerate) == (2, 0, 0, False)
    assert repr(rc) == "RouthCount(left=2, imaginary=0, right=0, degenerate=False)"


def test_is_hurwitz_negative_leading_coefficient_same_as_positive() -> None:
    for c in ([1.0, 3.0, 3.0, 1.0], [1.0, -1.0, 2.0], [2.0, 1.0, 1.0, 5.0]):
        c = np.array(c)
        assert poly.is_hurwitz(-c) == poly.is_hurwitz(c) == numpy_stable(c)
        assert poly.count_right_half_plane(-c) == poly.count_right_half_plane(c)


def test_routh_array_first_rows_are_the_coefficients_and_cubic_closed_form() -> None:
    """Routh array of a3 z^3 + a2 z^2 + a1 z + a0: rows [a3, a1], [a2, a0],
    [(a2 a1 - a3 a0)/a2, 0], [a0, 0]."""
    a3, a2, a1, a0 = 2.0, 3.0, 5.0, 7.0
    R = poly.routh_array([a3, a2, a1, a0])
    assert R.shape[0] == 4
    assert np.allclose(R[0, :2], [a3, a1]) and np.allclose(R[1, :2], [a2, a0])
    assert np.isclose(R[2, 0], (a2 * a1 - a3 * a0) / a2, rtol=1e-15)
    assert np.isclose(R[3, 0], a0, rtol=1e-15)


def test_hurwitz_minors_match_numpy_det_of_hurwitz_matrix() -> None:
    rng = np.random.default_rng(9)
    for d in range(1, 9):
        for _ in range(5):
            c = random_poly(rng, d)
            c *= np.sign(c[0])
            H = hurwitz_matrix(c)
            ref = np.array([np.linalg.det(H[:k, :k]) for k in range(1, d + 1)])
            got = poly.hurwitz_minors(c)
            assert got.shape == (d,)
            scale = np.array([np.prod(np.sort(np.abs(H[:k, :k]).sum(axis=0))) for k in
                              range(1, d + 1)])
            assert np.all(np.abs(got - ref) <= 1e-12 * scale), (c, got, ref)


def test_hurwitz_minors_all_positive_iff_numpy_roots_stable() -> None:
    rng = np.random.default_rng(10)
    n_stable = 0
    for _ in range(3000):
        d = int(rng.integers(1, 9))
        # mostly-positive coefficients so that a fair share is stable
        c = np.abs(random_poly(rng, d)) + rng.uniform(0, 0.5, d + 1)
        r = np.roots(c)
        if np.min(np.abs(r.real)) < 1e-9:
            continue
        stable = bool(np.all(r.real < 0))
        n_stable += stable
        assert bool(np.all(poly.hurwitz_minors(c) > 0)) == stable, (c, r)
        assert poly.is_hurwitz(c) == stable
    assert 300 <= n_stable <= 2700


def test_stability_degree_equals_minus_max_real_part_of_numpy_roots() -> None:
    rng = np.random.default_rng(11)
    for d in range(1, 16):
        for _ in range(10):
            r = rng.uniform(-3, 1, d) + 0j
            npair = d // 3
            r[:npair] += 1j * rng.uniform(0.5, 2, npair)
            r = np.concatenate([r, np.conj(r[:npair])])
            c = from_roots(r)
            ref = -np.max(np.roots(c).real)
            got = poly.stability_degree(c)
            assert abs(got - ref) <= 1e-8 * max(1.0, abs(ref)), (d, got, ref)


# --------------------------------------------------------------------------- gain intervals


def test_stable_gain_intervals_closed_form_z3_2z2_z_k_is_open_0_2() -> None:
    """z^3 + 2 z^2 + z + k: Routh gives k > 0 and 2 * 1 > k, the pair through +-i at k = 2."""
    s = poly.stable_gain_intervals([1.0, 2.0, 1.0, 0.0], [1.0], -1.0, 5.0)
    assert len(s.intervals) == 1
    g = s.intervals[0]
    assert abs(g.lower - 0.0) <= 1e-12 and abs(g.upper - 2.0) <= 1e-12
    assert not g.lower_closed and not g.upper_closed
    assert g.contains(1.0) and not g.contains(0.0) and not g.contains(2.0)
    assert not g.contains(-0.5) and not g.contains(2.5)
    kinds = {c.kind: c for c in s.crossings}
    assert abs(kinds[0].k) <= 1e-12
    assert abs(kinds[1].k - 2.0) <= 1e-12 and abs(kinds[1].omega - 1.0) <= 1e-12
    assert "GainInterval" in repr(g) and "GainCrossing" in repr(s.crossings[0])


def test_stable_gain_intervals_agree_with_dense_numpy_grid_random_affine_families() -> None:
    """Random affine families p0 + k p1 (p0 of degree 3..6, half of them Hurwitz by
    construction so that stable intervals occur; p1 random of degree <= deg p0); reference:
    stability of numpy.roots(p0 + k p1) on a 1201-point grid of [-10, 10], compared at
    grid points farther than 1e-6 from every reported boundary."""
    rng = np.random.default_rng(12)
    ks = np.linspace(-10.0, 10.0, 1201)
    families_with_intervals = 0
    n_boundaries = 0
    for family in range(40):
        d = int(rng.integers(3, 7))
        if family % 2 == 0:
            r = -rng.uniform(0.1, 2.0, d) + 0j
            npair = d // 2
            r[:npair] += 1j * rng.uniform(0.2, 2.0, npair)
            p0 = from_roots(np.concatenate([r[:d - npair], np.conj(r[:npair])]))
        else:
            p0 = random_poly(rng, d)
        d1 = int(rng.integers(0, d + 1))
        p1 = random_poly(rng, d1)
        s = poly.stable_gain_intervals(p0, p1, -10.0, 10.0)
        families_with_intervals += bool(s.intervals)
        bounds = [c.k for c in s.crossings] + [e for g in s.intervals for e in (g.lower, g.upper)]
        n_boundaries += len(s.crossings)
        cross = np.array(bounds)
        for k in ks:
            if cross.size and np.min(np.abs(cross - k)) <= 1e-6:
                continue
            pk = np.polyadd(p0, k * p1)
            ref = pk[0] != 0 and numpy_stable(pk)
            got = any(g.contains(k) for g in s.intervals)
            assert got == ref, (p0, p1, k, s.intervals)
            assert s.contains(k) == got
        for g in s.intervals:
            assert -10.0 <= g.lower <= g.upper <= 10.0
        for c in s.crossings:
            assert c.kind in (0, 1, 2) and -10.0 <= c.k <= 10.0
            if c.kind == 1:  # p0 + k p1 has the root i*omega
                assert abs(np.polyval(np.polyadd(p0, c.k * p1), 1j * c.omega)) <= 1e-9 * (
                    np.polyval(np.abs(np.polyadd(p0, c.k * p1)), c.omega))
    assert families_with_intervals >= 20 and n_boundaries >= 40


def test_stable_gain_intervals_isotropic_quartic_stable_for_all_k_0_to_1e6() -> None:
    """hexapod.md §5.3: every isotropic system is stable for all k >= 0 (section-4 numbers)."""
    leg = hexapod.IsotropicLeg(**SECTION4)
    p0, p1 = hexapod.isotropic_quartic_affine(leg, MN)
    s = poly.stable_gain_intervals(p0, p1, 0.0, 1e6)
    assert len(s.intervals) == 1
    g = s.intervals[0]
    assert g.lower == 0.0 and g.upper == 1e6 and g.lower_closed and g.upper_closed
    for k in (0.0, 1.0, 80.0, 320.0, 1e4, 1e6):
        q = hexapod.isotropic_quartic(leg, MN, k)
        assert poly.is_hurwitz(q) and numpy_stable(q.coeffs)


def test_stability_degree_isotropic_quartic_approaches_asymptote_3_7_like_1_over_k() -> None:
    """(3.7): delta = (c beta0 + gamma beta)/(2 k c Mn) + O(k^-2), so the relative error of
    the asymptote decreases like 1/k (ratio ~0.1 per decade); delta also equals
    -max Re numpy.roots."""
    leg = hexapod.IsotropicLeg(**SECTION4)
    rel = []
    for k in (1e3, 1e4, 1e5):
        q = hexapod.isotropic_quartic(leg, MN, k)
        delta = poly.stability_degree(q)
        ref = -np.max(np.roots(q.coeffs).real)
        assert abs(delta - ref) <= 1e-8 * abs(ref)
        asym = hexapod.stability_degree_asymptote(leg, MN, k)
        rel.append(abs(delta - asym) / delta)
    assert rel[0] > rel[1] > rel[2]
    for a, b in zip(rel, rel[1:]):
        assert 0.05 <= b / a <= 0.2, rel


# --------------------------------------------------------------------------- batch / sweep


def test_roots_batch_equals_per_row_roots_and_numpy() -> None:
    rng = np.random.default_rng(13)
    for d in (1, 2, 3, 4, 7, 12):
        C = rng.standard_normal((200, d + 1))
        C[:, 0] += np.sign(C[:, 0])
        Z = poly.roots_batch(C)
        assert Z.shape == (200, d) and Z.dtype == np.complex128
        for i in range(len(C)):
            assert np.array_equal(Z[i], poly.roots(C[i])), (d, i)
            if i < 40:
                assert_roots_match(C[i], Z[i], np.roots(C[i]))


def test_roots_batch_threads_1_and_2_bit_identical() -> None:
    rng = np.random.default_rng(14)
    C = rng.standard_normal((20_000, 5))
    a = poly.roots_batch(C, threads=1)
    b = poly.roots_batch(C, threads=2)
    c = poly.roots_batch(C)
    assert np.array_equal(a, b) and np.array_equal(a, c)


def test_roots_batch_accepts_fortran_order_and_lists() -> None:
    rng = np.random.default_rng(15)
    C = rng.standard_normal((50, 5))
    ref = poly.roots_batch(C)
    assert np.array_equal(poly.roots_batch(np.asfortranarray(C)), ref)
    assert np.array_equal(poly.roots_batch(C.tolist()), ref)
    big = np.zeros((100, 10))
    big[::2, ::2] = C
    assert np.array_equal(poly.roots_batch(big[::2, ::2]), ref)


def test_roots_sweep_equals_per_k_roots() -> None:
    rng = np.random.default_rng(16)
    p0 = poly.Polynomial(random_poly(rng, 5))
    p1 = poly.Polynomial(random_poly(rng, 3))
    ks = np.linspace(-3, 3, 301)
    Z = poly.roots_sweep(p0, p1, ks)
    assert Z.shape == (301, 5)
    for j, k in enumerate(ks):
        assert np.array_equal(Z[j], poly.roots(p0 + p1 * k)), (j, k)
    assert np.array_equal(poly.roots_sweep(p0.coeffs, p1.coeffs, ks.tolist(), threads=1), Z)


def test_roots_batch_8_python_threads_bit_identical_to_serial() -> None:
    """The GIL is released inside roots_batch; eight concurrent callers sharing one input
    array must each get exactly the serial answer (and actually overlap in time)."""
    rng = np.random.default_rng(17)
    C = rng.standard_normal((30_000, 5))
    serial = poly.roots_batch(C, threads=1)
    barrier = threading.Barrier(8)

    def work(i: int) -> np.ndarray:
        barrier.wait()
        return poly.roots_batch(C, threads=1 + i % 2)

    with ThreadPoolExecutor(max_workers=8) as ex:
        results = list(ex.map(work, range(8)))
    for r in results:
        assert np.array_equal(r, serial)


def test_stable_gain_intervals_and_sweep_from_8_python_threads_match_serial() -> None:
    leg = hexapod.IsotropicLeg(**SECTION4)
    p0, p1 = hexapod.isotropic_quartic_affine(leg, MN)
    ks = np.linspace(0, 1e4, 2000)
    serial_sweep = poly.roots_sweep(p0, p1, ks, threads=1)
    serial_set = poly.stable_gain_intervals([1.0, 2.0, 1.0, 0.0], [1.0], -1.0, 5.0)

    def work(_: int) -> tuple[np.ndarray, list[tuple[float, float]]]:
        s = poly.stable_gain_intervals([1.0, 2.0, 1.0, 0.0], [1.0], -1.0, 5.0)
        return poly.roots_sweep(p0, p1, ks), [(g.lower, g.upper) for g in s.intervals]

    with ThreadPoolExecutor(max_workers=8) as ex:
        for sweep, iv in ex.map(work, range(8)):
            assert np.array_equal(sweep, serial_sweep)
            assert iv == [(g.lower, g.upper) for g in serial_set.intervals]


# --------------------------------------------------------------------------- Polynomial


def test_polynomial_call_matches_numpy_polyval_scalar_complex_and_arrays() -> None:
    rng = np.random.default_rng(18)
    c = rng.standard_normal(9)
    p = poly.Polynomial(c)
    assert p.degree == 8 and np.array_equal(p.coeffs, c) and p.leading == c[0]
    x = rng.uniform(-2, 2, (3, 7))
    zc = x + 1j * rng.uniform(-2, 2, (3, 7))
    mag = np.polyval(np.abs(c), np.abs(zc))
    assert isinstance(p(0.5), float) and isinstance(p(0.5 + 0.25j), complex)
    assert isinstance(p(3), float)
    assert abs(p(0.5) - np.polyval(c, 0.5)) <= 20 * EPS * np.polyval(np.abs(c), 0.5)
    assert abs(p(0.5 + 0.25j) - np.polyval(c, 0.5 + 0.25j)) <= 40 * EPS * mag.max()
    vx = p(x)
    assert vx.shape == x.shape and vx.dtype == np.float64
    assert np.all(np.abs(vx - np.polyval(c, x)) <= 20 * EPS * np.polyval(np.abs(c), np.abs(x)))
    vz = p(zc)
    assert vz.shape == zc.shape and vz.dtype == np.complex128
    assert np.all(np.abs(vz - np.polyval(c, zc)) <= 40 * EPS * mag)
    assert np.array_equal(p(x.T), vx.T)  # non-contiguous input
    assert p([1.0, 2.0]).shape == (2,)


def test_polynomial_evaluate_error_bound_bounds_exact_fraction_value() -> None:
    """|fl(p(x)) - p(x)| <= bound, p(x) exact in rational arithmetic (fractions.Fraction),
    and the bound is no looser than Higham's a-priori gamma_2n * sum|a_i||x|^i."""
    rng = np.random.default_rng(19)
    cases = [np.poly(np.ones(5))]  # (x - 1)^5 expanded: heavy cancellation near 1
    cases += [random_poly(rng, d) for d in (1, 2, 5, 10, 20, 30)]
    for c in cases:
        n = len(c) - 1
        fr = [Fraction(float(a)) for a in c]
        xs = np.concatenate([rng.uniform(-2, 2, 30), 1 + rng.uniform(-1e-3, 1e-3, 10)])
        for x in xs:
            value, bound = poly.Polynomial(c).evaluate(float(x))
            exact = Fraction(0)
            for a in fr:
                exact = exact * Fraction(float(x)) + a
            assert abs(Fraction(value) - exact) <= Fraction(bound), (c, x, value, bound)
            apriori = 2 * n * (EPS / 2) / (1 - 2 * n * EPS / 2) * np.polyval(np.abs(c), abs(x))
            assert bound <= 1.01 * apriori + 1e-300, (bound, apriori)


def test_polynomial_evaluate_complex_error_bound_bounds_longdouble_value() -> None:
    rng = np.random.default_rng(20)
    c = random_poly(rng, 12)
    p = poly.Polynomial(c)
    for _ in range(50):
        z = complex(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5))
        value, bound = p.evaluate(z)
        assert isinstance(value, complex)
        ref = np.clongdouble(0)
        for a in c:
            ref = ref * np.clongdouble(z) + np.longdouble(a)
        assert float(abs(np.clongdouble(value) - ref)) <= bound * (1 + 1e-3)


def test_polynomial_evaluate_and_call_accept_numpy_scalars_like_python_numbers() -> None:
    p = poly.Polynomial([2.0, -1.0, 0.5])
    ref = p.evaluate(0.5)
    for z in (np.float64(0.5), np.float32(0.5), np.array(0.5)):
        assert p.evaluate(z) == ref
        assert p(z) == ref[0] and isinstance(p(z), float)
    zc = p.evaluate(0.5 + 1j)
    assert p.evaluate(np.complex64(0.5 + 1j)) == zc and p.evaluate(np.complex128(0.5 + 1j)) == zc
    assert isinstance(p(np.complex64(0.5 + 1j)), complex)
    with pytest.raises(walker.InvalidArgumentError, match=r"Polynomial.evaluate: argument 'z'"):
        p.evaluate(np.ones(3))
    with pytest.raises(walker.InvalidArgumentError, match=r"Polynomial.__call__: argument 'z'"):
        p(["a"])


def test_polynomial_derivative_equals_numpy_polyder() -> None:
    rng = np.random.default_rng(21)
    for d in range(0, 15):
        c = rng.standard_normal(d + 1)
        dp = poly.Polynomial(c).derivative()
        ref = np.polyder(c) if d > 0 else np.array([0.0])
        assert np.array_equal(dp.coeffs, ref), (d, dp.coeffs, ref)


def test_polynomial_products_sums_equal_numpy_polymul_polyadd() -> None:
    rng = np.random.default_rng(22)
    for da, db in ((0, 0), (1, 3), (4, 4), (7, 2), (20, 11)):
        a = rng.integers(-9, 10, da + 1).astype(float)
        b = rng.integers(-9, 10, db + 1).astype(float)
        a[0] = a[0] or 1.0
        b[0] = b[0] or 1.0
        A, B = poly.Polynomial(a), poly.Polynomial(b)
        assert np.array_equal((A * B).coeffs, np.polymul(a, b))  # integers: exact
        assert np.array_equal((A + B).coeffs, np.polyadd(a, b))
        assert np.array_equal((A - B).coeffs, np.polysub(a, b))
        assert np.array_equal((A * 2.5).coeffs, 2.5 * a)
        assert np.array_equal((2.5 * A).coeffs, 2.5 * a)
        assert np.array_equal((-A).coeffs, -a)
        assert np.array_equal((A + 3.0).coeffs, np.polyadd(a, [3.0]))
        assert np.array_equal((3.0 + A).coeffs, np.polyadd(a, [3.0]))
        assert np.array_equal((A - 3.0).coeffs, np.polysub(a, [3.0]))
        assert np.array_equal((3.0 - A).coeffs, np.polysub([3.0], a))
    a, b = rng.standard_normal(13), rng.standard_normal(9)
    prod = (poly.Polynomial(a) * poly.Polynomial(b)).coeffs
    assert np.all(np.abs(prod - np.polymul(a, b)) <= 10 * EPS * np.polymul(np.abs(a), np.abs(b)))


def test_polynomial_repr_pickle_round_trip_and_trim() -> None:
    p = poly.Polynomial([0.0, 0.0, 1.5, -2.0, 0.1])
    assert repr(p) == "Polynomial([0.0, 0.0, 1.5, -2.0, 0.1])"
    q = eval(repr(p), {"Polynomial": poly.Polynomial})
    assert np.array_equal(q.coeffs, p.coeffs)
    r = pickle.loads(pickle.dumps(p))
    assert np.array_equal(r.coeffs, p.coeffs) and r.degree == 4
    t = p.trimmed()
    assert t.degree == 2 and np.array_equal(t.coeffs, [1.5, -2.0, 0.1])
    assert poly.Polynomial([0.0, 0.0]).is_zero() and not p.is_zero()
    assert poly.Polynomial([0.0, 0.0]).trimmed().degree == 0
    assert not np.shares_memory(p.coeffs, p.coeffs)


def test_isotropic_quartic_returns_polynomial_with_3_6_coefficients() -> None:
    """The lead's binding returns a walker.poly.Polynomial; check its coefficients (3.6)."""
    leg = hexapod.IsotropicLeg(**SECTION4)
    m, m0, c, b, b0, g = (SECTION4[x] for x in ("m", "m0", "c", "beta", "beta0", "gamma"))
    k = 80.0
    q = hexapod.isotropic_quartic(leg, MN, k)
    assert isinstance(q, poly.Polynomial)
    ref = [MN * (m + m0) + m * m0, b * (MN + m0) + b0 * (MN + m),
           g * (MN + m) + c * (MN + m0) + k * c * MN + b * b0, c * b0 + g * b, c * g]
    assert np.allclose(q.coeffs, ref, rtol=1e-15)


# --------------------------------------------------------------------------- bad input


BAD_P = [
    ([], r"roots: argument 'p': .*empty"),
    ([0.0, 0.0, 0.0], r"roots: argument 'p': .*zero polynomial"),
    ([1.0, np.nan, 2.0], r"roots: argument 'p': coefficient 1 .*not finite"),
    ([1.0, 2.0, np.inf], r"roots: argument 'p': coefficient 2 .*not finite"),
    ([[1.0, 2.0], [3.0, 4.0]], r"roots: argument 'p': must be a 1-D array"),
    ([1.0, 1j], r"roots: argument 'p': complex coefficients"),
    (np.array([1.0, 2.0], dtype=complex), r"roots: argument 'p': complex coefficients"),
    ([0.0, 1.0, 2.0], r"roots: argument 'p': leading coefficient is zero"),
    (np.ones(10_002), r"roots: argument 'p': degree 10001 exceeds"),
    ([5.0], r"roots: argument 'p': .*constant"),
    (["a", "b"], r"roots: argument 'p': "),
    (np.array([1.0, "x"], dtype=object), r"roots: argument 'p': cannot be converted to float64"),
    ([[1.0], [2.0, 3.0]], r"roots: argument 'p': "),
]


@pytest.mark.parametrize("arg,msg", BAD_P, ids=[
    "empty", "all_zeros", "nan", "inf", "2d", "complex_list", "complex_array",
    "zero_leading", "degree_10001", "constant", "strings", "object_array", "ragged"])
def test_roots_bad_input_raises_invalid_argument_naming_p(arg, msg) -> None:
    with pytest.raises(walker.InvalidArgumentError, match=msg) as info:
        poly.roots(arg)
    assert isinstance(info.value, ValueError)


@pytest.mark.parametrize("fn", ["is_hurwitz", "count_right_half_plane", "routh_count",
                                "routh_array", "hurwitz_minors", "stability_degree"])
def test_hurwitz_functions_bad_input_name_the_argument(fn: str) -> None:
    f = getattr(poly, fn)
    for bad in ([], [1.0, np.nan], [[1.0, 2.0]], [1.0, 2j]):
        with pytest.raises(walker.InvalidArgumentError, match=fn + r": argument 'p'"):
            f(bad)


def test_roots_batch_bad_input() -> None:
    with pytest.raises(walker.InvalidArgumentError, match=r"roots_batch: argument 'descending_coeffs'"):
        poly.roots_batch([[1.0, 2.0], [1.0, 2.0, 3.0]])  # ragged
    with pytest.raises(walker.DimensionError, match=r"roots_batch: argument 'descending_coeffs'.*2-D"):
        poly.roots_batch([1.0, 2.0, 3.0])
    with pytest.raises(walker.InvalidArgumentError, match=r"roots_batch: argument 'descending_coeffs'.*complex"):
        poly.roots_batch(np.ones((3, 3), dtype=complex))
    with pytest.raises(walker.InvalidArgumentError, match=r"roots_batch: argument 'descending_coeffs'"):
        poly.roots_batch(np.array([[1.0, 2.0], [np.nan, 1.0]]))
    with pytest.raises(walker.InvalidArgumentError, match=r"roots_batch: argument 'descending_coeffs'"):
        poly.roots_batch(np.array([[1.0, 2.0], [0.0, 1.0]]))  # zero leading in row 1
    with pytest.raises(walker.InvalidArgumentError, match=r"roots_batch: argument 'descending_coeffs'"):
        poly.roots_batch(np.ones((4, 1)))  # degree 0
    with pytest.raises(walker.InvalidArgumentError, match=r"roots_batch: argument 'threads'"):
        poly.roots_batch(np.ones((4, 3)), threads=-1)


def test_roots_sweep_and_gain_intervals_bad_input() -> None:
    with pytest.raises(walker.InvalidArgumentError, match=r"roots_sweep: argument 'ks'"):
        poly.roots_sweep([1.0, 2.0], [1.0], [[0.0, 1.0]])
    with pytest.raises(walker.InvalidArgumentError, match=r"roots_sweep: argument 'ks'"):
        poly.roots_sweep([1.0, 2.0], [1.0], [0.0, np.nan])
    with pytest.raises(walker.InvalidArgumentError, match=r"roots_sweep: argument 'p1'"):
        poly.roots_sweep([1.0, 2.0], [1.0, 1j], [0.0])
    with pytest.raises(walker.InvalidArgumentError, match=r"stable_gain_intervals: argument 'kmin'"):
        poly.stable_gain_intervals([1.0, 2.0, 1.0], [1.0], 2.0, 1.0)
    with pytest.raises(walker.InvalidArgumentError, match=r"stable_gain_intervals: argument 'kmin'"):
        poly.stable_gain_intervals([1.0, 2.0, 1.0], [1.0], np.nan, 1.0)
    with pytest.raises(walker.InvalidArgumentError, match=r"stable_gain_intervals: argument 'p0'"):
        poly.stable_gain_intervals([], [1.0], 0.0, 1.0)
    with pytest.raises(walker.InvalidArgumentError, match=r"stable_gain_intervals: argument 'p1'"):
        poly.stable_gain_intervals([1.0, 2.0], [0.0, 0.0], 0.0, 1.0)
    with pytest.raises(walker.InvalidArgumentError, match=r"stable_gain_intervals: argument 'kmax'"):
        poly.stable_gain_intervals([1.0, 2.0], [1.0], 0.0, np.inf)
    # the leading coefficient of p0 + k p1 vanishes at ks[2] = 1
    with pytest.raises(walker.InvalidArgumentError, match=r"roots_sweep: argument 'ks': entry 2"):
        poly.roots_sweep([1.0, 2.0, 3.0], [-1.0, 0.0, 0.0], [0.0, 0.5, 1.0, 2.0])
    with pytest.raises(walker.InvalidArgumentError, match=r"roots_sweep: argument 'threads'"):
        poly.roots_sweep([1.0, 2.0], [1.0], [0.0], threads=-2)


def test_polynomial_constructor_bad_input() -> None:
    for bad, msg in (([], "empty"), ([np.inf], "not finite"), ([[1.0]], "1-D"),
                     ([1j], "complex"), (np.ones(10_002), "degree")):
        with pytest.raises(walker.InvalidArgumentError, match=r"Polynomial: argument 'coeffs'.*" + msg):
            poly.Polynomial(bad)
    with pytest.raises(walker.InvalidArgumentError):
        poly.Polynomial([1.0]) * float("nan")
    with pytest.raises(walker.NumericalError):
        poly.Polynomial([1e300, 1.0]) * 1e300
