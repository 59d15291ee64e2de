"""
Characteristic polynomials: roots and stability tests

Every `p`, `p0`, `p1` below is a walker.poly.Polynomial or a 1-D array-like of real
coefficients, HIGHEST DEGREE FIRST (numpy.roots convention).
"""
from __future__ import annotations
import numpy
import numpy.typing
import typing
__all__: list[str] = ['GainCrossing', 'GainInterval', 'Polynomial', 'RouthCount', 'StableGainSet', 'count_right_half_plane', 'hurwitz_minors', 'is_hurwitz', 'roots', 'roots_batch', 'roots_sweep', 'routh_array', 'routh_count', 'stability_degree', 'stable_gain_intervals']
class Polynomial:
    """
    A real polynomial. Constructed from coefficients HIGHEST DEGREE FIRST
    (numpy.polyval convention): Polynomial([1, -3, 2]) is z**2 - 3 z + 2.
    """
    @typing.overload
    def __add__(self, arg0: Polynomial) -> Polynomial:
        ...
    @typing.overload
    def __add__(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> Polynomial:
        ...
    def __call__(self, z: typing.Any) -> typing.Any:
        """
        p(z) by Horner's rule: float -> float, complex -> complex, or elementwise over an
        array-like (real -> float64 array, complex -> complex128 array, same shape).
        """
    def __getstate__(self) -> tuple[numpy.typing.NDArray[numpy.float64]]:
        ...
    def __init__(self, coeffs: typing.Any) -> None:
        """
        Polynomial from coeffs: a non-empty 1-D array-like of finite real coefficients,
        highest degree first. Leading zeros are kept (see trimmed()).
        """
    @typing.overload
    def __mul__(self, arg0: Polynomial) -> Polynomial:
        ...
    @typing.overload
    def __mul__(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> Polynomial:
        ...
    def __neg__(self) -> Polynomial:
        ...
    def __radd__(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> Polynomial:
        ...
    def __repr__(self) -> str:
        ...
    def __rmul__(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> Polynomial:
        ...
    def __rsub__(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> Polynomial:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @typing.overload
    def __sub__(self, arg0: Polynomial) -> Polynomial:
        ...
    @typing.overload
    def __sub__(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> Polynomial:
        ...
    def derivative(self) -> Polynomial:
        """
        The derivative dp/dz as a Polynomial.
        """
    def evaluate(self, z: typing.Any) -> tuple:
        """
        (p(z), bound) for a real or complex scalar z: Horner's value and a running
        rounding-error bound with |p(z) - value| <= bound (p(z) exact at the given z).
        """
    def is_zero(self) -> bool:
        """
        True when every coefficient is zero.
        """
    def trimmed(self) -> Polynomial:
        """
        Copy with leading zero coefficients removed (the zero polynomial keeps one).
        """
    @property
    def coeffs(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Coefficients, highest degree first (a new float64 array).
        """
    @property
    def degree(self) -> int:
        """
        Degree: len(coeffs) - 1 (leading zeros included; see trimmed()).
        """
    @property
    def leading(self) -> float:
        """
        The leading coefficient coeffs[0].
        """
class RouthCount:
    """
    Root counts from the Routh array: left/right half plane, on the
    imaginary axis; degenerate when the array had a zero pivot or a
    row of zeros (then the auxiliary-polynomial rules were used).
    """
    def __repr__(self) -> str:
        ...
    @property
    def degenerate(self) -> bool:
        """
        True when the Routh array had a zero pivot or a row of zeros.
        """
    @property
    def imaginary(self) -> int:
        """
        Roots on the imaginary axis (with multiplicity).
        """
    @property
    def left(self) -> int:
        """
        Roots with negative real part (with multiplicity).
        """
    @property
    def right(self) -> int:
        """
        Roots with positive real part (with multiplicity).
        """
class GainInterval:
    """
    An interval of gains k on which p0 + k p1 is Hurwitz.
    """
    def __repr__(self) -> str:
        ...
    def contains(self, k: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        True when k lies in the interval (respecting open/closed ends).
        """
    @property
    def lower(self) -> float:
        """
        Lower end of the interval (gain units of k).
        """
    @property
    def lower_closed(self) -> bool:
        """
        True when `lower` itself is stable (kmin or a degree-drop point).
        """
    @property
    def upper(self) -> float:
        """
        Upper end of the interval (gain units of k).
        """
    @property
    def upper_closed(self) -> bool:
        """
        True when `upper` itself is stable (kmax or a degree-drop point).
        """
class GainCrossing:
    """
    A gain where a root crosses the imaginary axis: kind 0 = a real
    root through 0, 1 = a pair through +-i*omega, 2 = the leading
    coefficient of p0 + k p1 vanishes (a root through infinity).
    """
    def __repr__(self) -> str:
        ...
    @property
    def k(self) -> float:
        """
        The crossing gain k.
        """
    @property
    def kind(self) -> int:
        """
        0: a real root through 0, 1: a pair through +-i*omega, 2: through infinity.
        """
    @property
    def omega(self) -> float:
        """
        Crossing frequency: 0 for kind 0, omega > 0 for kind 1 (the roots +-i*omega), inf for kind 2.
        """
class StableGainSet:
    """
    The gains k in [kmin, kmax] for which p0 + k p1 is Hurwitz.
    """
    def __repr__(self) -> str:
        ...
    def contains(self, k: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        True when k lies in one of the intervals.
        """
    @property
    def crossings(self) -> list[GainCrossing]:
        """
        GainCrossing objects in [kmin, kmax], increasing in k.
        """
    @property
    def intervals(self) -> list[GainInterval]:
        """
        Disjoint GainInterval objects, increasing.
        """
def count_right_half_plane(p: typing.Any) -> int:
    """
    Number of roots of p (coefficients HIGHEST DEGREE FIRST) with positive real part.
    """
def hurwitz_minors(p: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    The leading principal minors Delta_1..Delta_n of the Hurwitz matrix of p
    (coefficients HIGHEST DEGREE FIRST, leading coefficient > 0): all positive <=> Hurwitz.
    """
def is_hurwitz(p: typing.Any) -> bool:
    """
    True when every root of p (coefficients HIGHEST DEGREE FIRST) has negative real part.
    """
def roots(p: typing.Any, *, strip_leading_zeros: bool = False, return_error: bool = False) -> typing.Any:
    """
    All complex roots of p, coefficients HIGHEST DEGREE FIRST (as numpy.roots).
    
    Order: real part descending, ties by |imag| ascending; a conjugate pair is adjacent,
    +imag first, and exactly conjugate. Exact trailing zero coefficients give exact zero
    roots. A zero leading coefficient is an error unless strip_leading_zeros=True (then the
    degree drops). With return_error=True returns (roots, error_bound): error_bound[i] is
    the radius of a disc around roots[i] that contains a root of p (Newton inclusion from
    a running error bound; 0 for exact zero roots, large or inf at multiple roots).
    Method: Aberth-Ehrlich simultaneous iteration (closed forms for degree <= 2).
    """
def roots_batch(descending_coeffs: typing.Any, *, threads: typing.SupportsInt | typing.SupportsIndex = 0) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, n]"]:
    """
    Roots of many polynomials of one degree d: descending_coeffs is (n, d+1), one
    polynomial per row, HIGHEST DEGREE FIRST, every leading coefficient nonzero. Returns an
    (n, d) complex array, row i = roots(descending_coeffs[i])
    (same order, bit-identical for any `threads`). threads=0: all hardware threads.
    Releases the GIL; safe to call from several Python threads.
    """
def roots_sweep(p0: typing.Any, p1: typing.Any, ks: typing.Any, *, threads: typing.SupportsInt | typing.SupportsIndex = 0) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, n]"]:
    """
    Roots of p0 + k p1 for every k in the 1-D `ks`: a (len(ks), d) complex array, row j =
    roots(p0 + ks[j] * p1) in the documented order (no branch tracking), d = the larger
    degree of p0, p1 without leading zeros. Coefficients HIGHEST DEGREE FIRST. Raises
    InvalidArgumentError naming the entry of ks at which the leading coefficient of
    p0 + k p1 vanishes. threads=0: all hardware threads. Releases the GIL.
    """
def routh_array(p: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    The textbook Routh array of p (coefficients HIGHEST DEGREE FIRST, leading coefficient
    made positive), for display: (degree + 1) rows, degree // 2 + 1 columns, row 0 =
    coeffs[0::2], row 1 = coeffs[1::2]; a row of zeros is replaced by the derivative of the
    auxiliary polynomial, a zero pivot by eps * max|row| (routh_count does not use it).
    """
def routh_count(p: typing.Any) -> RouthCount:
    """
    RouthCount of p (coefficients HIGHEST DEGREE FIRST): how many roots lie left of, on,
    and right of the imaginary axis, with multiplicity, by the Routh criterion in its exact
    Sturm-chain form (zero pivots and rows of zeros handled without epsilon; double-double
    arithmetic when a sign is uncertain). Leading zeros are ignored.
    """
def stability_degree(p: typing.Any) -> float:
    """
    The stability degree -max Re(root) of p (coefficients HIGHEST DEGREE FIRST), from
    roots(): positive iff p is Hurwitz.
    """
def stable_gain_intervals(p0: typing.Any, p1: typing.Any, kmin: typing.SupportsFloat | typing.SupportsIndex, kmax: typing.SupportsFloat | typing.SupportsIndex) -> StableGainSet:
    """
    The gains k in [kmin, kmax] for which p0 + k p1 is Hurwitz (coefficients HIGHEST
    DEGREE FIRST), found from the crossing gains rather than by sampling: a real root
    through 0, a pair through +-i*omega (positive roots of Im(p0(iw) conj p1(iw))), or the
    leading coefficient vanishing; one Hurwitz test between consecutive crossings. Ends at
    a crossing are open, kmin/kmax and degree-drop points are closed when stable.
    Releases the GIL.
    """
