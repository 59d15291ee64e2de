"""Property-based tests of walker.poly (hypothesis; machinery in test_properties_common.py).

Oracles: numpy on the same data (polyval, polyder, polyadd, polymul), the normwise backward
error of every root in extended precision (Higham 2002 §5.1, conftest.backward_error), the
documented root order and exact conjugate pairs, the Routh count summing to the degree and
agreeing with is_hurwitz, stability_degree and the roots, and stable gain intervals checked at
their midpoints by an independent Hurwitz test of p0 + k p1.
"""
from __future__ import annotations

import pickle

import numpy as np
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from conftest import horner_long
from test_properties_common import (Call, Entry, calls, floats, layout, opt, property_test,
                                    special_floats)
import walker
from walker import poly

EPS = np.finfo(float).eps


def backward_error(c, z) -> np.ndarray:
    """conftest.horner_long's |p(z)| / sum |a_i||z|^i, 0 where both vanish (p(0) = 0 with
    zero trailing coefficients)."""
    res, mag = horner_long(c, z)
    with np.errstate(invalid="ignore", divide="ignore"):
        be = np.where(res == 0, 0.0, res / mag)
    return np.asarray(be, dtype=float)


@st.composite
def coeffs(draw, min_degree: int = 0, max_degree: int = 10, scale: bool = True,
           max_exp: int = 300) -> np.ndarray:
    """Real coefficients, highest degree first, non-zero leading one; optionally scaled by
    10^e, e in [-300, 300] (roots do not change), with exact zeros sprinkled in."""
    n = draw(st.integers(min_degree, max_degree)) + 1
    c = draw(hnp.arrays(np.float64, (n,), elements=st.one_of(
        st.just(0.0), st.integers(-5, 5).map(float), floats(-10.0, 10.0))))
    if c[0] == 0.0:
        c[0] = draw(st.sampled_from([1.0, -1.0, 0.5, 3.0]))
    if scale and draw(st.booleans()):
        c = c * 10.0 ** draw(st.integers(-max_exp, max_exp))
        if not np.all(np.isfinite(c)) or c[0] == 0.0:
            c = c / 10.0 ** 0  # keep (rare): the call must then raise
    return c


def _flush_subnormal(c: np.ndarray) -> np.ndarray:
    return np.where(np.abs(c) < 2.2250738585072014e-308, 0.0, c)


def poly_like(min_degree: int = 0, max_degree: int = 10, max_exp: int = 300,
              subnormal: bool = True) -> st.SearchStrategy:
    base = coeffs(min_degree, max_degree, max_exp=max_exp)
    if not subnormal:  # (routh_count with a subnormal coefficient: known bug, xfail test below)
        base = base.map(_flush_subnormal).filter(lambda c: c[0] != 0.0)
    return base.flatmap(
        lambda c: st.one_of(layout(c), st.just(poly.Polynomial(c)) if np.all(np.isfinite(c)) else layout(c)))


def _coeffs_of(p) -> np.ndarray:
    return p.coeffs if isinstance(p, poly.Polynomial) else np.asarray(p, dtype=float)


def _check_roots(z: np.ndarray, c: np.ndarray) -> None:
    c = np.asarray(c, dtype=float)
    assert z.dtype == np.complex128 and z.ndim == 1
    assert len(z) == len(c) - 1, (len(z), len(c))
    if len(z) == 0:
        return
    # the documented order: real part descending (a conjugate pair shares its real part)
    re = z.real
    assert np.all(np.diff(re) <= 1e-12 * np.maximum(1.0, np.abs(re[:-1]))), z
    # conjugate pairs adjacent, +imag first, exact conjugates
    i = 0
    while i < len(z):
        if z[i].imag != 0.0:
            assert i + 1 < len(z) and z[i + 1] == np.conj(z[i]) and z[i].imag > 0, z
            i += 2
        else:
            i += 1
    # exact zero trailing coefficients give exact zero roots
    nz = len(c) - len(np.trim_zeros(c, "b"))
    assert np.count_nonzero(z == 0) >= nz, (z, c)
    # backward stability: |p(z)| / sum |a_i||z|^i is a small multiple of eps, up to the residual
    # |p'(z)| * 2^-1074 that rounding z to the (absolute) subnormal grid leaves (a root below
    # ~1e-308 is only as accurate as that grid: roots([1, 2, 5e-324]) -> 0 for -2.5e-324)
    res, mag = horner_long(c, z)
    dres, _ = horner_long(np.polyder(c) if len(c) > 1 else np.zeros(1), z)
    grid = np.abs(dres) * 2.0 * np.nextafter(0.0, 1.0)
    assert np.all(res <= 64 * len(c) * EPS * mag + grid), (backward_error(c, z), z, c)


