"""Root-locus sweeps over the force-feedback gain or any affine parameter (C++ ``walker::locus``).

A family Q(z; p) = z²M(p) + zD(p) + K(p) with M, D, K affine in p (:class:`AffineQep`; a
:class:`walker.hexapod.SmallMotionModel` is swept in its gain k, :func:`gain_family`).

* :func:`root_locus` — all roots per p as an (n_p × 2n) array whose columns are *branches*,
  continuous in p: tracked by the predictor dz/dp = −vᴴQ_p u / vᴴ(2zM + D)u from the left/right
  eigenvectors plus an optimal assignment with an eigenvector-correlation term (never greedy
  nearest-neighbour sorting, which jumps branches at crossings), every step's assignment
  certified. On a given grid (its points are output points: the branches are continued between
  them by as many internal steps as certification needs, ``RootLocus.internal_steps``), or
  adaptively on (pmin, pmax) with ``tol`` (the points used are returned). The eigenproblems
  run on C++ threads; the result does not depend on the thread count.
* :func:`imaginary_axis_crossings` — every stability boundary in [pmin, pmax], bracketed on
  the tracked branches and refined by Newton on the critical eigenvalue to 1e-12 relative in
  p, with the crossing frequency and direction; :func:`stable_intervals`.
* :func:`branch_power_fits` — |z| ≈ c pᵉ per branch for large p (the fast roots grow like √k).
* Many families in one call: :func:`root_locus_batch`, :func:`imaginary_axis_crossings_batch`
  (C++ threads, one family per worker), or :func:`crossings_over` / :func:`loci_over` with any
  :class:`concurrent.futures.Executor` — a process pool, a ``dask.distributed`` client's
  ``client.get_executor()``, Ray's executor: :class:`AffineQep`, the hexapod models and
  :class:`RootLocus` pickle as plain arrays. :func:`stance_boundaries` sweeps the physical
  hexapod over a grid of stances.
"""
from __future__ import annotations

from dataclasses import dataclass as _dataclass, field as _field
from typing import TYPE_CHECKING as _TYPE_CHECKING

if _TYPE_CHECKING:  # annotations only (strings at run time: the module's public names stay its own)
    from concurrent.futures import Executor
    from typing import Any, Callable, Dict, List, Optional, Sequence

import numpy as np

from ._core.locus import (  # noqa: F401
    AffineQep,
    RootLocus,
    branch_power_fits,
    gain_family,
    imaginary_axis_crossings,
    imaginary_axis_crossings_batch,
    root_locus,
    root_locus_batch,
    stable_intervals,
)

__all__ = [
    "AffineQep",
    "RootLocus",
    "gain_family",
    "root_locus",
    "root_locus_batch",
    "imaginary_axis_crossings",
    "imaginary_axis_crossings_batch",
    "stable_intervals",
    "branch_power_fits",
    "crossings_over",
    "loci_over",
    "StanceBoundaries",
    "stance_boundaries",
]



# ------------------------------------------------------------------ executor tasks (module level:
# they pickle by reference, so any process-based executor or cluster worker can run them)

def _crossings_task(args):
    family, pmin, pmax, kw = args
    return imaginary_axis_crossings(family, pmin, pmax, threads=1, **kw)


def _locus_task(args):
    family, ps, kw = args
    return root_locus(family, ps, threads=1, **kw)


def _stance_task(args):
    machine, reach, depth, stance_legs, kmin, kmax, kw = args
    from . import hexapod
    try:
        model = hexapod.build_model(machine, reach, depth, stance_legs)["model"]
    except ValueError:  # unreachable or near-singular stance: outside the workspace
        return None
    return imaginary_axis_crossings(model, kmin, kmax, threads=1, **kw)


def _family_list(families, function: str) -> list:
    """``list(families)``, or a TypeError naming the argument (not a bare 'not iterable')."""
    try:
        return list(families)
    except TypeError:
        raise TypeError(f"{function}: argument 'families' must be an iterable of AffineQep or "
                        f"SmallMotionModel objects, got {type(families).__name__}") from None


def _run(task, items: Sequence, executor: Optional[Executor], progress: Optional[Callable[[int, int], None]]) -> list:
    if executor is None:
        out = []
        for i, it in enumerate(items):
            out.append(task(it))
            if progress is not None:
                progress(i + 1, len(items))
        return out
    out = []
    for i, r in enumerate(executor.map(task, items)):  # results in input order
        out.append(r)
        if progress is not None:
            progress(i + 1, len(items))
    return out


