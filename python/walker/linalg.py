"""Dense linear algebra: the quadratic eigenvalue problem (C++ ``walker::linalg``).

:func:`quadratic_eigen` solves ``(z**2 M + z D + K) v = 0`` for real square ``n x n`` matrices
``M``, ``D``, ``K`` (general; non-symmetric allowed) and returns a :class:`QepResult` with the
``2n`` eigenvalues.

Method
    ``method="auto"`` takes the companion linearisation ``[[0, E], [-M^-1 K, -M^-1 D]]``
    (solved with an LU of ``M``, never an explicit inverse) when ``M`` is well conditioned,
    and the QZ algorithm on the pencil ``[[0, E], [-K, -D]] - z [[E, 0], [0, M]]`` otherwise;
    ``"companion"`` and ``"qz"`` force a path. ``scale=True`` (default) applies the
    Fan–Lin–Van Dooren (2004) scaling, which matters for badly scaled problems (stiff legs,
    ``||K|| ~ 1e8`` next to ``||M|| ~ 10``). See the C++ ``walker/linalg/quadratic_eigen.hpp``
    for thresholds and references.

Sweeps
    :class:`QuadraticEigenSolver` keeps the workspace (and ``M``'s LU) between calls:
    ``set_mass_damping(M, D)`` once, then ``compute_affine(K0, K1, k)`` per gain.

Order
    Eigenvalues sorted by real part descending, ties by ``|imag|`` ascending; conjugate pairs
    adjacent, ``+imag`` first, exactly conjugate; infinite eigenvalues (QZ path with a
    singular ``M``) last, as ``complex(inf, 0)``. Eigenvector columns follow the same order.

Singular and nearly singular ``M`` (stated behaviour)
    Infinite eigenvalues are never dropped: ``values`` always has ``2n`` entries. With a nearly
    singular ``M`` the eigenvalues that grow like ``1/sigma_min(M)`` are returned finite while
    the QZ pencil can resolve them (``M = diag(1, 1e-12)``: ``-1e12``) and as ``complex(inf, 0)``
    beyond (``diag(1, 1e-20)``). ``method="companion"`` raises :class:`walker.NumericalError`
    naming ``'M'`` when ``M`` is singular or numerically singular (reciprocal condition
    estimate <= machine epsilon); it never switches to QZ silently. Repeated eigenvalues:
    semisimple ones are accurate to rounding; defective ones only to ``~sqrt(eps)``, with tiny
    backward errors and large ``condition`` numbers.

Error contract
    Bad input (not 2-D, not square, different sizes, NaN/Inf, complex entries, unknown
    ``method``) raises :class:`walker.InvalidArgumentError` (a :class:`ValueError`;
    :class:`walker.DimensionError` for shapes) whose message names ``'M'``, ``'D'`` or ``'K'``.
    :func:`quadratic_eigen` releases the GIL and may be called from several threads at once.
"""
from ._core.linalg import (  # noqa: F401
    QepResult,
    QuadraticEigenSolver,
    quadratic_eigen,
)

__all__ = [
    "QepResult",
    "QuadraticEigenSolver",
    "quadratic_eigen",
]
