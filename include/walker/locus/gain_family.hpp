// walker/locus/gain_family.hpp — the hexapod small-motion model (1.6) as an affine QEP family in
// the force-feedback gain k: M, D fixed, K(k) = K0 + k K1 (hexapod.md §3).
#pragma once

#include <walker/hexapod/small_motion_model.hpp>
#include <walker/instance.hpp>
#include <walker/locus/affine_qep.hpp>

namespace walker::locus {

/// M(k) = M, D(k) = D, K(k) = K0 + k K1 of the model in the given form (both forms have the same
/// characteristic polynomial S(z; k), hexapod.md §3; the symmetric form is the default).
template <class = void>
AffineQep gain_family(const hexapod::SmallMotionModel& model,
                      hexapod::Form form = hexapod::Form::Symmetric) {
  const hexapod::AffineStiffness ks = model.stiffness(form);
  AffineQep q = stiffness_family(model.mass_matrix(form), model.damping_matrix(form), ks.K0, ks.K1);
  validate(q, "gain_family");
  return q;
}

WALKER_INSTANCE(locus_gain_family,
                AffineQep gain_family<>(const hexapod::SmallMotionModel&, hexapod::Form))

}  // namespace walker::locus
