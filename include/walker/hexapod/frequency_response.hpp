// walker/hexapod/frequency_response.hpp — frequency responses of the small-motion model to the
// harmonic leg forces f_i of (1.5) (hexapod.md §5.6, the paper's (3.8)–(3.10)).
//
//   frequency_response(model, k, ω)   H(iω) = (−ω²𝐌 + iω𝐃 + 𝐊)⁻¹ [0; E_3N]  (paper form: the
//                                      forcing is (0, f_1, ..., f_N)), n × 3N per ω;
//   mode_response(iso, k, ω)          ξ_n/Φ_n of the exact per-mode 2×2 system (3.8), R'LR = E;
//   rigid_leg_amplitude(iso, k, ω)    W_n(ω) of the rigid-leg (Tikhonov) limit (3.10);
//   modal_transfer_full(iso, k, ω)    the full model forced mode by mode (f_i = L_i R e_n, so
//                                      Φ = e_n), transformed back ξ = R⁻¹ q̂ = R'L q̂: 6 × 6
//                                      per ω, column n = response to mode n (diagonal = (3.8),
//                                      off-diagonal = cross-coupling, zero in exact arithmetic);
//   mode_response_full(iso, k, ω)     the diagonals of modal_transfer_full, nω × 6.
// ω in rad/s, finite and >= 0. A singular dynamic stiffness at some ω (a root on the imaginary
// axis at iω) throws NumericalError naming that ω.
#pragma once

#include <walker/error.hpp>
#include <walker/hexapod/isotropic_model.hpp>
#include <walker/hexapod/small_motion_model.hpp>
#include <walker/instance.hpp>

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <complex>
#include <limits>
#include <vector>

