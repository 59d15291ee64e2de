"""walker — dynamics and stability analysis of walking machines.

Submodules mirror the C++ namespaces:

* :mod:`walker.poly`    characteristic polynomials: roots, Hurwitz tests, stable gain intervals
* :mod:`walker.ode`     time-domain integration on SUNDIALS CVODE
* :mod:`walker.linalg`  dense linear algebra: the quadratic eigenvalue problem
* :mod:`walker.hexapod` small motions of a walking machine with force feedback
* :mod:`walker.biped`   biped walking: the 3-D balancer, the comfortable gait, the reduced model (4.7)
* :mod:`walker.locus`   root-locus sweeps: tracked branches, exact stability boundaries
* :mod:`walker.models`  TOML model files (physical hexapod, matrix model, biped) and the built-in machines
* :mod:`walker.plot`    the papers' figures as matplotlib Figures (no pyplot state)

The ``walker`` command (:mod:`walker.cli`): ``walker reproduce``, ``walker hexapod ...``, ``walker biped ...``.

Every exception walker raises derives from :class:`walker.Error`; bad arguments raise
:class:`walker.InvalidArgumentError` (a :class:`ValueError`), numerical failures
:class:`walker.NumericalError` (a :class:`RuntimeError`). An argument of a type that does not
convert (a string where a number is expected, any object where a model is expected) raises an
:class:`walker.InvalidArgumentError` that is also a :class:`TypeError`, whose message names the
function, the argument, the expected type and the type received.
"""
from ._core import (  # noqa: F401
    DimensionError,
    Error,
    InvalidArgumentError,
    NumericalError,
    SolverError,
    __version__,
)
from ._args import install_all as _install_argument_translator  # noqa: E402

_install_argument_translator()  # before the domain modules import from walker._core
from . import biped, hexapod, linalg, locus, ode, poly  # noqa: F401,E402
from . import models, plot  # noqa: F401,E402  (matplotlib is imported only when a figure is drawn)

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
