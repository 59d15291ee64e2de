// walker/hexapod/simulate.hpp — transients of the small-motion model (1.6) under leg forces
// f_i(t), and of its forced slow (Tikhonov) limit, on walker::ode::Integrator (CVODE).
//
// What implements what (hexapod.md):
//   Forcing            one profile f_i(t) ∈ R³ added to the drive force Q_i of leg i (1.5):
//                      step, rectangular pulse, harmonic a cos ωt + b sin ωt (§5.6), sampled.
//   first_order_system (1.6) in the symmetric form (§3), M_s z̈ + D_s ż + K_s(k) z = P_s f,
//                      P_s f = (−Σ L_i'f_i, f_1, ..., f_N), as x = (z, ż):
//                        x' = [[0, E], [−M_s⁻¹K_s, −M_s⁻¹D_s]] x + [0; M_s⁻¹P_s] f(t)
//                      (the companion matrix of §3; M_s factored once by partial-pivoting LU).
//                      The paper form gives the same system: (M, D, K, P)_paper = 𝐓 (·)_sym.
//   simulate           integrates it from times[0]: z, ż, the support-reaction deviations
//                      F_i = C_i y_i (1.5) and the energy E = ½ ż'M_s ż + ½ z'K_0 z (kinetic
//                      energy (1.2) + sensor potential (1.3) + servo potential ½Σ x_i'G_i x_i);
//                      at k = 0 and f = 0, dE/dt = −ż'D_s ż ≤ 0 (a Lyapunov function).
//   slow_first_order_system, simulate_slow
//                      the forced slow model (§4.2, rows of (2.10)):
//                        (A_q + k A_F) q̈ + B_q q̇ + G_q q = −Σ L_i' f_i,
//                      the Tikhonov limit y_i → 0, F_i = C_i y_i finite of the stiff family (2.1).
//
// Integration. BDF (default) or Adams; the Jacobian of both systems is the constant matrix
// above, passed exactly when analytic_jacobian (else CVODE's difference quotients). The
// right-hand side is one matrix-vector product plus the forcing; nothing is allocated in it.
// Discontinuities of the forcing (the step time, both ends of a pulse, every sample time) are
// breakpoints: CVODE stops exactly there and restarts (order 1), so no step straddles a jump.
// Every profile is right-continuous (at a breakpoint it takes the value after the jump); CVODE
// evaluates the right-hand side only at t < breakpoint before it and at t >= breakpoint after.
//
// Tolerances (SimulationOptions). rtol is relative; atol is absolute in SI units of the
// positions (m, rad). The velocity components get atol·ω_c with ω_c = the slowest undamped
// natural frequency at k = 0, ω_c² = λmin(K_0, M_s) (slow model: λmin(G_q, A_q)) [rad/s]: a
// position tolerance e on a mode of frequency ω corresponds to a velocity tolerance ω e, so
// this never asks less of any mode's velocity than of its position (energy-norm fairness for
// the slowest mode, conservative for the fast ones).
//
// Stiff legs (2.1). BDF's cost is bounded in λ as long as the fast leg modes are well damped.
// Their damping ratio falls like (1+k)^(-1/2) (frequency ∝ ((1+k)λ²C¹)^(1/2), decay ∝ λB¹), so
// at k > 0 the fast roots approach the imaginary axis, outside the stability wedges of BDF
// orders 3–5 (A(α) = 86°, 73°, 51°): CVODE at high order then holds h ≈ 1/|z_fast| after the
// boundary layer and the cost grows like λ (observed: ~5e5 steps over 10 s at λ = 3000, k = 2).
// Remedies: max_order = 2 (A- and L-stable BDF2; cost bounded in λ, but low order — many steps at
// tight tolerances), or stability_limit_detection (CVODE lowers the order when it detects the
// instability; heuristic — in our experiments it removed the growth at rtol = 1e-8 but not
// always at 1e-10). At k = 0 the default BDF is usually fine.
#pragma once

