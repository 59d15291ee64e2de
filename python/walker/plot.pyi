"""Type stubs of walker.plot."""
from pathlib import Path
from typing import Any, Callable, Dict, Mapping, Optional, Sequence, Tuple, Union

import numpy.typing as npt
from matplotlib.figure import Figure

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
    "stance_boundary",
    "transient",
    "stiff_family",
    "save",
]

def save(fig: Figure, path: Union[str, Path], dpi: float = ...) -> Path: ...

# ----------------------------------------------------------------- Beletsky's biped

def momentum_parabola(*, points: int = ..., title: Optional[str] = ...) -> Figure: ...
def theta_psi(
    n0: float = ..., n1: float = ..., K0: float = ..., *, points: int = ...,
    title: Optional[str] = ...
) -> Figure: ...
def spin(
    n0: float = ..., n1_values: Sequence[float] = ..., K0: float = ..., steps: int = ..., *,
    points_per_step: int = ..., approximation: bool = ..., title: Optional[str] = ...
) -> Figure: ...
def periodic_dependence(
    parameter: str = ..., values: Optional[Sequence[float]] = ..., fixed: float = ...,
    K0: float = ..., *, points: int = ..., title: Optional[str] = ...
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
) -> Figure: ...
def stability_map_outputs(color: str = ...) -> Tuple[str, ...]: ...
def stability_maps(
    maps: Mapping[str, StabilityMap], gain_index: int = ..., color: str = ...,
    l2: Optional[float] = ..., title: Optional[str] = ...
) -> Figure: ...
def root_locus(
    locus: RootLocus, crossings: Optional[Sequence[Mapping[str, Any]]] = ...,
    xlim: Optional[Sequence[float]] = ..., title: Optional[str] = ..., *, parameter: str = ...
) -> Figure: ...
def stance_boundary(
    sb: StanceBoundaries, l2: Optional[float] = ..., title: Optional[str] = ...
) -> Figure: ...
def stiff_family(iso: IsotropicModel, lam: float) -> SmallMotionModel: ...
def transient(
    iso: IsotropicModel, k: float, force: Sequence[float], t_end: float = ...,
    progress: Optional[Callable[[str], None]] = ..., *, lambdas: Sequence[float] = ...,
    boundary_layer: float = ..., samples: int = ...
) -> Tuple[Figure, Dict[str, Any]]: ...
