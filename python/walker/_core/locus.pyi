"""
Root-locus sweeps over an affine parameter
"""
from __future__ import annotations
import numpy
import numpy.typing
import typing
import walker._core.hexapod
__all__: list[str] = ['AffineQep', 'RootLocus', 'branch_power_fits', 'gain_family', 'imaginary_axis_crossings', 'imaginary_axis_crossings_batch', 'root_locus', 'root_locus_batch', 'stable_intervals']
class AffineQep:
    """
    Q(z; p) = z²(M0 + p M1) + z(D0 + p D1) + (K0 + p K1): any parameter that enters the mass, damping and stiffness affinely (k, a damping scale, a stiffness scale).
    
    AffineQep(M0, D0, K0, *, M1=None, D1=None, K1=None): real n x n matrices; M1, D1, K1 None are zero. Validated (finite, square, equal sizes) with messages naming the matrix. Pickles as plain arrays.
    """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]]:
        ...
    def __init__(self, M0: typing.Any, D0: typing.Any, K0: typing.Any, *, M1: typing.Any = None, D1: typing.Any = None, K1: typing.Any = None) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def D0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Damping at p = 0 (n x n).
        """
    @property
    def D1(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Damping slope dD/dp (n x n).
        """
    @property
    def K0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Stiffness at p = 0 (n x n).
        """
    @property
    def K1(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Stiffness slope dK/dp (n x n).
        """
    @property
    def M0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Mass at p = 0 (n x n).
        """
    @property
    def M1(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Mass slope dM/dp (n x n).
        """