#include <walker/error.hpp>
#include <walker/hexapod/small_motion_model.hpp>
#include <walker/instance.hpp>
#include <walker/ode/integrator.hpp>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace walker::hexapod {

/// One force profile f(t) ∈ R³ [N] on one stance leg (added to Q_i, (1.5)). Build it with the
/// static constructors (which validate); simulate() validates again (the fields are public)
/// and checks the leg index against the model (legs numbered from 0).
struct Forcing {
  enum class Kind { Step, Pulse, Harmonic, Sampled };

  Kind kind = Kind::Step;
  int leg = 0;
  Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();      ///< step: F [N]; pulse: impulse [N s]; harmonic: a [N]
  Eigen::Vector3d sin_amplitude = Eigen::Vector3d::Zero();  ///< harmonic: b [N]
  double t0 = 0;        ///< step, pulse: start time [s]
  double duration = 0;  ///< pulse: length [s], > 0
  double omega = 0;     ///< harmonic: ω [rad/s], >= 0
  Eigen::VectorXd times;    ///< sampled: sample times, strictly increasing, >= 2 [s]
  Eigen::MatrixX3d values;  ///< sampled: f at the sample times, one row each [N]

  /// f = F for t >= t0, 0 before (breakpoint t0).
  template <class = void>
  static Forcing step(int leg, const Eigen::Vector3d& F, double t0 = 0) {
    Forcing f;
    f.kind = Kind::Step;
    f.leg = leg;
    f.amplitude = F;
    f.t0 = t0;
    f.check([](const char* field) { return arg_context("Forcing::step", field); });
    return f;
  }

  /// Rectangular approximation of an impulse: f = impulse/duration on [t0, t0 + duration),
  /// 0 elsewhere (breakpoints t0 and t0 + duration); ∫ f dt = impulse.
  template <class = void>
  static Forcing pulse(int leg, const Eigen::Vector3d& impulse, double t0, double duration) {
    Forcing f;
    f.kind = Kind::Pulse;
    f.leg = leg;
    f.amplitude = impulse;
    f.t0 = t0;
    f.duration = duration;
    f.check([](const char* field) { return arg_context("Forcing::pulse", field); });
    return f;
  }

  /// f = a cos ωt + b sin ωt for all t (no breakpoints): Re[(a − i b) e^{iωt}] (§5.6).
  template <class = void>
  static Forcing harmonic(int leg, const Eigen::Vector3d& cos_amplitude,
                          const Eigen::Vector3d& sin_amplitude, double omega) {
    Forcing f;
    f.kind = Kind::Harmonic;
    f.leg = leg;
    f.amplitude = cos_amplitude;
    f.sin_amplitude = sin_amplitude;
    f.omega = omega;
    f.check([](const char* field) { return arg_context("Forcing::harmonic", field); });
    return f;
  }

  /// Piecewise-linear interpolation of the samples on [times.front(), times.back()), 0 outside.
  /// Every sample time is a breakpoint (the interpolant has a kink there): CVODE restarts at
  /// order 1 with a small step at each, so the cost grows like (number of samples) × (a few
  /// steps) however smooth the signal — prefer a closed-form profile where one exists.
  template <class = void>
  static Forcing sampled(int leg, Eigen::VectorXd times, Eigen::MatrixX3d values) {
    Forcing f;
    f.kind = Kind::Sampled;
    f.leg = leg;
    f.times = std::move(times);
    f.values = std::move(values);
    f.check([](const char* field) { return arg_context("Forcing::sampled", field); });
    return f;
  }

