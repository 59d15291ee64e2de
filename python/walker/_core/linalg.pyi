"""
Dense linear algebra: the quadratic eigenvalue problem
"""
from __future__ import annotations
import numpy
import numpy.typing
import typing
__all__: list[str] = ['QepResult', 'QuadraticEigenSolver', 'quadratic_eigen']
class QepResult:
    """
    Eigenvalues (and optionally eigenvectors) of Q(z) = z^2 M + z D + K.
    
    values: the 2n eigenvalues, real part descending, ties by |imag| ascending, conjugate
    pairs adjacent (+imag first, exactly conjugate); infinite eigenvalues (QZ path, M
    singular) last, as complex(inf, 0). right/left: n x 2n, column j belongs to values[j],
    unit 2-norm, left satisfies y^H Q(z) = 0 (empty (0, 0) arrays unless requested).
    backward_error[j] = ||Q(z)v|| / ((|z|^2||M|| + |z|||D|| + ||K||)||v||) (with
    eigenvectors, else empty); condition[j]: the eigenvalue condition number (needs left and
    right eigenvectors, else empty). method: 'companion' or 'qz', the path taken.
    Arrays are read-only views into the result.
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def backward_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Normwise backward error of each eigenpair (with eigenvectors, else empty).
        """
    @property
    def condition(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Eigenvalue condition numbers (with left and right eigenvectors, else empty).
        """
    @property
    def left(self) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, n]"]:
        """
        Left eigenvectors y^H Q(z) = 0, n x 2n, or (0, 0).
        """
    @property
    def mass_rcond(self) -> float:
        """
        Reciprocal 1-norm condition estimate of M (decides method='auto').
        """
    @property
    def method(self) -> str:
        """
        The path taken: 'companion' or 'qz'.
        """
    @property
    def right(self) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, n]"]:
        """
        Right eigenvectors, n x 2n (column j for values[j]), or (0, 0).
        """
    @property
    def values(self) -> typing.Annotated[numpy.typing.NDArray[numpy.complex128], "[m, 1]"]:
        """
        The 2n eigenvalues (complex; ordered as described above).
        """
class QuadraticEigenSolver:
    """
    Reusable QEP workspace for sweeps: set_mass_damping(M, D) once, then
    compute_stiffness(K) or compute_affine(K0, K1, k) per stiffness (M's LU and M^-1 D are
    reused); compute(M, D, K) solves one problem. Options as quadratic_eigen. Each call
    returns a new QepResult. Safe to share between threads (calls are serialised).
    """
    def __init__(self, n: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        """
        Workspace for size n (0: allocate on first use).
        """
    def __repr__(self) -> str:
        ...
    def compute(self, M: typing.Any, D: typing.Any, K: typing.Any, *, eigenvectors: bool = False, left_eigenvectors: bool = False, method: str = 'auto', scale: bool = True) -> QepResult:
        """
        Solve one QEP (z^2 M + z D + K) v = 0 (factorises M; M, D, K n x n, stored for
        later calls); eigenvectors, left_eigenvectors, method and scale as quadratic_eigen.
        """
    def compute_affine(self, K0: typing.Any, K1: typing.Any, k: typing.SupportsFloat | typing.SupportsIndex, *, eigenvectors: bool = False, left_eigenvectors: bool = False, method: str = 'auto', scale: bool = True) -> QepResult:
        """
        Solve with the stored M, D and K = K0 + k K1 (K0, K1 n x n, k a scalar);
        eigenvectors, left_eigenvectors, method and scale as quadratic_eigen.
        """
    def compute_stiffness(self, K: typing.Any, *, eigenvectors: bool = False, left_eigenvectors: bool = False, method: str = 'auto', scale: bool = True) -> QepResult:
        """
        Solve with the stored M, D and stiffness K (n x n); eigenvectors, left_eigenvectors,
        method ('auto', 'companion', 'qz') and scale as quadratic_eigen. Returns a QepResult.
        """
    def set_mass_damping(self, M: typing.Any, D: typing.Any) -> None:
        """
        Store and factorise the n x n mass M and damping D used by compute_stiffness and
        compute_affine.
        """
    @property
    def mass_rcond(self) -> float:
        """
        Reciprocal 1-norm condition estimate of the stored M.
        """
    @property
    def size(self) -> int:
        """
        n of the stored M, D (0 before set_mass_damping / compute).
        """
def quadratic_eigen(M: typing.Any, D: typing.Any, K: typing.Any, *, eigenvectors: bool = False, left_eigenvectors: bool = False, method: str = 'auto', scale: bool = True, balance: bool = True, condition_numbers: bool = False) -> QepResult:
    """
    Eigenvalues of the quadratic eigenvalue problem (z^2 M + z D + K) v = 0 for real square
    n x n M, D, K (general, non-symmetric allowed): a QepResult with 2n eigenvalues.
    
    method='auto' takes the companion linearisation [[0, E], [-M^-1 K, -M^-1 D]] (balanced,
    Eigen::EigenSolver) when the reciprocal condition estimate of M exceeds 1e-10, and the QZ
    algorithm on the pencil [[0, E], [-K, -D]] - z [[E, 0], [0, M]] otherwise; 'companion'
    / 'qz' force a path (a singular M needs 'qz' or 'auto'; 'companion' raises
    NumericalError). scale=True applies Fan-Lin-Van Dooren scaling, balance=True diagonal
    balancing of the companion matrix. eigenvectors=True adds right eigenvectors and
    backward errors; left_eigenvectors=True left eigenvectors; condition numbers come with
    both (or condition_numbers=True, which implies both). Norms are Frobenius norms.
    Releases the GIL. Bad input (not 2-D, not square, different sizes, NaN/Inf) raises
    InvalidArgumentError / DimensionError naming 'M', 'D' or 'K'.
    """