namespace walker::hexapod {

/// H[j] is the response at omega[j]: n × (number of inputs), complex.
struct FrequencyResponse {
  Eigen::VectorXd omega;
  std::vector<Eigen::MatrixXcd> H;
};

namespace detail {
using walker::detail::lazy_t;

inline void check_omegas(const Eigen::Ref<const Eigen::VectorXd>& omega, const char* where) {
  for (Eigen::Index j = 0; j < omega.size(); ++j) {
    const double w = omega[j];
    if (!std::isfinite(w))
      fail<InvalidArgument>(arg_context(where, "omega"), "entry ", j, " is not finite (", w,
                            ")");
    if (w < 0)
      fail<InvalidArgument>(arg_context(where, "omega"), "entry ", j,
                            " is negative (", w, "); frequencies must be >= 0 rad/s");
  }
}
}  // namespace detail

/// H(iω) = (−ω²M + iωD + K)⁻¹ · input for every ω of a generic second-order system
/// (complex partial-pivoting LU per ω, workspace reused across ω).
template <class Lazy = void>
FrequencyResponse frequency_response(
    const detail::lazy_t<SecondOrderSystem, Lazy>& sys,
    const detail::lazy_t<Eigen::Ref<const Eigen::MatrixXd>, Lazy>& input,
    const Eigen::Ref<const Eigen::VectorXd>& omega) {
  using CMat = detail::lazy_t<Eigen::MatrixXcd, Lazy>;
  constexpr const char* where = "frequency_response";
  const Eigen::Index n = sys.M.rows();
  require<DimensionError>(n > 0 && sys.M.cols() == n, arg_context(where, "sys.M"),
                          "must be square and nonempty, got ", sys.M.rows(), "x", sys.M.cols());
  require<DimensionError>(sys.D.rows() == n && sys.D.cols() == n, arg_context(where, "sys.D"),
                          "must be ", n, "x", n, ", got ", sys.D.rows(), "x", sys.D.cols());
  require<DimensionError>(sys.K.rows() == n && sys.K.cols() == n, arg_context(where, "sys.K"),
                          "must be ", n, "x", n, ", got ", sys.K.rows(), "x", sys.K.cols());
  require<DimensionError>(input.rows() == n, arg_context(where, "input"), "must have ", n,
                          " rows, got ", input.rows());
  require_finite(sys.M, where, "sys.M");
  require_finite(sys.D, where, "sys.D");
  require_finite(sys.K, where, "sys.K");
  require_finite(input, where, "input");
  detail::check_omegas(omega, where);

  detail::lazy_t<FrequencyResponse, Lazy> out;
  out.omega = omega;
  out.H.reserve(static_cast<std::size_t>(omega.size()));
  const CMat B = input.template cast<std::complex<double>>();
  CMat Z(n, n);
  Eigen::PartialPivLU<CMat> lu(n);
  const double tiny = static_cast<double>(n) * std::numeric_limits<double>::epsilon();
  for (Eigen::Index j = 0; j < omega.size(); ++j) {
    const double w = omega[j];
    // Z = −ω²M + iωD + K
    Z.real() = sys.K - (w * w) * sys.M;
    Z.imag() = w * sys.D;
    lu.compute(Z);
    const double rc = lu.rcond();
    if (!(rc > tiny))
      fail<NumericalError>(where, ": the dynamic stiffness -w^2 M + i w D + K is singular to "
                           "working precision at omega = ", w, " rad/s (entry ", j,
                           ", reciprocal condition ", rc, "): a root on the imaginary axis");
    out.H.emplace_back(lu.solve(B));
    if (!out.H.back().allFinite())
      fail<NumericalError>(where, ": non-finite response at omega = ", w, " rad/s (entry ", j,
                           ")");
  }
  return out;
}

/// Response to the leg forces (paper form, forcing (0, f_1, ..., f_N)): H(iω) is the n × 3N
/// block of columns 6.. of (−ω²𝐌 + iω𝐃 + 𝐊(k))⁻¹, all n = 6 + 3N rows (q first, then y_i).
template <class Lazy = void>
FrequencyResponse frequency_response(const detail::lazy_t<SmallMotionModel, Lazy>& model,
                                     double k, const Eigen::Ref<const Eigen::VectorXd>& omega) {
  using Mat = detail::lazy_t<Eigen::MatrixXd, Lazy>;
  require(std::isfinite(k), arg_context("frequency_response", "k"), "is not finite (", k, ")");
  detail::check_omegas(omega, "frequency_response");
  const SecondOrderSystem sys = model.matrices(k, Form::Paper);
  const Eigen::Index n = sys.M.rows();
  Mat input = Mat::Zero(n, n - 6);
  input.bottomRows(n - 6).setIdentity();
  return frequency_response(sys, input, omega);
}

/// The exact per-mode response ξ_n/Φ_n of (3.8) (R'LR = E): the 2×2 system with the matrix of
/// (3.4) at z = iω, right-hand side (0, Φ_n); ξ_n = −(mz² + βz + c)/S_n(z). Result nω × 6.
template <class Lazy = void>
Eigen::MatrixXcd mode_response(const IsotropicModel& model, double k,
                               const Eigen::Ref<const Eigen::VectorXd>& omega) {
  constexpr const char* where = "mode_response";
  require(std::isfinite(k), arg_context(where, "k"), "is not finite (", k, ")");
  detail::check_omegas(omega, where);
  const IsotropicLeg& g = model.leg();
  const auto& Mn = model.normal_modes().Mn;
  detail::lazy_t<Eigen::MatrixXcd, Lazy> X(omega.size(), 6);
  for (Eigen::Index j = 0; j < omega.size(); ++j) {
    const std::complex<double> z(0.0, omega[j]), z2 = z * z;
    const std::complex<double> b = g.m * z2 + g.beta * z + g.c;                  // (3.4) (1,2)
    const std::complex<double> c21 = -(g.m0 * z2 + g.beta0 * z + g.gamma);       // (3.4) (2,1)
    const std::complex<double> d =
        (g.m + g.m0) * z2 + (g.beta + g.beta0) * z + (1 + k) * g.c + g.gamma;    // (3.4) (2,2)
    for (int n = 0; n < 6; ++n) {
      const std::complex<double> a = Mn[n] * z2;                                // (3.4) (1,1)
      const std::complex<double> det = a * d - b * c21;                         // S_n(iω) (3.6)
      if (det == 0.0)
        fail<NumericalError>(where, ": S_n(i omega) = 0 for mode ", n, " at omega = ", omega[j],
                             " rad/s (a root on the imaginary axis)");
      X(j, n) = -b / det;  // Cramer: [a b; c21 d] (ξ, η) = (0, 1)
    }
  }
  return X;
}

/// The rigid-leg amplitude (3.10): W_n(ω) = {[γ − ω²(M_n(1+k) + m0)]² + β0²ω²}^{-1/2}.
/// Result nω × 6.
template <class Lazy = void>
Eigen::MatrixXd rigid_leg_amplitude(const IsotropicModel& model, double k,
                                    const Eigen::Ref<const Eigen::VectorXd>& omega) {
  constexpr const char* where = "rigid_leg_amplitude";
  require(std::isfinite(k), arg_context(where, "k"), "is not finite (", k, ")");
  detail::check_omegas(omega, where);
  const IsotropicLeg& g = model.leg();
  const auto& Mn = model.normal_modes().Mn;
  detail::lazy_t<Eigen::MatrixXd, Lazy> W(omega.size(), 6);
  for (Eigen::Index j = 0; j < omega.size(); ++j) {
    const double w = omega[j], w2 = w * w;
    for (int n = 0; n < 6; ++n) {
      const double re = g.gamma - w2 * (Mn[n] * (1 + k) + g.m0);
      const double im = g.beta0 * w;
      W(j, n) = 1.0 / std::hypot(re, im);  // (3.10)
    }
  }
  return W;
}

/// The full model forced mode by mode (§5.6): for mode n the leg forces f_i = L_i R e_n (paper
/// form), response ẑ; ξ = R⁻¹ q̂ = R'L q̂. Entry (m, n) of each 6 × 6 matrix is ξ_m for forcing
/// of mode n: the diagonal reproduces (3.8), the off-diagonal entries measure cross-coupling.
template <class Lazy = void>
std::vector<Eigen::Matrix<std::complex<double>, 6, 6>> modal_transfer_full(
    const detail::lazy_t<IsotropicModel, Lazy>& model, double k,
    const Eigen::Ref<const Eigen::VectorXd>& omega) {
  using CMatrix6 = detail::lazy_t<Eigen::Matrix<std::complex<double>, 6, 6>, Lazy>;
  constexpr const char* where = "modal_transfer_full";
  require(std::isfinite(k), arg_context(where, "k"), "is not finite (", k, ")");
  detail::check_omegas(omega, where);
  const SecondOrderSystem sys = model.to_small_motion_model().matrices(k, Form::Paper);
  const auto& modes = model.normal_modes();
  const Eigen::Index N = model.num_legs(), n = sys.M.rows();
  detail::lazy_t<Eigen::MatrixXd, Lazy> input = Eigen::MatrixXd::Zero(n, 6);
  for (Eigen::Index i = 0; i < N; ++i)
    input.template middleRows<3>(6 + 3 * i) = model.L(i) * modes.R;
  const detail::lazy_t<FrequencyResponse, Lazy> fr = frequency_response(sys, input, omega);
  const CMatrix6 Rinv =
      (modes.R.transpose() * modes.L).template cast<std::complex<double>>();  // R⁻¹ = R'L
  std::vector<Eigen::Matrix<std::complex<double>, 6, 6>> out;
  out.reserve(fr.H.size());
  for (const auto& H : fr.H) out.emplace_back(Rinv * H.template topRows<6>());
  return out;
}

/// ξ_n of the full model under mode-n forcing (diagonal of modal_transfer_full), nω × 6:
/// the check of (3.8) against the full model.
template <class Lazy = void>
Eigen::MatrixXcd mode_response_full(const detail::lazy_t<IsotropicModel, Lazy>& model, double k,
                                    const Eigen::Ref<const Eigen::VectorXd>& omega) {
  const auto T = modal_transfer_full(model, k, omega);
  detail::lazy_t<Eigen::MatrixXcd, Lazy> X(omega.size(), 6);
  for (Eigen::Index j = 0; j < omega.size(); ++j)
    X.row(j) = T[static_cast<std::size_t>(j)].diagonal().transpose();
  return X;
}

WALKER_INSTANCE(hexapod_frequency_response,
                FrequencyResponse frequency_response<>(const SecondOrderSystem&,
                                                       const Eigen::Ref<const Eigen::MatrixXd>&,
                                                       const Eigen::Ref<const Eigen::VectorXd>&))
WALKER_INSTANCE(hexapod_frequency_response,
                FrequencyResponse frequency_response<>(const SmallMotionModel&, double,
                                                       const Eigen::Ref<const Eigen::VectorXd>&))
WALKER_INSTANCE(hexapod_frequency_response,
                Eigen::MatrixXcd mode_response<>(const IsotropicModel&, double,
                                                 const Eigen::Ref<const Eigen::VectorXd>&))
WALKER_INSTANCE(hexapod_frequency_response,
                Eigen::MatrixXd rigid_leg_amplitude<>(const IsotropicModel&, double,
                                                      const Eigen::Ref<const Eigen::VectorXd>&))
WALKER_INSTANCE(hexapod_frequency_response,
                std::vector<Eigen::Matrix<std::complex<double>, 6, 6>> modal_transfer_full<>(
                    const IsotropicModel&, double, const Eigen::Ref<const Eigen::VectorXd>&))
WALKER_INSTANCE(hexapod_frequency_response,
                Eigen::MatrixXcd mode_response_full<>(const IsotropicModel&, double,
                                                      const Eigen::Ref<const Eigen::VectorXd>&))

}  // namespace walker::hexapod