  /// f(t) (right-continuous at the breakpoints). No allocation.
  template <class Lazy = void>
  Eigen::Vector3d at(double t) const {
    using Vector3 = walker::detail::lazy_t<Eigen::Vector3d, Lazy>;
    const Vector3& a = amplitude;
    switch (kind) {
      case Kind::Step:
        return t >= t0 ? a : Vector3::Zero();
      case Kind::Pulse:
        return (t >= t0 && t < t0 + duration) ? Vector3(a / duration) : Vector3::Zero();
      case Kind::Harmonic: {
        const Vector3& b = sin_amplitude;
        return std::cos(omega * t) * a + std::sin(omega * t) * b;
      }
      case Kind::Sampled: {
        const Eigen::Index n = times.size();
        if (n < 2 || !(t >= times[0] && t < times[n - 1])) return Vector3::Zero();
        const double* b = times.data();
        const Eigen::Index j = std::upper_bound(b, b + n, t) - b - 1;  // times[j] <= t < times[j+1]
        const double s = (t - times[j]) / (times[j + 1] - times[j]);
        const walker::detail::lazy_t<Eigen::MatrixX3d, Lazy>& v = values;
        return ((1 - s) * v.row(j) + s * v.row(j + 1)).transpose();
      }
    }
    return Vector3::Zero();
  }

  /// The discontinuities of f or of its derivative (where CVODE must restart).
  std::vector<double> breakpoints() const {
    switch (kind) {
      case Kind::Step:
        return {t0};
      case Kind::Pulse:
        return {t0, t0 + duration};
      case Kind::Harmonic:
        return {};
      case Kind::Sampled:
        return std::vector<double>(times.data(), times.data() + times.size());
    }
    return {};
  }

  /// Name of the kind ("step", "pulse", "harmonic", "sampled").
  const char* kind_name() const {
    switch (kind) {
      case Kind::Step: return "step";
      case Kind::Pulse: return "pulse";
      case Kind::Harmonic: return "harmonic";
      case Kind::Sampled: return "sampled";
    }
    return "unknown";
  }

  /// Validate the fields of this kind (not the upper bound of `leg`); `context(field)` is the
  /// message prefix naming the field (built only on failure). Throws InvalidArgument /
  /// DimensionError.
  template <class Context>
  void check(const Context& context) const {
    auto need = [&context](bool ok, const char* field, const auto&... parts) {
      if (!ok) fail<InvalidArgument>(context(field), parts...);
    };
    auto need_dim = [&context](bool ok, const char* field, const auto&... parts) {
      if (!ok) fail<DimensionError>(context(field), parts...);
    };
    auto finite3 = [&need](const Eigen::Vector3d& v, const char* field) {
      for (int i = 0; i < 3; ++i)
        need(std::isfinite(v[i]), field, "entry ", i, " is not finite (", v[i], ")");
    };
    need(kind == Kind::Step || kind == Kind::Pulse || kind == Kind::Harmonic ||
             kind == Kind::Sampled,
         "kind", "is not a valid Forcing::Kind (", static_cast<int>(kind), ")");
    need(leg >= 0, "leg", "leg index must be >= 0, got ", leg);
    switch (kind) {
      case Kind::Step:
        finite3(amplitude, "F");
        need(std::isfinite(t0), "t0", "is not finite (", t0, ")");
        break;
      case Kind::Pulse:
        finite3(amplitude, "impulse");
        need(std::isfinite(t0), "t0", "is not finite (", t0, ")");
        need(duration > 0 && std::isfinite(duration) && std::isfinite(t0 + duration) &&
                 t0 + duration > t0,
             "duration", "must be positive, finite and resolvable at t0 = ", t0, ", got ",
             duration);
        break;
      case Kind::Harmonic:
        finite3(amplitude, "cos_amplitude");
        finite3(sin_amplitude, "sin_amplitude");
        need(std::isfinite(omega) && omega >= 0, "omega", "must be finite and >= 0 rad/s, got ",
             omega);
        break;
      case Kind::Sampled: {
        const Eigen::Index n = times.size();
        need_dim(n >= 2, "times", "needs at least 2 samples, got ", n);
        need_dim(values.rows() == n, "values", "has ", values.rows(),
                 " rows, expected one per sample time (", n, ")");
        for (Eigen::Index j = 0; j < n; ++j) {
          need(std::isfinite(times[j]), "times", "entry ", j, " is not finite (", times[j], ")");
          if (j > 0)
            need(times[j] > times[j - 1], "times", "must be strictly increasing (times[", j,
                 "] = ", times[j], " <= times[", j - 1, "] = ", times[j - 1], ")");
          for (int i = 0; i < 3; ++i)
            need(std::isfinite(values(j, i)), "values", "entry (", j, ", ", i,
                 ") is not finite (", values(j, i), ")");
        }
        break;
      }
    }
  }
};

