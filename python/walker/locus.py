"""Root-locus sweeps over the force-feedback gain or any affine parameter (C++ ``walker::locus``).

A family Q(z; p) = z²M(p) + zD(p) + K(p) with M, D, K affine in p (:class:`AffineQep`; a
:class:`walker.hexapod.SmallMotionModel` is swept in its gain k, :func:`gain_family`).

* :func:`root_locus` — all roots per p as an (n_p × 2n) array whose columns are *branches*,
  continuous in p: tracked by the first-order predictor dz/dp = −vᴴQ_p u / vᴴ(2zM + D)u from
  the left/right eigenvectors plus an optimal assignment with an eigenvector-correlation term
  (never greedy nearest-neighbour sorting, which jumps branches at crossings). On a given grid,
  or adaptively on (pmin, pmax) with ``tol`` (the points used are returned). The eigenproblems
  run on C++ threads; the result does not depend on the thread count.
* :func:`imaginary_axis_crossings` — every stability boundary in [pmin, pmax], bracketed on
  the tracked branches and refined by Newton on the critical eigenvalue to 1e-12 relative in
  p, with the crossing frequency and direction; :func:`stable_intervals`.
* :func:`branch_power_fits` — |z| ≈ c pᵉ per branch for large p (the fast roots grow like √k).

:class:`AffineQep` and :class:`RootLocus` pickle as plain arrays, so sweeps over many models
can run on any :class:`concurrent.futures.Executor` (processes, dask, Ray).
"""
from ._core.locus import (  # noqa: F401
    AffineQep,
    RootLocus,
    branch_power_fits,
    gain_family,
    imaginary_axis_crossings,
    root_locus,
    stable_intervals,
)

__all__ = [
    "AffineQep",
    "RootLocus",
    "gain_family",
    "root_locus",
    "imaginary_axis_crossings",
    "stable_intervals",
    "branch_power_fits",
]
