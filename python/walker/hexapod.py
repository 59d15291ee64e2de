"""Small motions of a walking machine with force feedback (C++ ``walker::hexapod``).

Gorinevsky & Shneider; equations as corrected in ``hexapod.md``. At this stage: the
isotropic-leg quartic (3.6), the redistribution pair (§5.1), the rigid-leg limit (3.5),
the stability-degree asymptote (3.7) and the section-4 closed-form estimates.
"""
from ._core.hexapod import (  # noqa: F401
    IsotropicLeg,
    Section4Estimates,
    isotropic_quartic,
    isotropic_quartic_affine,
    redistribution_quadratic,
    rigid_leg_quadratic,
    section4_estimates,
    stability_degree_asymptote,
)

__all__ = [
    "IsotropicLeg",
    "Section4Estimates",
    "isotropic_quartic",
    "isotropic_quartic_affine",
    "redistribution_quadratic",
    "rigid_leg_quadratic",
    "section4_estimates",
    "stability_degree_asymptote",
]