/// Initial state of simulate(): q, q̇ (6 each) and y, ẏ (3N each; empty = zero).
struct InitialState {
  Eigen::Matrix<double, 6, 1> q = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> qdot = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::VectorXd y;
  Eigen::VectorXd ydot;
};

/// Integration options of simulate() and simulate_slow().
struct SimulationOptions {
  walker::ode::Method method = walker::ode::Method::BDF;
  double rtol = 1e-8;            ///< relative tolerance (CVODE's local error per step)
  double atol = 1e-12;           ///< absolute tolerance of the positions [m, rad]; velocities
                                 ///< get atol·ω_c (file header) [m/s, rad/s]
  bool analytic_jacobian = true; ///< exact constant Jacobian (else difference quotients)
  long max_steps = 1000000;      ///< steps of the whole run (SolverError beyond)
  double max_step = 0;           ///< largest step [s]; 0: unlimited
  int max_order = 0;             ///< 0: the method's maximum (BDF 5, Adams 12); BDF 2 is A-stable
  bool stability_limit_detection = false;  ///< BDF: CVODE's STALD (file header, "Stiff legs")
};

/// Result of simulate(); row j of each matrix is the state at t(j).
struct Transient {
  Eigen::VectorXd t;
  Eigen::MatrixXd q;       ///< nt × 6: body translation and rotation [m, rad]
  Eigen::MatrixXd qdot;    ///< nt × 6
  Eigen::MatrixXd y;       ///< nt × 3N: foot displacements y_i (columns 3i..3i+2) [m]
  Eigen::MatrixXd ydot;    ///< nt × 3N
  Eigen::MatrixXd F;       ///< nt × 3N: support-reaction deviations F_i = C_i y_i (1.5) [N]
  Eigen::VectorXd energy;  ///< nt: E = ½ ż'M_s ż + ½ z'K_0 z [J]
  walker::ode::Statistics stats;
};

/// Result of simulate_slow(); row j is the state at t(j).
struct SlowTransient {
  Eigen::VectorXd t;
  Eigen::MatrixXd q;     ///< nt × 6
  Eigen::MatrixXd qdot;  ///< nt × 6
  walker::ode::Statistics stats;
};

/// ẋ = A x + B f, x = (z, ż), f = (f_1, ..., f_N) ∈ R^{3N}.
struct FirstOrderSystem {
  Eigen::MatrixXd A;  ///< 2n × 2n: [[0, E], [−M⁻¹K, −M⁻¹D]]
  Eigen::MatrixXd B;  ///< 2n × 3N: [0; M⁻¹P]
};

namespace detail {
using walker::detail::lazy_t;

/// X = M⁻¹ [K D P] by partial-pivoting LU, with a conditioning check; returns the
/// FirstOrderSystem of M z̈ + D ż + K z = P f.
template <class Lazy = void>
FirstOrderSystem companion(const lazy_t<Eigen::MatrixXd, Lazy>& M, const Eigen::MatrixXd& D,
                           const Eigen::MatrixXd& K, const Eigen::MatrixXd& P, const char* where,
                           const char* what, double k) {
  using Mat = lazy_t<Eigen::MatrixXd, Lazy>;
  const Eigen::Index n = M.rows(), m = P.cols();
  const Eigen::PartialPivLU<Mat> lu(M);
  const double rc = lu.rcond();
  require<NumericalError>(rc > static_cast<double>(n) * std::numeric_limits<double>::epsilon(),
                          where, ": the inertia matrix ", what, " is singular to working "
                          "precision at k = ", k, " (reciprocal condition ", rc, ")");
  lazy_t<FirstOrderSystem, Lazy> s;
  s.A = Mat::Zero(2 * n, 2 * n);
  s.A.topRightCorner(n, n).setIdentity();
  s.A.bottomLeftCorner(n, n) = -lu.solve(K);
  s.A.bottomRightCorner(n, n) = -lu.solve(D);
  s.B = Mat::Zero(2 * n, m);
  s.B.bottomRows(n) = lu.solve(P);
  require<NumericalError>(s.A.allFinite() && s.B.allFinite(), where,
                          ": the first-order system is not finite at k = ", k);
  return s;
}

/// The right-hand side ẋ = A x + B f(t) of a FirstOrderSystem with the top rows [0, E]:
/// ẋ_head = x_tail, ẋ_tail = A_bottom x + Σ B_bottom[:, leg] f_leg(t). Allocation-free.
struct LinearForcedRhs {
  const FirstOrderSystem* sys = nullptr;
  const std::vector<Forcing>* forces = nullptr;

