"""Characteristic polynomials: roots, Hurwitz/Routh tests, stable gain intervals (C++ ``walker::poly``).

Coefficient order
    Every function takes coefficients **highest degree first**, as :func:`numpy.roots` and
    :func:`numpy.polyval` do: ``[1, -3, 2]`` is ``z**2 - 3*z + 2``. Wherever a polynomial is
    expected (``p``, ``p0``, ``p1``) a :class:`Polynomial` or a 1-D array-like of real
    coefficients is accepted. :attr:`Polynomial.coeffs` returns the same order. (The C++
    library stores coefficients ascending; the conversion happens at the binding boundary.)

Root order
    :func:`roots` returns the roots sorted by real part descending, ties by ``|imag|``
    ascending; the two members of a complex-conjugate pair are adjacent, ``+imag`` first,
    and are exact conjugates of each other. Exact zero trailing coefficients give exact zero
    roots. :func:`roots_batch` and :func:`roots_sweep` return rows in the same order.

Method
    :func:`roots`: Aberth–Ehrlich simultaneous iteration (Bini 1996) started from the Newton
    polygon (closed-form starts for degree 3 and 4, closed forms for degree 1 and 2), with a
    per-root stop at the rounding level of a running Horner error bound. Each root comes with
    an inclusion radius (``roots(p, return_error=True)``): a disc around it that contains a
    root. Simple, well-separated roots are backward stable — ``|p(z)|/sum|a_i||z|^i`` is a
    small multiple of eps — so their error is about eps times their condition number; a
    root of multiplicity ``m`` is determined only to about ``eps**(1/m)`` relative, as with
    every floating-point method (its inclusion radius says so: it stays finite, ~``eps**(1/m)``,
    and contains the distance to the exact root). See the C++
    ``walker/poly/roots.hpp`` for the details and references.
    :func:`routh_count` and the other Hurwitz tests run the Routh algorithm in its exact
    Sturm-chain form (zero pivots and rows of zeros without an epsilon), with a running
    error bound and a double-double recomputation when a sign is uncertain; they do not
    compute roots. :func:`stable_gain_intervals` computes the crossing gains (root through
    0, pair through ``±iω``, leading coefficient vanishing) and tests one gain between
    consecutive crossings; it does not sample. Roots exactly on the imaginary axis (a gain at a
    crossing): :func:`is_hurwitz` is ``False`` and :func:`stability_degree` is exactly ``+0.0``
    whenever :func:`routh_count` finds axis roots and none to the right (stated behaviour).

Error contract
    Bad arguments (empty or all-zero coefficients, NaN/Inf, complex coefficients, wrong
    number of dimensions, a zero leading coefficient unless ``strip_leading_zeros=True``,
    degree above 10000, ``kmin > kmax``) raise :class:`walker.InvalidArgumentError`, a
    :class:`ValueError` (:class:`walker.DimensionError` for wrong shapes), whose message
    names the function and the argument. A computation that cannot deliver a trustworthy
    result raises :class:`walker.NumericalError`, a :class:`RuntimeError`. Nothing returns an
    error code. :func:`roots_batch`, :func:`roots_sweep` and :func:`stable_gain_intervals`
    release the GIL and may be called from several Python threads at once.
"""
from ._core.poly import (  # noqa: F401
    GainCrossing,
    GainInterval,
    Polynomial,
    RouthCount,
    StableGainSet,
    count_right_half_plane,
    hurwitz_minors,
    is_hurwitz,
    roots,
    roots_batch,
    roots_sweep,
    routh_array,
    routh_count,
    stability_degree,
    stable_gain_intervals,
)

__all__ = [
    "Polynomial",
    "roots",
    "roots_batch",
    "roots_sweep",
    "RouthCount",
    "routh_array",
    "routh_count",
    "is_hurwitz",
    "count_right_half_plane",
    "hurwitz_minors",
    "stability_degree",
    "GainInterval",
    "GainCrossing",
    "StableGainSet",
    "stable_gain_intervals",
]
