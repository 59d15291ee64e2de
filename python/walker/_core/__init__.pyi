"""
walker compiled core (use the walker package, not this module directly)
"""
from __future__ import annotations
from walker import DimensionError
from walker import Error
from walker import InvalidArgumentError
from walker import NumericalError
from walker import SolverError
from . import poly
from . import ode
from . import linalg
from . import hexapod
from . import biped
from . import locus
__all__: list[str] = ['DimensionError', 'Error', 'InvalidArgumentError', 'NumericalError', 'SolverError', 'biped', 'hexapod', 'linalg', 'locus', 'ode', 'poly']
__version__: str