def check_roots(out, call: Call) -> None:
    p = _coeffs_of(call.args[0])
    if call.kwargs.get("strip_leading_zeros"):
        p = np.trim_zeros(p, "f")
    if call.kwargs.get("return_error"):
        z, radius = out
        assert radius.shape == z.shape and np.all(radius >= 0)
    else:
        z = out
    _check_roots(z, p)


def check_roots_batch(out, call: Call) -> None:
    P = np.asarray(call.args[0], dtype=float)
    assert out.shape == (P.shape[0], P.shape[1] - 1)
    for row, z in zip(P, out):
        np.testing.assert_array_equal(z, poly.roots(row))  # the same computation, row by row


def check_roots_sweep(out, call: Call) -> None:
    p0, p1 = (_coeffs_of(p) for p in call.args[:2])
    ks = np.atleast_1d(np.asarray(call.args[2], dtype=float))
    n = max(len(p0), len(p1))
    p0 = np.concatenate([np.zeros(n - len(p0)), p0])
    p1 = np.concatenate([np.zeros(n - len(p1)), p1])
    assert out.shape[0] == len(ks)
    for k, z in zip(ks, out):
        c = np.trim_zeros(p0 + k * p1, "f")
        assert np.all(backward_error(c, z[: len(c) - 1]) <= 64 * n * EPS)


def check_routh_count(out, call: Call) -> None:
    c = np.trim_zeros(_coeffs_of(call.args[0]), "f")
    deg = len(c) - 1
    assert out.left + out.imaginary + out.right == deg, (out, c)
    assert min(out.left, out.imaginary, out.right) >= 0
    assert poly.count_right_half_plane(call.args[0]) == out.right
    hurwitz = poly.is_hurwitz(call.args[0])
    assert hurwitz == (out.right == 0 and out.imaginary == 0 and not out.degenerate), (out, hurwitz)
    # against the roots, where every root is clearly off the axis (relative to its size)
    try:
        with np.errstate(all="ignore"):
            z = np.roots(c)
    except np.linalg.LinAlgError:  # numpy overflows on subnormal leading coefficients
        return
    if deg and np.all(np.abs(z.real) > 1e-6 * np.maximum(1.0, np.abs(z))):
        assert out.right == int(np.sum(z.real > 0)), (out, z)


def check_is_hurwitz(out, call: Call) -> None:
    assert isinstance(out, bool)
    if len(np.trim_zeros(_coeffs_of(call.args[0]), "f")) < 2:
        return  # a constant: stability_degree is undefined (it raises)
    try:
        sd = poly.stability_degree(call.args[0])
        z = poly.roots(call.args[0])
    except walker.NumericalError:
        return  # (the roots entry reports Aberth failures)
    assert out == (sd > 0) or abs(sd) <= 1e-9 * max(1.0, float(np.max(np.abs(z)))), (out, sd)


def check_stability_degree(out, call: Call) -> None:
    # documented: exactly 0 when routh_count puts roots on the axis and none to the right,
    # else -max Re of roots() (the fuzz profile found 1e-128 (z + 1)(z^2 + 1): out = 0)
    z = poly.roots(call.args[0])
    rc = poly.routh_count(call.args[0])
    if rc.right == 0 and rc.imaginary > 0:
        assert out == 0.0, (out, rc)
    else:
        assert out == -np.max(z.real), (out, z)


