"""Type stubs of walker.models."""
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import InvalidArgumentError
from .biped import (BalancerMotion, BalancerState, Body, FootprintTrack, GaitParameters, GaitPhysical,
                    PeriodicGait, SuspensionTrajectory)
from .hexapod import PhysicalHexapod, SmallMotionModel

__all__ = [
    "ModelFileError",
    "HexapodFile",
    "MatrixFile",
    "BipedFile",
    "BUILTIN",
    "load",
    "loads",
    "dumps",
]

BUILTIN: Dict[str, str]
KINDS: Tuple[str, ...]
MSU_STANCE: Tuple[float, float]
BELETSKY: Dict[str, Any]

class ModelFileError(InvalidArgumentError):
    """A model file is invalid: str(e) == f"{file}: {key}: {reason}"."""

    file: Optional[str]
    key: str
    reason: str
    def __init__(self, file: Optional[str], key: str, reason: str) -> None: ...

class HexapodFile:
    """A physical hexapod file (kind = "physical_hexapod")."""

    name: str
    machine: PhysicalHexapod
    reach: float
    depth: float
    stance_legs: Optional[List[int]]
    source: str
    def __init__(self, name: str, machine: PhysicalHexapod, reach: float, depth: float,
                 stance_legs: Optional[List[int]], source: str) -> None: ...
    def build(self) -> Dict[str, Any]: ...
    def small_motion_model(self) -> SmallMotionModel: ...

class MatrixFile:
    """A generic small-motion model file (kind = "matrix")."""

    name: str
    model: SmallMotionModel
    source: str
    def __init__(self, name: str, model: SmallMotionModel, source: str) -> None: ...
    def small_motion_model(self) -> SmallMotionModel: ...

class BipedFile:
    """A biped file (kind = "biped")."""

    name: str
    body: Body
    V: float
    T: float
    z0: float
    x0: float
    y0: float
    Delta0: Optional[float]
    double_support: float
    transfer: Optional[str]
    leg_lengths: Tuple[float, ...]
    knee: str
    reference: Tuple[float, float, float]
    ankle_direction: Tuple[float, float, float]
    friction: float
    require_push: bool
    normal: Tuple[float, float, float]
    theta0: float
    source: str
    def __init__(self, name: str, body: Body, V: float, T: float, z0: float, x0: float, y0: float,
                 Delta0: Optional[float], double_support: float, transfer: Optional[str],
                 leg_lengths: Tuple[float, ...], knee: str, reference: Tuple[float, float, float],
                 ankle_direction: Tuple[float, float, float], friction: float, require_push: bool,
                 normal: Tuple[float, float, float], theta0: float, source: str) -> None: ...
    @property
    def weight(self) -> float: ...
    @property
    def offset(self) -> float: ...
    def symmetric_inertia(self) -> Tuple[float, float]: ...
    def gait_physical(self) -> GaitPhysical: ...
    def parameters(self) -> GaitParameters: ...
    def trajectory(self) -> SuspensionTrajectory: ...
    def track(self, steps: int) -> FootprintTrack: ...
    def periodic_gait(self, theta0: Optional[float] = ...) -> PeriodicGait: ...
    def initial_state(self, gait: PeriodicGait) -> BalancerState: ...
    def simulate(self, periods: float = ..., samples_per_period: int = ...,
                 gait: Optional[PeriodicGait] = ..., **options: Any
                 ) -> Tuple[BalancerMotion, FootprintTrack, npt.NDArray[np.float64]]: ...
    def feasibility(self, motion: BalancerMotion, track: FootprintTrack) -> Dict[str, Any]: ...
    def leg_motion(self, motion: BalancerMotion, track: FootprintTrack, leg: int) -> Dict[str, Any]: ...

ModelFile = Union[HexapodFile, MatrixFile, BipedFile]

def load(source: Union[str, Path]) -> ModelFile: ...
def loads(text: str, source: str = ...) -> ModelFile: ...
def dumps(model: ModelFile) -> str: ...
