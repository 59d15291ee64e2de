// walker/hexapod/characteristic_roots.hpp — the roots of S(z) = det(M z^2 + D z + K(k)) of the
// small-motion model (1.6) (the paper's unprinted "(1.7)"), their modal summary and the
// Tsypkin–Bromberg stability degree δ = -max Re z (hexapod.md §1, §3).
//
// Roots come from walker::linalg::quadratic_eigen on the SYMMETRIC form (M_s, D_s symmetric
// positive definite, so every root is finite), in its documented order: real part DESCENDING,
// ties |imag| ascending, conjugate pairs adjacent (+imag first).
#pragma once

#include <walker/detail/root_order.hpp>
#include <walker/error.hpp>
#include <walker/hexapod/small_motion_model.hpp>
#include <walker/instance.hpp>
#include <walker/linalg/quadratic_eigen.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numeric>
#include <vector>

namespace walker::hexapod {

/// One oscillatory mode (a conjugate pair, represented by its +imag member) or one real root.
struct ModePair {
  std::complex<double> root;    ///< the root (Im >= 0)
  double natural_frequency_hz;  ///< |z| / 2π [Hz]
  double damping_ratio;         ///< -Re z / |z| (0 for z = 0); > 1 impossible, real roots give ±1
};

/// Roots of the model at one gain, with the modal summary.
struct CharacteristicRoots {
  linalg::QepResult qep;        ///< the 2n = 6N + 12 roots (and whatever the options asked for)
  std::vector<ModePair> modes;  ///< mode_pairs(qep.values), by natural frequency ascending
  double stability_degree;      ///< δ = -max Re z
  bool stable;                  ///< δ > 0
};

/// One entry per conjugate pair (the +imag member) and one per real root, sorted by natural
/// frequency |z|/2π ascending (ties: damping ratio ascending). The roots must be closed under
/// conjugation (as the roots of a real problem are): roots with Im < 0 are taken as the
/// partners of those with Im > 0, and their counts must agree. Non-finite roots (infinite QEP
/// eigenvalues) are skipped.
template <class = void>
std::vector<ModePair> mode_pairs(const Eigen::Ref<const Eigen::VectorXcd>& roots) {
  constexpr double two_pi = 6.283185307179586476925286766559;
  std::vector<ModePair> out;
  out.reserve(static_cast<std::size_t>(roots.size()));
  Eigen::Index positive = 0, negative = 0;
  for (Eigen::Index i = 0; i < roots.size(); ++i) {
    const std::complex<double> z = roots[i];
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag())) continue;
    if (z.imag() < 0) {
      ++negative;
      continue;
    }
    if (z.imag() > 0) ++positive;
    const double r = std::abs(z);
    out.push_back({z, r / two_pi, r > 0 ? -z.real() / r : 0.0});
  }
  require(positive == negative, arg_context("mode_pairs", "roots"),
          "are not closed under conjugation: ", positive, " roots with Im > 0 but ", negative,
          " with Im < 0");
  std::stable_sort(out.begin(), out.end(), [](const ModePair& a, const ModePair& b) {
    if (a.natural_frequency_hz != b.natural_frequency_hz)
      return a.natural_frequency_hz < b.natural_frequency_hz;
    return a.damping_ratio < b.damping_ratio;
  });
  return out;
}