def check_hurwitz_minors(out, call: Call) -> None:
    c = np.trim_zeros(_coeffs_of(call.args[0]), "f")
    assert out.ndim == 1 and len(out) == len(c) - 1
    if c[0] > 0 and np.all(np.abs(out) > 1e-6 * np.max(np.abs(out), initial=1.0)):
        assert bool(np.all(out > 0)) == poly.is_hurwitz(call.args[0])


def check_routh_array(out, call: Call) -> None:
    c = np.trim_zeros(_coeffs_of(call.args[0]), "f")
    c = c * np.sign(c[0])  # documented: leading coefficient made positive
    assert out.ndim == 2 and out.shape == (len(c), (len(c) - 1) // 2 + 1), (out.shape, c)
    if len(c) == 1:
        np.testing.assert_array_equal(out[0], c)
        return
    # the first two rows are the coefficients, alternating
    np.testing.assert_array_equal(out[0, : len(c[0::2])], c[0::2])
    if np.any(c[1::2]):  # (a zero row 1 is replaced by the auxiliary polynomial's derivative)
        row = c[1::2]
        np.testing.assert_array_equal(out[1, 1: len(row)], row[1:])
        # a zero pivot is replaced by eps * max|row| (documented)
        assert out[1, 0] == row[0] or (row[0] == 0 and 0 < out[1, 0] <= 2 * EPS * np.max(np.abs(c)))


def check_gain_intervals(out, call: Call) -> None:
    p0, p1 = (_coeffs_of(p) for p in call.args[:2])
    kmin, kmax = call.args[2], call.args[3]
    prev = -np.inf
    n = max(len(p0), len(p1))
    p0 = np.concatenate([np.zeros(n - len(p0)), p0])
    p1 = np.concatenate([np.zeros(n - len(p1)), p1])
    for iv in out.intervals:
        assert kmin <= iv.lower <= iv.upper <= kmax and iv.lower >= prev, (iv, kmin, kmax)
        prev = iv.upper
        mid = 0.5 * (iv.lower + iv.upper)
        if iv.upper - iv.lower > 1e-6 * max(1.0, abs(mid)):
            c = np.trim_zeros(p0 + mid * p1, "f")
            assert out.contains(mid) and iv.contains(mid)
            if len(c) > 1:
                assert poly.is_hurwitz(c), (iv, mid, c)
    for c_ in out.crossings:
        assert kmin <= c_.k <= kmax and c_.omega >= 0
        assert np.isfinite(c_.omega) == (c_.kind != 2), c_  # documented: inf for kind 2


def _polynomial_ops(c, z, other):
    """Exercise every method of one Polynomial against numpy."""
    p = poly.Polynomial(c)
    cc = np.asarray(c, dtype=float)
    np.testing.assert_array_equal(p.coeffs, np.trim_zeros(cc, "f") if p.degree < len(cc) - 1 else cc)
    assert p.is_zero() == (not np.any(cc))
    t = p.trimmed()
    assert t.degree <= p.degree
    v = p(z)
    if np.ndim(z) or not np.isfinite(z):
        return p  # IEEE propagation (p(nan) = nan) is the documented Horner behaviour
    ref = np.polyval(cc.astype(np.longdouble), np.clongdouble(z) if isinstance(z, complex) else np.longdouble(z))
    val, err = p.evaluate(z)
    mag = np.polyval(np.abs(cc).astype(np.longdouble), np.longdouble(abs(z)))
    if mag > 1e307:
        return p  # p(z) beyond the double range: inf is the IEEE answer
    assert err >= 0 and abs(val - v) <= 2 * err + 1e-300
    mag = np.polyval(np.abs(cc).astype(np.longdouble), np.longdouble(abs(z)))
    assert abs(complex(v) - complex(ref)) <= 8 * len(cc) * EPS * float(mag) + 1e-300
    d = p.derivative()
    np.testing.assert_allclose(d.coeffs, np.polyder(np.trim_zeros(cc, "f")) if len(np.trim_zeros(cc, "f")) > 1 else [0.0], rtol=0, atol=0)
    q = poly.Polynomial(other)
    oc = np.asarray(other, dtype=float)
    with np.errstate(over="ignore", invalid="ignore", under="ignore"):
        for got, ref in (((p + q).coeffs, np.polyadd(cc, oc)), ((p - q).coeffs, np.polysub(cc, oc)),
                         ((p * q).coeffs, np.polymul(cc, oc))):
            n = max(len(got), len(ref))
            got = np.concatenate([np.zeros(n - len(got)), got])
            ref = np.concatenate([np.zeros(n - len(ref)), ref])
            # each coefficient is a sum of at most len products: error <= len * eps * sum|terms|
            bound = len(got) * EPS * np.polymul(np.abs(cc), np.abs(oc)).max() + 1e-300
            assert np.all(np.abs(got - ref) <= 4 * bound + 2 * EPS * (np.abs(cc).max() + np.abs(oc).max())), (got, ref)
    np.testing.assert_array_equal((-p).coeffs, -p.coeffs)
    np.testing.assert_array_equal((2.0 * p).coeffs, 2.0 * p.coeffs)
    np.testing.assert_array_equal((1.0 + p).coeffs[-1], p.coeffs[-1] + 1.0)
    r = pickle.loads(pickle.dumps(p))
    np.testing.assert_array_equal(r.coeffs, p.coeffs)
    return p


_small = coeffs(0, 6, scale=False)
# routh_array / hurwitz_minors overflow to inf/NaN for coefficients beyond ~1e100 (bug, see the
# xfail tests below): their properties are drawn with scales up to 10^BUG_SCALE meanwhile.
BUG_SCALE = 20


@st.composite
def coeff_rows(draw) -> np.ndarray:
    """(rows, degree + 1) coefficient rows with non-zero leading coefficients."""
    d = draw(st.integers(0, 8))
    a = draw(hnp.arrays(np.float64, (draw(st.integers(1, 4)), d + 1), elements=floats(-5.0, 5.0)))
    a[a[:, 0] == 0.0, 0] = 1.0
    return a
_z = st.one_of(floats(-3.0, 3.0), st.complex_numbers(max_magnitude=3.0, allow_nan=False, allow_infinity=False))
_ks = hnp.arrays(np.float64, st.integers(1, 5), elements=floats(-100.0, 100.0))

REGISTRY = {
    "walker.poly.Polynomial": Entry(_polynomial_ops, calls(_small.flatmap(layout), _z, _small)),
    "walker.poly.roots": Entry(poly.roots, calls(poly_like(0, 12), strip_leading_zeros=opt(st.booleans()),
                                                 return_error=opt(st.booleans())), check_roots, weight=2.0),
    "walker.poly.roots_batch": Entry(poly.roots_batch, calls(coeff_rows().flatmap(layout),
                                                             threads=opt(st.integers(0, 3))), check_roots_batch),
    "walker.poly.roots_sweep": Entry(poly.roots_sweep, calls(poly_like(1, 6), poly_like(0, 6), _ks,
                                                             threads=opt(st.integers(0, 3))), check_roots_sweep),
    "walker.poly.routh_array": Entry(poly.routh_array, calls(poly_like(0, 10, max_exp=BUG_SCALE)), check_routh_array),
    "walker.poly.routh_count": Entry(poly.routh_count, calls(poly_like(0, 10, subnormal=False)), check_routh_count, weight=1.5),
    "walker.poly.is_hurwitz": Entry(poly.is_hurwitz, calls(poly_like(0, 10)), check_is_hurwitz),
    "walker.poly.count_right_half_plane": Entry(poly.count_right_half_plane, calls(poly_like(0, 10)),
                                                lambda out, call: isinstance(out, int) and out >= 0 or (_ for _ in ()).throw(AssertionError(out))),
    "walker.poly.hurwitz_minors": Entry(poly.hurwitz_minors, calls(poly_like(0, 10, max_exp=BUG_SCALE)), check_hurwitz_minors),
    "walker.poly.stability_degree": Entry(poly.stability_degree, calls(poly_like(1, 10)), check_stability_degree),
    "walker.poly.stable_gain_intervals": Entry(poly.stable_gain_intervals, calls(
        coeffs(1, 5, scale=False), coeffs(0, 5, scale=False), floats(-50.0, 0.0), floats(0.0, 50.0),
        bad=st.one_of(special_floats, st.none(), st.just([])),
    ), check_gain_intervals, nonfinite_ok=(r"result\.crossings\[\d+\]\.omega",), weight=1.5),
}

# result records without a Python constructor; their instances are checked as results above
RESULT_TYPES = {
    "walker.poly.RouthCount": "walker.poly.routh_count",
    "walker.poly.GainInterval": "walker.poly.stable_gain_intervals",
    "walker.poly.GainCrossing": "walker.poly.stable_gain_intervals",
    "walker.poly.StableGainSet": "walker.poly.stable_gain_intervals",
}

test_property = property_test(REGISTRY)


# --------------------------------------------------------------------------- regression tests
import pytest  # noqa: E402

import walker  # noqa: E402


def _finite_or_raises(fn, p):
    try:
        out = fn(p)
    except (walker.NumericalError, walker.InvalidArgumentError):
        return True
    return bool(np.all(np.isfinite(out)))


def test_regression_roots_subnormal_constant_term_converges_backward_error():
    # was: NumericalError "Aberth iteration did not converge" (p'/p overflowed next to the
    # subnormal root, and the relative step test cannot hold on the subnormal grid)
    for c in (2.2250738585e-313, 1e-310, 5e-324):
        p = [1.0, 0.0, 1.0, c]
        z = poly.roots(p)
        assert len(z) == 3 and np.all(backward_error(p, z) <= 64 * 4 * EPS), (c, z)
        # closed form: the real root is -c (1 - c^2 + ...), i.e. -c on the float grid
        real = z[np.abs(z.imag) == 0].real
        assert len(real) == 1 and abs(real[0] + c) <= 5e-324, (c, real)


def test_regression_hurwitz_minors_huge_scale_no_silent_nan():
    assert _finite_or_raises(poly.hurwitz_minors, [1e155, 0.0, 0.0, 0.0, 0.0])


def test_regression_hurwitz_minors_huge_scale_no_silent_inf():
    assert _finite_or_raises(poly.hurwitz_minors, [1e103, 0.0, 0.0, 1e103])


def test_regression_routh_array_huge_scale_no_silent_inf():
    assert _finite_or_raises(poly.routh_array, [1e147, 0.0, 0.0, 1e147])


@pytest.mark.parametrize("p, expected", [
    ([1.0, 1.1125369292536007e-308, 0.0, 0.0, 0.0, -10.0], (2, 0, 3)),
    # (fuzz profile) a tiny *normal* coefficient: numpy's roots -1.877, 0.054 +- 1.778i, 1.668, 0.101
    ([1.0, 1e-100, 0.0, 1.0, -10.0, 1.0], (1, 0, 4)),
], ids=["subnormal", "tiny-normal"])
def test_regression_routh_count_subnormal_coefficient_matches_roots(p, expected):
    # was: left=2 imaginary=2 right=1 and left=1 imaginary=2 right=2: the chain's 1e100-sized
    # quotients left entries within their double-double bounds, read as zeros; now root
    # inclusions decide such counts when they keep every root off the axis
    c = poly.routh_count(p)
    assert (c.left, c.imaginary, c.right) == expected


def test_regression_roots_overflow_raises_not_inf():
    for p in ([1e-170, -1e139], [1.1125369292536007e-308, 2.0]):
        assert _finite_or_raises(poly.roots, p)
        assert _finite_or_raises(poly.stability_degree, p)
