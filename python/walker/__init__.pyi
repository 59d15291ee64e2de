"""Type stubs of the walker package."""
from . import biped as biped
from . import hexapod as hexapod
from . import linalg as linalg
from . import locus as locus
from . import models as models
from . import ode as ode
from . import plot as plot
from . import poly as poly

__all__ = [
    "Error",
    "InvalidArgumentError",
    "DimensionError",
    "NumericalError",
    "SolverError",
    "poly",
    "ode",
    "linalg",
    "hexapod",
    "biped",
    "locus",
    "models",
    "plot",
    "__version__",
]
__version__: str

class Error(Exception):
    """Base class of every exception walker raises."""

class InvalidArgumentError(Error, ValueError):
    """An argument is unusable (wrong size, NaN/Inf, not SPD, out of range)."""

class DimensionError(InvalidArgumentError):
    """An argument has the wrong dimensions."""

class NumericalError(Error, RuntimeError):
    """A computation on valid input could not deliver a trustworthy result."""

class SolverError(NumericalError):
    """An external solver (SUNDIALS CVODE) failed."""

    flag: int
    flag_name: str
