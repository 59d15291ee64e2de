// walker/locus/asymptotics.hpp — power-law fits of tracked branches for p -> ∞.
//
// For the hexapod gain family (hexapod.md §4, §5.4) 6N roots are fast, |z| ~ k^{1/2}, and 12 are
// slow, |z| ~ k^{-1/2} (isotropic legs: z ≈ ± i (γ/(k M_n))^{1/2}). branch_power_fits() fits
//   log|z_b(p)| = log C_b + α_b log p                                                     (P1)
// by least squares over the points of a RootLocus with p >= p_from > 0 (use a logarithmic grid).
#pragma once

#include <walker/error.hpp>
#include <walker/instance.hpp>
#include <walker/locus/root_locus.hpp>

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace walker::locus {

/// |z_b| ≈ coefficient · p^exponent on the fitted range; residual = max |log misfit|.
struct PowerFit {
  double exponent = 0;
  double coefficient = 0;
  double residual = 0;
};

/// (P1) per column of L over the points with p >= p_from (at least two, p_from > 0, finite
/// non-zero roots). Throws InvalidArgument otherwise.
template <class = void>
std::vector<PowerFit> branch_power_fits(const RootLocus& L, double p_from) {
  constexpr const char* where = "branch_power_fits";
  require(std::isfinite(p_from) && p_from > 0, arg_context(where, "p_from"),
          "must be finite and > 0, got ", p_from);
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < L.p.size(); ++i)
    if (L.p[i] >= p_from) rows.push_back(i);
  require(rows.size() >= 2, arg_context(where, "L"), "has fewer than two points with p >= ",
          p_from);
  std::vector<PowerFit> out(static_cast<std::size_t>(L.roots.cols()));
  const auto m = static_cast<double>(rows.size());
  for (Eigen::Index b = 0; b < L.roots.cols(); ++b) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (Eigen::Index i : rows) {
      const double a = std::abs(L.roots(i, b));
      require(std::isfinite(a) && a > 0, arg_context(where, "L"), "root (", i, ", ", b,
              ") is zero or not finite");
      const double x = std::log(L.p[i]), y = std::log(a);
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
    }
    const double den = m * sxx - sx * sx;
    require(den > 0, arg_context(where, "L"), "the fitted p values coincide");
    PowerFit& f = out[static_cast<std::size_t>(b)];
    f.exponent = (m * sxy - sx * sy) / den;
    const double lc = (sy - f.exponent * sx) / m;
    f.coefficient = std::exp(lc);
    for (Eigen::Index i : rows)
      f.residual = std::max(f.residual, std::abs(std::log(std::abs(L.roots(i, b))) - lc -
                                                 f.exponent * std::log(L.p[i])));
  }
  return out;
}

WALKER_INSTANCE(locus_asymptotics,
                std::vector<PowerFit> branch_power_fits<>(const RootLocus&, double))

}  // namespace walker::locus