class RootLocus:
    """
    Tracked branches: roots[i, b] is branch b at p[i] (columns continuous in p).
    """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int, int, int]:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def forced_steps(self) -> int:
        """
        Steps accepted at the minimum step although above tolerance.
        """
    @property
    def internal_steps(self) -> int:
        """
        Accepted continuation steps from p[0] to p[-1]: the adaptive sweep len(p) - 1; a grid len(p) - 1 plus the steps taken between its points (as many as the certified tracking needs).
        """
    @property
    def max_predictor_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Per branch: max over the steps of predictor_error / (1 + |z|) (2n,).
        """
    @property
    def p(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The parameter values (n_p,), increasing (the adaptive sweep's points).
        """
    @property
    def predictor_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        |z_pred - z| per step and branch (n_p, 2n); row 0 is 0.
        """
    @property
    def rejected_steps(self) -> int:
        """
        Rejected trial steps (tolerance, uncertified assignment, event refinement; on a grid also the values-only steps that were not certified).
        """
    @property
    def roots(self) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, n]"]:
        """
        (n_p, 2n) complex: column b is branch b.
        """
    @property
    def slope(self) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, n]"]:
        """
        dz/dp per point and branch (n_p, 2n) from the eigenvectors (NaN where skipped).
        """
def branch_power_fits(locus: RootLocus, p_from: typing.SupportsFloat | typing.SupportsIndex) -> list:
    """
    Per branch of the RootLocus locus, |z| ≈ c p^e fitted over p >= p_from: (exponent, coefficient, residual) (the fast roots grow like √k).
    """
def gain_family(model: walker._core.hexapod.SmallMotionModel) -> AffineQep:
    """
    The SmallMotionModel model (1.6) swept in the force-feedback gain k: an AffineQep with M, D fixed,
    K(k) = K0 + k K1 (symmetric form, hexapod.md §3).
    """
def imaginary_axis_crossings(family: typing.Any, pmin: typing.SupportsFloat | typing.SupportsIndex, pmax: typing.SupportsFloat | typing.SupportsIndex, *, threads: typing.SupportsInt | typing.SupportsIndex = 0, crossing_rtol: typing.SupportsFloat | typing.SupportsIndex = 1e-12, grid: typing.SupportsInt | typing.SupportsIndex = 0, sweep_tol: typing.SupportsFloat | typing.SupportsIndex = 0.01, locus: RootLocus | None = None) -> list:
    """
    Every p in [pmin, pmax] where a tracked branch crosses the imaginary axis, bracketed on the adaptive sweep (tolerance sweep_tol; steps with a sign change of Re z, or two hidden in a cubic Hermite interpolant, are split) and refined by Newton on the critical eigenvalue (dRe z/dp from the QEP eigenvalue derivative, bisection safeguard): dicts with p, omega (crossing frequency), branch, direction, z, dre_dp, multiplicity. grid > 0: bracket on a uniform grid of that many points instead of the adaptive sweep; locus=L: bracket on the steps of a locus already computed for this family (e.g. root_locus(family, (pmin, pmax), tol=...); pmin, pmax are then not used).
    
    family: AffineQep or SmallMotionModel; threads: C++ threads (0: all cores); crossing_rtol: relative tolerance of the Newton refinement in p.
    """
def imaginary_axis_crossings_batch(families: typing.Any, pmin: typing.SupportsFloat | typing.SupportsIndex, pmax: typing.SupportsFloat | typing.SupportsIndex, *, threads: typing.SupportsInt | typing.SupportsIndex = 0, crossing_rtol: typing.SupportsFloat | typing.SupportsIndex = 1e-12, sweep_tol: typing.SupportsFloat | typing.SupportsIndex = 0.01) -> list:
    """
    imaginary_axis_crossings of every family in one call (families spread over C++ threads): a list of crossing lists in input order, each equal to the one-by-one call. families: AffineQep / SmallMotionModel list; pmin, pmax, crossing_rtol, sweep_tol as imaginary_axis_crossings.
    """
def root_locus(family: typing.Any, ps: typing.Any, *, tol: typing.SupportsFloat | typing.SupportsIndex = 0.0, threads: typing.SupportsInt | typing.SupportsIndex = 0, vector_weight: typing.SupportsFloat | typing.SupportsIndex = 1.0, method: str = 'auto', vectors: bool = False, max_points: typing.SupportsInt | typing.SupportsIndex = 200000) -> RootLocus:
    """
    Root locus with tracked branches. `ps` a grid of parameter values, or (pmin, pmax) with tol > 0 for the adaptive sweep (the points it used are in .p; RuntimeError beyond max_points). Tracking: predictor from the left/right eigenvectors plus optimal assignment with an eigenvector correlation term (never greedy), each step accepted only when its assignment is certified (every branch's new root 4x nearer to its prediction than any other candidate; a real-axis collision passes as a pair). On a grid the points are output points: between two of them the branches are continued by as many internal steps as that needs (.internal_steps; walker.NumericalError naming p if a step cannot be certified even at the minimum step, or if more than max_points internal steps are needed). Grid steps certified by a 4x distance margin to a quadratic extrapolation (then provably the optimal assignment) cost one eigenvalue solve unless vectors=True (.slope is NaN there). Eigenproblems on `threads` C++ threads (0: all cores); results do not depend on the thread count.
    
    family: AffineQep or SmallMotionModel (swept in k); vector_weight: weight of the eigenvector correlation term in the assignment; method: 'auto', 'companion' or 'qz' (as quadratic_eigen). Returns a RootLocus.
    """
def root_locus_batch(families: typing.Any, ps: typing.Any, *, tol: typing.SupportsFloat | typing.SupportsIndex = 0.0, threads: typing.SupportsInt | typing.SupportsIndex = 0, vectors: bool = False) -> list[RootLocus]:
    """
    root_locus of every family (same ps / tol) in one call: the families are spread over `threads` C++ threads (each swept on one); every result equals the one-by-one call. A list in input order.
    families: AffineQep / SmallMotionModel list; vectors: as root_locus.
    """
def stable_intervals(family: typing.Any, pmin: typing.SupportsFloat | typing.SupportsIndex, pmax: typing.SupportsFloat | typing.SupportsIndex, *, threads: typing.SupportsInt | typing.SupportsIndex = 0, crossings: typing.Any = None) -> list:
    """
    The p intervals in [pmin, pmax] where every root of the family (AffineQep or SmallMotionModel) has Re z < 0: (lower, upper, lower_closed, upper_closed) tuples, from imaginary_axis_crossings on `threads` C++ threads; crossings=: the list imaginary_axis_crossings already returned for this family on a range covering [pmin, pmax] (e.g. bracketed on a locus with locus=L: one sweep for the locus, the crossings and the intervals); only each entry's p is read.
    """