def crossings_over(families: Sequence, pmin: float, pmax: float, *, executor: Optional[Executor] = None,
                   threads: int = 0, progress: Optional[Callable[[int, int], None]] = None, **kw) -> List[List[Dict[str, Any]]]:
    """:func:`imaginary_axis_crossings` of every family on [pmin, pmax], in input order.

    families: :class:`AffineQep` or :class:`walker.hexapod.SmallMotionModel` (swept in the gain k)
    objects; pmin, pmax: the parameter range. executor=None: :func:`imaginary_axis_crossings_batch`
    on ``threads`` C++ threads (GIL released); otherwise one task per family on the executor (e.g.
    ``dask.distributed.Client(...).get_executor()``). ``progress(done, total)`` is called as results
    arrive (it forces the per-family path); further keywords go to :func:`imaginary_axis_crossings`.
    The results are the same either way (each family's computation is deterministic)."""
    families = _family_list(families, "crossings_over")
    if executor is None and progress is None:
        return imaginary_axis_crossings_batch(families, pmin, pmax, threads=threads, **kw)
    return _run(_crossings_task, [(f, pmin, pmax, kw) for f in families], executor, progress)


def loci_over(families: Sequence, ps, *, executor: Optional[Executor] = None, threads: int = 0,
              progress: Optional[Callable[[int, int], None]] = None, **kw) -> List[RootLocus]:
    """:func:`root_locus` of every family (grid ``ps``, or (pmin, pmax) with ``tol=``), in input order.

    families: :class:`AffineQep` / :class:`walker.hexapod.SmallMotionModel` objects. executor=None:
    :func:`root_locus_batch` on ``threads`` C++ threads, otherwise one task per family on the executor;
    ``progress(done, total)`` is called as results arrive. Returns a list of :class:`RootLocus`."""
    families = _family_list(families, "loci_over")
    if executor is None and progress is None:
        return root_locus_batch(families, ps, threads=threads, **kw)
    return _run(_locus_task, [(f, ps, kw) for f in families], executor, progress)


@_dataclass
class StanceBoundaries:
    """Stability boundaries in k of the physical hexapod over a stance grid (every foot at reach ρ,
    depth h): the stable k-interval around ``k_ref`` (k = 0: no force feedback) ends at
    ``lower_boundary`` and ``upper_boundary`` — the nearest imaginary-axis crossings below and
    above k_ref (NaN: none in [kmin, kmax]). Arrays are (len(depths), len(reaches)); outside the
    workspace workspace is False, n_crossings -1 and the boundaries NaN.

    Fields: reaches, depths (the grid axes [m]); kmin, kmax, k_ref (gains, dimensionless);
    crossings (per stance the list of crossing dicts, None outside the workspace); workspace
    (bool); n_crossings (int); stable_at_ref (bool: every root has Re z < 0 at k_ref);
    lower_boundary, upper_boundary (gains; NaN when there is none or the stance is unstable at
    k_ref)."""
    reaches: np.ndarray
    depths: np.ndarray
    kmin: float
    kmax: float
    k_ref: float
    crossings: List[List[Optional[List[Dict[str, Any]]]]] = _field(repr=False)
    workspace: np.ndarray = _field(repr=False)        # bool
    n_crossings: np.ndarray = _field(repr=False)      # int, -1 outside
    stable_at_ref: np.ndarray = _field(repr=False)    # bool (False outside)
    lower_boundary: np.ndarray = _field(repr=False)   # NaN: none in [kmin, k_ref) or unstable at k_ref
    upper_boundary: np.ndarray = _field(repr=False)   # NaN: none in (k_ref, kmax] or unstable at k_ref


