// The isotropic-leg mode of section 4: which force-feedback gains keep it stable, then a
// transient of the rigid-leg slow mode on CVODE (hexapod.md §5, §8).
#include "controller.hpp"

#include <walker/hexapod/isotropic_quartic.hpp>
#include <walker/ode/linear.hpp>
#include <walker/poly.hpp>

#include <cstdio>

namespace controller {

bool isotropic_check() {
  // Section-4 data of Gorinevsky & Shneider (hexapod.md §8), gamma corrected to 1.5e5.
  walker::hexapod::IsotropicLeg leg;
  leg.m = 16.0 / 6.0;
  leg.m0 = 1e3;
  leg.c = 5e4;
  leg.beta = 50;
  leg.beta0 = 3e4;
  leg.gamma = 1.5e5;
  const double M = 10;

  const auto q = walker::hexapod::isotropic_quartic(leg, M, 160.0);
  const auto r = walker::poly::roots(q);
  std::printf("quartic (3.6) at k = 160: %s, stability degree %.6f 1/s\n",
              walker::poly::is_hurwitz(q) ? "Hurwitz" : "not Hurwitz",
              walker::poly::stability_degree(q));
  for (Eigen::Index i = 0; i < r.values.size(); ++i)
    std::printf("  z = %+.6f %+.6fi  (error bound %.1e)\n", r.values(i).real(),
                r.values(i).imag(), r.error_bound(i));

  const auto parts = walker::hexapod::isotropic_quartic_affine(leg, M);
  const auto set = walker::poly::stable_gain_intervals(parts.p0, parts.p1, 0.0, 1e4);
  for (const auto& iv : set.intervals)
    std::printf("stable for k in %c%g, %g%c\n", iv.lower_closed ? '[' : '(', iv.lower, iv.upper,
                iv.upper_closed ? ']' : ')');

  // Rigid-leg slow mode (3.5) as a first-order system, integrated on CVODE.
  const double k = 160, a = (1 + k) * M + leg.m0;
  Eigen::Matrix2d A;
  A << 0, 1, -leg.gamma / a, -leg.beta0 / a;
  const auto traj = walker::ode::solve_linear(A, Eigen::Vector2d(0.01, 0.0),
                                              Eigen::Vector2d(0.0, 1.0));
  std::printf("slow mode: x(1 s) = %.6e m after %ld CVODE steps (SUNDIALS %s)\n", traj.y(1, 0),
              traj.steps, walker::ode::sundials_version());
  return set.intervals.size() == 1;
}

}  // namespace controller
