// The compile-time probe of benchmarks/compile_time.sh: one translation unit that calls
// hexapod::characteristic_roots, locus::root_locus and the ode layer once each (the MSU
// hexapod at one stance, its gain family over 11 gains, a 2x2 linear ODE on CVODE).
#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/physical_model.hpp>
#include <walker/locus/gain_family.hpp>
#include <walker/locus/root_locus.hpp>
#include <walker/ode/linear.hpp>

#include <cstdio>

int main() {
  namespace hx = walker::hexapod;
  const hx::PhysicalHexapod machine = hx::msu_hexapod();
  const hx::BuiltModel built = hx::build_model(machine, 0.16, 0.15, hx::all_legs(machine));
  const hx::CharacteristicRoots r = hx::characteristic_roots(built.model, 160.0);
  const walker::locus::RootLocus locus =
      walker::locus::root_locus(walker::locus::gain_family(built.model),
                                walker::locus::uniform_grid(0.0, 1000.0, 11));
  Eigen::Matrix2d A;
  A << 0, 1, -1, -0.5;
  const walker::ode::Trajectory traj =
      walker::ode::solve_linear(A, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1));
  std::printf("delta(160) = %.6f, %ld locus points, x(1) = %.6f\n", r.stability_degree,
              static_cast<long>(locus.p.size()), traj.y(1, 0));
  return 0;
}