/// The `count` roots with the largest real parts, in the QEP order (real part descending,
/// ties |imag| ascending, +imag first). 0 <= count <= roots.size().
template <class = void>
Eigen::VectorXcd dominant_roots(const Eigen::Ref<const Eigen::VectorXcd>& roots,
                                Eigen::Index count) {
  require(count >= 0 && count <= roots.size(), arg_context("dominant_roots", "count"),
          "must lie in [0, ", roots.size(), "], got ", count);
  // NaN has no order (the sort's comparator needs one); ±inf (infinite eigenvalues) does
  for (Eigen::Index i = 0; i < roots.size(); ++i)
    require(!std::isnan(roots[i].real()) && !std::isnan(roots[i].imag()),
            arg_context("dominant_roots", "roots"), "entry ", i, " is NaN: ", roots[i]);
  std::vector<Eigen::Index> idx(static_cast<std::size_t>(roots.size()));
  std::iota(idx.begin(), idx.end(), Eigen::Index(0));
  auto key_less = [&roots](Eigen::Index a, Eigen::Index b) {
    return walker::detail::root_order_less(roots[a], roots[b]);
  };
  std::partial_sort(idx.begin(), idx.begin() + count, idx.end(), key_less);
  Eigen::VectorXcd out(count);
  for (Eigen::Index i = 0; i < count; ++i) out[i] = roots[idx[static_cast<std::size_t>(i)]];
  return out;
}

namespace detail {
/// δ = -max Re z over the finite roots (+inf for none).
inline double stability_degree_of(const Eigen::VectorXcd& roots) {
  double mx = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < roots.size(); ++i) {
    const std::complex<double> z = roots[i];
    if (std::isfinite(z.real()) && std::isfinite(z.imag())) mx = std::max(mx, z.real());
  }
  return -mx;
}
}  // namespace detail

/// All 6N + 12 roots of det(M_s z^2 + D_s z + K_s(k)) (symmetric form) and their summary.
template <class = void>
CharacteristicRoots characteristic_roots(const SmallMotionModel& model, double k,
                                         const linalg::QepOptions& options = {}) {
  require(std::isfinite(k), arg_context("characteristic_roots", "k"), "is not finite (", k, ")");
  const SecondOrderSystem s = model.matrices(k, Form::Symmetric);
  CharacteristicRoots r;
  r.qep = linalg::quadratic_eigen(s.M, s.D, s.K, options);
  r.modes = mode_pairs(r.qep.values);
  r.stability_degree = detail::stability_degree_of(r.qep.values);
  r.stable = r.stability_degree > 0;
  return r;
}

/// Stability degree δ = -max Re z of the model at gain k.
template <class = void>
double stability_degree(const SmallMotionModel& model, double k) {
  require(std::isfinite(k), arg_context("stability_degree", "k"), "is not finite (", k, ")");
  const SecondOrderSystem s = model.matrices(k, Form::Symmetric);
  return detail::stability_degree_of(linalg::quadratic_eigen(s.M, s.D, s.K).values);
}

/// True if every root has Re z < 0 (δ > 0).
/// At a crossing (stated behaviour): the test is the sign of δ of the COMPUTED roots,
/// no tolerance. At a gain k_c where a root is on the imaginary axis (e.g. a crossing from
/// walker::locus, located to rounding) |δ(k_c)| is at rounding level (<= ~1e-9 (1 + ω) in the
/// tests) and either answer may come: is_stable(k_c) == (stability_degree(k_c) > 0) is all that
/// is promised there. Away from it (k_c ± 1e-6 |k_c|) the answer is that of the exact model.
/// locus::stable_intervals excludes the crossings themselves (open interval ends).
template <class = void>
bool is_stable(const SmallMotionModel& model, double k) {
  return stability_degree(model, k) > 0;
}

WALKER_INSTANCE(hexapod_characteristic_roots,
                std::vector<ModePair> mode_pairs<>(const Eigen::Ref<const Eigen::VectorXcd>&))
WALKER_INSTANCE(hexapod_characteristic_roots,
                Eigen::VectorXcd dominant_roots<>(const Eigen::Ref<const Eigen::VectorXcd>&,
                                                  Eigen::Index))
WALKER_INSTANCE(hexapod_characteristic_roots,
                CharacteristicRoots characteristic_roots<>(const SmallMotionModel&, double,
                                                           const linalg::QepOptions&))
WALKER_INSTANCE(hexapod_characteristic_roots,
                double stability_degree<>(const SmallMotionModel&, double))
WALKER_INSTANCE(hexapod_characteristic_roots, bool is_stable<>(const SmallMotionModel&, double))

}  // namespace walker::hexapod