  template <class Lazy = void>
  void operator()(double t, const lazy_t<Eigen::Ref<const Eigen::VectorXd>, Lazy>& x,
                  lazy_t<Eigen::Ref<Eigen::VectorXd>, Lazy> xdot) const {
    const lazy_t<FirstOrderSystem, Lazy>& s = *sys;
    const Eigen::Index n = x.size() / 2;
    xdot.head(n) = x.tail(n);
    xdot.tail(n).noalias() = s.A.bottomRows(n) * x;
    for (const Forcing& f : *forces) {
      const Eigen::Vector3d v = f.at(t);
      const Eigen::Index col = 3 * static_cast<Eigen::Index>(f.leg);
      xdot.tail(n).noalias() += s.B.template block<Eigen::Dynamic, 3>(n, col, n, 3) * v;
    }
  }
};

/// Validate the options and return the IntegratorOptions with the per-component atol.
template <class Lazy = void>
walker::ode::IntegratorOptions integrator_options(const SimulationOptions& o, Eigen::Index n,
                                                  double omega_c, const char* where) {
  require(o.method == walker::ode::Method::BDF || o.method == walker::ode::Method::Adams,
          arg_context(where, "options.method"), "is not a valid Method (",
          static_cast<int>(o.method), ")");
  require(o.rtol > 0 && std::isfinite(o.rtol), arg_context(where, "options.rtol"),
          "must be positive and finite, got ", o.rtol);
  require(o.atol > 0 && std::isfinite(o.atol), arg_context(where, "options.atol"),
          "must be positive and finite, got ", o.atol);
  require(o.max_steps > 0, arg_context(where, "options.max_steps"), "must be positive, got ",
          o.max_steps);
  require(o.max_step >= 0 && std::isfinite(o.max_step), arg_context(where, "options.max_step"),
          "must be >= 0 and finite (0: unlimited), got ", o.max_step);
  const int top = o.method == walker::ode::Method::BDF ? 5 : 12;
  require(o.max_order >= 0 && o.max_order <= top, arg_context(where, "options.max_order"),
          "must be in [0, ", top, "] for this method (0: the maximum), got ", o.max_order);
  lazy_t<walker::ode::IntegratorOptions, Lazy> io;
  io.method = o.method;
  io.rtol = o.rtol;
  io.atol = o.atol;
  io.atol_vector.resize(2 * n);
  io.atol_vector.head(n).setConstant(o.atol);
  const double av = o.atol * omega_c;
  io.atol_vector.tail(n).setConstant(av > 0 && std::isfinite(av) ? av : o.atol);
  io.max_steps = o.max_steps;
  io.max_step = o.max_step;
  io.max_order = o.max_order;
  io.stability_limit_detection = o.stability_limit_detection;
  return io;
}

/// sqrt(λmin(K, M)) for symmetric K, M (M > 0): the slowest undamped frequency [rad/s].
template <class Lazy = void>
double slowest_frequency(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<lazy_t<Eigen::MatrixXd, Lazy>> es(
      K, M, Eigen::EigenvaluesOnly);
  if (es.info() != Eigen::Success) return 1.0;
  return std::sqrt(std::max(es.eigenvalues()(0), 0.0));
}

template <class = void>
void check_times(const Eigen::Ref<const Eigen::VectorXd>& times, const char* where) {
  require<DimensionError>(times.size() >= 1, arg_context(where, "times"), "is empty");
  for (Eigen::Index j = 0; j < times.size(); ++j) {
    require(std::isfinite(times[j]), arg_context(where, "times"), "entry ", j,
            " is not finite (", times[j], ")");
    if (j > 0)
      require(times[j] >= times[j - 1], arg_context(where, "times"),
              "must be non-decreasing (times[", j, "] = ", times[j], " < times[", j - 1,
              "] = ", times[j - 1], ")");
  }
}

/// Validate every forcing (fields and leg index < N); return all breakpoints.
template <class = void>
std::vector<double> check_forces(const std::vector<Forcing>& forces, Eigen::Index N,
                                 const char* where) {
  std::vector<double> bp;
  for (std::size_t j = 0; j < forces.size(); ++j) {
    const Forcing& f = forces[j];
    const std::string entry = arg_context(where, "forces").str() + "entry " + std::to_string(j) +
                              " (" + f.kind_name() + ")";
    f.check([&entry](const char* field) { return entry + ", field '" + field + "': "; });
    require(f.leg < N, entry, ": leg index ", f.leg, " out of range [0, ", N,
            ") (the model has ", N, " stance legs)");
    const std::vector<double> b = f.breakpoints();
    bp.insert(bp.end(), b.begin(), b.end());
  }
  return bp;
}

inline void check_k(double k, const char* where) {
  require(std::isfinite(k), arg_context(where, "k"), "is not finite (", k, ")");
}

}  // namespace detail

