"""Type stubs of walker.plot."""
from pathlib import Path
from typing import Any, Callable, Dict, Mapping, Optional, Sequence, Tuple, Union

import numpy.typing as npt
from matplotlib.axes import Axes
from matplotlib.figure import Figure, FigureBase

from .biped import PeriodicGait
from .hexapod import IsotropicModel, SmallMotionModel, StabilityMap
from .locus import RootLocus, StanceBoundaries

__all__ = [
    "momentum_parabola",
    "theta_psi",
    "spin",
    "periodic_dependence",
    "frequency_responses",
    "stability_maps",
    "stability_map_outputs",
    "root_locus",
    "locus_limits",
    "stance_boundary",
    "transient",
    "stiff_family",
    "save",
]

# one (low, high) pair, or (for a function drawing several axes) one pair or None per axes
_Lim = Optional[Sequence[float]]
_Lims = Optional[Union[Sequence[float], Sequence[Optional[Sequence[float]]]]]

def save(fig: Union[Figure, Axes], path: Union[str, Path], dpi: float = ...) -> Path: ...

# ----------------------------------------------------------------- Beletsky's biped

def momentum_parabola(
    *, points: int = ..., title: Optional[str] = ..., fig: Optional[FigureBase] = ...,
    xlim: _Lims = ..., ylim: _Lims = ...
) -> Figure: ...
def theta_psi(
    n0: Union[float, PeriodicGait] = ..., n1: float = ..., K0: float = ..., *, points: int = ...,
    title: Optional[str] = ..., ax: Optional[Axes] = ..., xlim: _Lim = ..., ylim: _Lim = ...
) -> Axes: ...
def spin(
    n0: float = ..., n1_values: Sequence[float] = ..., K0: float = ..., steps: int = ..., *,
    points_per_step: int = ..., approximation: bool = ..., title: Optional[str] = ...,
    ax: Optional[Axes] = ..., xlim: _Lim = ..., ylim: _Lim = ...
) -> Axes: ...
def periodic_dependence(
    parameter: str = ..., values: Optional[Sequence[float]] = ..., fixed: float = ...,
    K0: float = ..., *, points: int = ..., title: Optional[str] = ...,
    fig: Optional[FigureBase] = ..., xlim: _Lims = ..., ylim: _Lims = ...
) -> Figure: ...

# ----------------------------------------------------------------- the hexapod

def frequency_responses(
    model: Union[IsotropicModel, SmallMotionModel],
    gains: Sequence[float] = ...,
    freq_hz: Optional[npt.ArrayLike] = ...,
    *,
    forces: Optional[npt.ArrayLike] = ...,
    output: int = ...,
    mode: Optional[int] = ...,
    title: Optional[str] = ...,
    fig: Optional[FigureBase] = ...,
    xlim: _Lims = ...,
    ylim: _Lims = ...,
) -> Figure: ...
def stability_map_outputs(color: str = ...) -> Tuple[str, ...]: ...
def stability_maps(
    maps: Union[StabilityMap, Mapping[str, StabilityMap], Sequence[StabilityMap]],
    gain_index: int = ..., color: str = ..., l2: Optional[float] = ...,
    title: Optional[str] = ..., *, fig: Optional[FigureBase] = ..., xlim: _Lims = ...,
    ylim: _Lims = ...
) -> Figure: ...
def locus_limits(
    locus: RootLocus, crossings: Optional[Sequence[Mapping[str, Any]]] = ...
) -> Tuple[Tuple[float, float], Tuple[float, float]]: ...
def root_locus(
    locus: RootLocus, crossings: Optional[Sequence[Mapping[str, Any]]] = ...,
    xlim: _Lim = ..., title: Optional[str] = ..., *, parameter: str = ...,
    ax: Optional[Axes] = ..., ylim: _Lim = ...
) -> Axes: ...
def stance_boundary(
    sb: StanceBoundaries, l2: Optional[float] = ..., title: Optional[str] = ..., *,
    fig: Optional[FigureBase] = ..., xlim: _Lims = ..., ylim: _Lims = ...
) -> Figure: ...
def stiff_family(iso: IsotropicModel, lam: float) -> SmallMotionModel: ...
def transient(
    iso: IsotropicModel, k: float, force: Sequence[float], t_end: float = ...,
    progress: Optional[Callable[[str], None]] = ..., *, lambdas: Sequence[float] = ...,
    boundary_layer: float = ..., samples: int = ..., fig: Optional[FigureBase] = ...,
    xlim: _Lims = ..., ylim: _Lims = ...
) -> Tuple[Figure, Dict[str, Any]]: ...