def stance_boundaries(machine, reaches, depths, kmin: float, kmax: float, *, k_ref: float = 0.0,
                      stance_legs=None, executor: Optional[Executor] = None, threads: int = 0,
                      progress: Optional[Callable[[int, int], None]] = None, **kw) -> StanceBoundaries:
    """Every imaginary-axis crossing in [kmin, kmax] of the machine's small-motion model at each
    stance of the reach × depth grid (``walker.hexapod.build_model``; stances outside the workspace
    are marked), and the stable interval around k_ref (in [kmin, kmax]). executor=None: the models
    are built here and swept by the C++ batch on ``threads`` threads; otherwise one task per stance
    on the executor (the machine pickles). ``progress(done, total)`` is called as results arrive.

    machine: :class:`walker.hexapod.PhysicalHexapod`; reaches, depths: 1-D arrays of foot reach ρ and
    depth h [m] (hexapod.md §6.2); kmin < kmax: the gain range of the crossing search (the
    model (1.6) swept in k); stance_legs: 0-based indices of the legs on the ground (None: all);
    further keywords go to :func:`imaginary_axis_crossings`. Returns a :class:`StanceBoundaries`."""
    from . import hexapod
    from ._core import InvalidArgumentError
    try:
        kmin, kmax, k_ref = float(kmin), float(kmax), float(k_ref)
    except (TypeError, ValueError):
        raise InvalidArgumentError(f"stance_boundaries: arguments 'kmin', 'kmax', 'k_ref' must be real "
                                   f"numbers, got {kmin!r}, {kmax!r}, {k_ref!r}") from None
    if not (np.isfinite(kmin) and np.isfinite(kmax) and kmin < kmax):
        raise ValueError(f"stance_boundaries: needs finite kmin < kmax, got [{kmin}, {kmax}]")
    if not (kmin <= k_ref <= kmax):
        raise ValueError(f"stance_boundaries: k_ref = {k_ref} is outside [{kmin}, {kmax}]")
    reaches = np.asarray(reaches, dtype=float).ravel()
    depths = np.asarray(depths, dtype=float).ravel()
    for name, v in (("reaches", reaches), ("depths", depths)):
        if v.size == 0 or not np.all(np.isfinite(v)):
            # (a NaN stance would otherwise be reported as "outside the workspace")
            raise ValueError(f"stance_boundaries: argument '{name}' must be a non-empty array of "
                             f"finite values, got {v!r}")
    grid = [(r, h) for h in depths for r in reaches]
    if executor is None:
        models, where = [], []
        for i, (r, h) in enumerate(grid):
            try:
                models.append(hexapod.build_model(machine, r, h, stance_legs)["model"])
                where.append(i)
            except ValueError:  # unreachable or near-singular stance: outside the workspace
                pass
        flat: List[Optional[list]] = [None] * len(grid)
        # (max(1, ...): with no stance in the workspace, range(0, 0, 0) raised ValueError)
        step = max(1, len(models)) if progress is None else max(1, len(models) // 20)
        done = 0
        for c0 in range(0, len(models), step):
            part = imaginary_axis_crossings_batch(models[c0:c0 + step], kmin, kmax, threads=threads, **kw)
            for i, cr in zip(where[c0:c0 + step], part):
                flat[i] = cr
            done += len(part)
            if progress is not None:
                progress(done, len(models))
    else:
        flat = _run(_stance_task, [(machine, r, h, stance_legs, kmin, kmax, kw) for r, h in grid],
                    executor, progress)
    shape = (len(depths), len(reaches))
    nr = len(reaches)
    crossings = [[flat[i * nr + j] for j in range(nr)] for i in range(len(depths))]
    ws = np.array([c is not None for c in flat]).reshape(shape)
    ncr = np.array([len(c) if c is not None else -1 for c in flat]).reshape(shape)
    stable = np.zeros(shape, dtype=bool)
    lower = np.full(shape, np.nan)
    upper = np.full(shape, np.nan)
    for idx, c in enumerate(flat):
        if c is None:
            continue
        i, j = divmod(idx, nr)
        model = hexapod.build_model(machine, grid[idx][0], grid[idx][1], stance_legs)["model"]
        stable[i, j] = bool(hexapod.is_stable(model, k_ref))  # one eigenproblem
        if not stable[i, j]:
            continue
        below = [x["p"] for x in c if x["p"] < k_ref]
        above = [x["p"] for x in c if x["p"] > k_ref]
        lower[i, j] = max(below) if below else np.nan
        upper[i, j] = min(above) if above else np.nan
    return StanceBoundaries(reaches, depths, float(kmin), float(kmax), float(k_ref), crossings, ws, ncr,
                            stable, lower, upper)