/// (1.6) in the symmetric form as the first-order system of dimension 2n (file header).
template <class Lazy = void>
FirstOrderSystem first_order_system(const detail::lazy_t<SmallMotionModel, Lazy>& model,
                                    double k) {
  detail::check_k(k, "first_order_system");
  const SecondOrderSystem s = model.matrices(k, Form::Symmetric);
  return detail::companion(s.M, s.D, s.K, model.input_matrix(Form::Symmetric),
                           "first_order_system", "M_s", k);
}

/// The forced slow model (§4.2) as a first-order system of dimension 12:
/// x = (q, q̇), A = [[0, E], [−P⁻¹G_q, −P⁻¹B_q]], B = [0; −P⁻¹[L_1', ..., L_N']], P = A_q + k A_F.
/// NumericalError if P is singular (a slow root at infinity, §4.2 caveat).
template <class Lazy = void>
FirstOrderSystem slow_first_order_system(const detail::lazy_t<SmallMotionModel, Lazy>& model,
                                         double k) {
  using Mat = detail::lazy_t<Eigen::MatrixXd, Lazy>;
  detail::check_k(k, "slow_first_order_system");
  const Eigen::Index N = model.num_legs();
  Mat P = model.A_q() + k * model.A_F();
  Mat Lt(6, 3 * N);
  for (Eigen::Index i = 0; i < N; ++i) Lt.template middleCols<3>(3 * i) = -model.L(i).transpose();
  return detail::companion(P, Mat(model.B_q()), Mat(model.G_q()), Lt,
                           "slow_first_order_system", "A_q + k A_F", k);
}

