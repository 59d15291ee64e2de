// A consumer of walker's analyses without the time domain (examples/core_consumer): the
// isotropic quartic (3.6) and its roots, the MSU hexapod's characteristic roots at k = 160 and
// its root locus over k in [0, 1000] with the stable gain intervals. Checks (exit status 0 when
// all hold, 1 when one fails, 2 on a walker error):
//   * the dominant roots of (3.6), section-4 data (gamma = 1.5e5), k = 160: -5.739 +- 4.980i
//     (the values the README prints, to its 3 decimals);
//   * the stability degree of characteristic_roots() equals stability_degree() (same model,
//     same k; two code paths);
//   * the first row of the root locus (k = 0) holds the roots of characteristic_roots(model, 0)
//     (as sets, to 1e-8 relative);
//   * k = 160 lies in one of the stable intervals exactly when the roots there are stable.
#include <walker/core.hpp>  // every header of walker::core: none may need SUNDIALS
#include <walker/error.hpp>
#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/isotropic_quartic.hpp>
#include <walker/hexapod/physical_model.hpp>
#include <walker/locus/crossings.hpp>
#include <walker/locus/gain_family.hpp>
#include <walker/locus/root_locus.hpp>
#include <walker/poly.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>

namespace {

bool check(bool ok, const char* what) {
  std::printf("%s %s\n", ok ? "ok    " : "FAILED", what);
  return ok;
}

/// max over a of min over b of |a - b| / (1 + |a|): every root of `a` has a partner in `b`.
double set_distance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  double worst = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < b.size(); ++j) best = std::min(best, std::abs(a(i) - b(j)));
    worst = std::max(worst, best / (1 + std::abs(a(i))));
  }
  return worst;
}

int run() {
  namespace hx = walker::hexapod;
  bool ok = true;

  hx::IsotropicLeg leg;  // section-4 data, gamma corrected to 1.5e5
  leg.m = 16.0 / 6;
  leg.m0 = 1e3;
  leg.c = 5e4;
  leg.beta = 50;
  leg.beta0 = 3e4;
  leg.gamma = 1.5e5;
  const auto q = hx::isotropic_quartic(leg, 10.0, 160.0);
  const auto r = walker::poly::roots(q);
  std::printf("isotropic quartic (3.6), k = 160: z = %.6f %+.6fi\n", r.values(0).real(),
              r.values(0).imag());
  ok &= check(std::abs(r.values(0).real() + 5.739) < 5e-4 &&
                  std::abs(std::abs(r.values(0).imag()) - 4.980) < 5e-4,
              "dominant root -5.739 +- 4.980i");

  const hx::PhysicalHexapod machine = hx::msu_hexapod();
  const hx::BuiltModel built = hx::build_model(machine, 0.16, 0.15, hx::all_legs(machine));
  const hx::CharacteristicRoots cr = hx::characteristic_roots(built.model, 160.0);
  const double delta = hx::stability_degree(built.model, 160.0);
  std::printf("MSU hexapod, six legs, k = 160: %ld roots, stability degree %.6f 1/s\n",
              static_cast<long>(cr.qep.values.size()), cr.stability_degree);
  ok &= check(std::abs(cr.stability_degree - delta) <= 1e-9 * (1 + std::abs(delta)),
              "characteristic_roots().stability_degree == stability_degree()");

  const auto family = walker::locus::gain_family(built.model);
  const walker::locus::RootLocus locus =
      walker::locus::root_locus(family, walker::locus::uniform_grid(0.0, 1000.0, 21));
  const Eigen::VectorXcd row0 = locus.roots.row(0).transpose();
  const Eigen::VectorXcd at0 = hx::characteristic_roots(built.model, 0.0).qep.values;
  const double d0 = std::max(set_distance(row0, at0), set_distance(at0, row0));
  std::printf("root locus: %ld gains x %ld branches; row k = 0 vs characteristic_roots: %.2e\n",
              static_cast<long>(locus.p.size()), static_cast<long>(locus.roots.cols()), d0);
  ok &= check(d0 < 1e-8, "locus row k = 0 holds the roots at k = 0");

  const auto intervals = walker::locus::stable_intervals(family, 0.0, 1000.0);
  bool in = false;
  for (const auto& iv : intervals) in |= iv.lower < 160.0 && 160.0 < iv.upper;
  std::printf("stable gain intervals in [0, 1000]: %zu\n", intervals.size());
  ok &= check(in == cr.stable, "k = 160 is in a stable interval exactly when its roots are stable");
  return ok ? 0 : 1;
}

}  // namespace

int main() {
  try {
    return run();
  } catch (const walker::Error& e) {
    std::fprintf(stderr, "walker error: %s\n", e.what());
    return 2;
  }
}