/// Transient of (1.6) at gain k from x0 at times[0], under the leg forces, output at `times`
/// (finite, non-decreasing). Throws InvalidArgument / DimensionError on bad input (messages
/// name the argument), SolverError when CVODE fails (e.g. options.max_steps exceeded),
/// NumericalError on a non-finite state.
template <class Lazy = void>
Transient simulate(const detail::lazy_t<SmallMotionModel, Lazy>& model, double k,
                   const Eigen::Ref<const Eigen::VectorXd>& times, const InitialState& x0 = {},
                   const std::vector<Forcing>& forces = {},
                   const SimulationOptions& options = {}) {
  constexpr const char* where = "simulate";
  detail::check_k(k, where);
  detail::check_times(times, where);
  const Eigen::Index N = model.num_legs(), n = model.dimension(), m = 3 * N;
  require_finite(x0.q, where, "x0.q");
  require_finite(x0.qdot, where, "x0.qdot");
  require<DimensionError>(x0.y.size() == 0 || x0.y.size() == m, arg_context(where, "x0.y"),
                          "has size ", x0.y.size(), ", expected 3N = ", m, " (or 0 for zero)");
  require<DimensionError>(x0.ydot.size() == 0 || x0.ydot.size() == m,
                          arg_context(where, "x0.ydot"), "has size ", x0.ydot.size(),
                          ", expected 3N = ", m, " (or 0 for zero)");
  require_finite(x0.y, where, "x0.y");
  require_finite(x0.ydot, where, "x0.ydot");
  std::vector<double> breakpoints = detail::check_forces(forces, N, where);

  using Mat = detail::lazy_t<Eigen::MatrixXd, Lazy>;
  const FirstOrderSystem sys = first_order_system(model, k);            // (1.6), §3
  const Mat Ms = model.mass_matrix(Form::Symmetric);
  const Mat K0 = model.stiffness(Form::Symmetric).K0;
  const walker::ode::IntegratorOptions io = detail::integrator_options(
      options, n, detail::slowest_frequency(K0, Ms), where);

  detail::lazy_t<Eigen::VectorXd, Lazy> x(2 * n);
  x.template head<6>() = x0.q;
  x.segment(n, 6) = x0.qdot;
  if (x0.y.size() == m) x.segment(6, m) = x0.y; else x.segment(6, m).setZero();
  if (x0.ydot.size() == m) x.tail(m) = x0.ydot; else x.tail(m).setZero();

  walker::ode::BasicIntegrator<Lazy> integrator(2 * n, detail::LinearForcedRhs{&sys, &forces},
                                                io);
  if (options.analytic_jacobian)
    integrator.set_jacobian([&sys](double, const Eigen::Ref<const Eigen::VectorXd>&,
                                   Eigen::Ref<Eigen::MatrixXd> J) { J = sys.A; });
  const detail::lazy_t<walker::ode::Solution, Lazy> sol =
      integrator.solve(times[0], x, times, {}, std::move(breakpoints));

  detail::lazy_t<Transient, Lazy> out;
  out.t = sol.t;
  out.q = sol.y.leftCols(6);
  out.y = sol.y.middleCols(6, m);
  out.qdot = sol.y.middleCols(n, 6);
  out.ydot = sol.y.rightCols(m);
  out.F.resize(sol.y.rows(), m);
  for (Eigen::Index i = 0; i < N; ++i)                                   // F_i = C_i y_i (1.5)
    out.F.template middleCols<3>(3 * i) = out.y.template middleCols<3>(3 * i) *
                                          model.legs()[static_cast<std::size_t>(i)].C.transpose();
  const Mat Z = sol.y.leftCols(n), V = sol.y.rightCols(n);
  out.energy = 0.5 * ((V * Ms).cwiseProduct(V).rowwise().sum() +
                      (Z * K0).cwiseProduct(Z).rowwise().sum());
  out.stats = sol.stats;
  return out;
}

/// Transient of the forced slow model (§4.2) at gain k from (q0, q̇0) at times[0].
/// Errors as simulate(); NumericalError if A_q + k A_F is singular.
template <class Lazy = void>
SlowTransient simulate_slow(
    const detail::lazy_t<SmallMotionModel, Lazy>& model, double k, const Eigen::Ref<const Eigen::VectorXd>& times,
    const Eigen::Matrix<double, 6, 1>& q0 = Eigen::Matrix<double, 6, 1>::Zero(),
    const Eigen::Matrix<double, 6, 1>& qdot0 = Eigen::Matrix<double, 6, 1>::Zero(),
    const std::vector<Forcing>& forces = {}, const SimulationOptions& options = {}) {
  constexpr const char* where = "simulate_slow";
  detail::check_k(k, where);
  detail::check_times(times, where);
  require_finite(q0, where, "q0");
  require_finite(qdot0, where, "qdot0");
  std::vector<double> breakpoints = detail::check_forces(forces, model.num_legs(), where);

  const FirstOrderSystem sys = slow_first_order_system(model, k);       // §4.2
  const walker::ode::IntegratorOptions io = detail::integrator_options(
      options, 6, detail::slowest_frequency(model.G_q(), model.A_q()), where);
  detail::lazy_t<Eigen::VectorXd, Lazy> x(12);
  x << q0, qdot0;
  walker::ode::BasicIntegrator<Lazy> integrator(12, detail::LinearForcedRhs{&sys, &forces}, io);
  if (options.analytic_jacobian)
    integrator.set_jacobian([&sys](double, const Eigen::Ref<const Eigen::VectorXd>&,
                                   Eigen::Ref<Eigen::MatrixXd> J) { J = sys.A; });
  const detail::lazy_t<walker::ode::Solution, Lazy> sol =
      integrator.solve(times[0], x, times, {}, std::move(breakpoints));
  SlowTransient out;
  out.t = sol.t;
  out.q = sol.y.leftCols(6);
  out.qdot = sol.y.rightCols(6);
  out.stats = sol.stats;
  return out;
}

// ---- compiled instances (walker/instance.hpp) -----------------------------------------------

WALKER_INSTANCE(hexapod_simulate, Forcing Forcing::step<>(int, const Eigen::Vector3d&, double))
WALKER_INSTANCE(hexapod_simulate,
                Forcing Forcing::pulse<>(int, const Eigen::Vector3d&, double, double))
WALKER_INSTANCE(hexapod_simulate,
                Forcing Forcing::harmonic<>(int, const Eigen::Vector3d&, const Eigen::Vector3d&,
                                            double))
WALKER_INSTANCE(hexapod_simulate,
                Forcing Forcing::sampled<>(int, Eigen::VectorXd, Eigen::MatrixX3d))
WALKER_INSTANCE(hexapod_simulate, Eigen::Vector3d Forcing::at<>(double) const)
WALKER_INSTANCE(hexapod_simulate,
                FirstOrderSystem detail::companion<>(const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                                     const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                                     const char*, const char*, double))
WALKER_INSTANCE(hexapod_simulate,
                void detail::LinearForcedRhs::operator()<>(
                    double, const Eigen::Ref<const Eigen::VectorXd>&,
                    Eigen::Ref<Eigen::VectorXd>) const)
WALKER_INSTANCE(hexapod_simulate,
                walker::ode::IntegratorOptions detail::integrator_options<>(
                    const SimulationOptions&, Eigen::Index, double, const char*))
WALKER_INSTANCE(hexapod_simulate,
                double detail::slowest_frequency<>(const Eigen::MatrixXd&, const Eigen::MatrixXd&))
WALKER_INSTANCE(hexapod_simulate,
                void detail::check_times<>(const Eigen::Ref<const Eigen::VectorXd>&, const char*))
WALKER_INSTANCE(hexapod_simulate,
                std::vector<double> detail::check_forces<>(const std::vector<Forcing>&,
                                                           Eigen::Index, const char*))
WALKER_INSTANCE(hexapod_simulate,
                FirstOrderSystem first_order_system<>(const SmallMotionModel&, double))
WALKER_INSTANCE(hexapod_simulate,
                FirstOrderSystem slow_first_order_system<>(const SmallMotionModel&, double))
WALKER_INSTANCE(hexapod_simulate,
                Transient simulate<>(const SmallMotionModel&, double,
                                     const Eigen::Ref<const Eigen::VectorXd>&, const InitialState&,
                                     const std::vector<Forcing>&, const SimulationOptions&))
WALKER_INSTANCE(hexapod_simulate,
                SlowTransient simulate_slow<>(const SmallMotionModel&, double,
                                              const Eigen::Ref<const Eigen::VectorXd>&,
                                              const Eigen::Matrix<double, 6, 1>&,
                                              const Eigen::Matrix<double, 6, 1>&,
                                              const std::vector<Forcing>&,
                                              const SimulationOptions&))

}  // namespace walker::hexapod
