// walker/biped/balancer_simulate.hpp — the hybrid, event-switched balancer (biped.md §4): the
// attitude as a unit quaternion plus the body angular velocity, (1.4) in its weighted form
// integrated phase by phase on the CVODE layer (each phase with its own support, a fresh start
// of the integrator at each switch; state-dependent switches located by CVODE's root finding),
// and at the requested times the attitude (q, Q, the paper's ψ, θ, φ), ω, L and the reactions.
#pragma once

#include <walker/biped/balancer_dynamics.hpp>
#include <walker/biped/body.hpp>
#include <walker/biped/footprint_track.hpp>
#include <walker/biped/trajectory.hpp>
#include <walker/error.hpp>
#include <walker/instance.hpp>
#include <walker/ode/integrator.hpp>

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace walker::biped {

/// Initial state: unit quaternion q = (w, x, y, z) and body angular velocity ω_b.
struct BalancerState {
  Eigen::Vector4d q{1, 0, 0, 0};
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();

  /// From the paper's Euler angles (§2) and ω_b.
  template <class = void>
  static BalancerState from_euler(double psi, double theta, double phi,
                                  const Eigen::Vector3d& omega_b = Eigen::Vector3d::Zero());
  /// From an attitude and the angular momentum about O in the fixed frame, ω_b = I⁻¹ Qᵀ L.
  template <class = void>
  static BalancerState from_momentum(const Body& body, const Eigen::Matrix3d& Q, const Eigen::Vector3d& L);
};

template <class>
BalancerState BalancerState::from_euler(double psi, double theta, double phi,
                                        const Eigen::Vector3d& omega_b) {
  return {quaternion_from_rotation(rotation_from_euler(psi, theta, phi)), omega_b};
}

template <class Lazy>
BalancerState BalancerState::from_momentum(const Body& body, const Eigen::Matrix3d& Q,
                                           const Eigen::Vector3d& L) {
  const walker::detail::lazy_t<Eigen::Matrix3d, Lazy>& I = body.inertia;
  return {quaternion_from_rotation(Q), I.llt().solve(Q.transpose() * L)};
}

struct BalancerOptions {
  ode::Method method = ode::Method::Adams;  ///< the balancer is not stiff
  double rtol = 1e-10;
  double atol = 1e-12;
  double max_step = 0;          ///< 0: unlimited
  long max_steps = 1000000;     ///< over the whole run
  double min_rcond = 1e-10;     ///< conditioning floor of the ω̇ matrix (NumericalError below)
};

/// The balancer's motion at the requested times (column j ↔ t(j)).
struct BalancerMotion {
  Eigen::VectorXd t;
  Eigen::Matrix4Xd q;            ///< unit quaternions (w, x, y, z)
  Eigen::Matrix3Xd euler;        ///< rows ψ, θ, φ (§2), ψ and φ unwrapped
  Eigen::Matrix3Xd omega_body;   ///< ω_b
  Eigen::Matrix3Xd omega;        ///< ω = Q ω_b (fixed frame)
  Eigen::Matrix3Xd L;            ///< angular momentum about O, Q I ω_b (fixed frame)
  Eigen::Matrix3Xd r0, v0, a0;   ///< the suspension point's trajectory
  Eigen::Matrix3Xd R;            ///< total reaction (1.1)
  Eigen::Matrix3Xd R_leg[2];     ///< reaction on leg 0 / leg 1 ((1.3), (1.5)); zero when swinging
  Eigen::Matrix2Xi foothold;     ///< foothold index carried by leg 0 / 1, −1 when swinging
  Eigen::VectorXi phase;         ///< index into `phases`
  Eigen::VectorXd rcond;         ///< conditioning of the ω̇ matrix
  std::vector<Phase> phases;     ///< the phases run (switch times located when state-dependent)
  ode::Statistics stats;         ///< CVODE's counters summed over the phases

  template <class = void>
  Eigen::Matrix3d rotation(Eigen::Index j) const;
};

template <class Lazy>
Eigen::Matrix3d BalancerMotion::rotation(Eigen::Index j) const {
  const walker::detail::lazy_t<Eigen::Matrix4Xd, Lazy>& quaternions = q;
  return rotation_from_quaternion(quaternions.col(j));
}

namespace detail {

/// Loaded contacts of `phase` at time t (§3: single W = E; double W_π = E − Λ, W_ν = Λ).
template <class Lazy = void>
ContactLoads phase_loads(const walker::detail::lazy_t<FootprintTrack, Lazy>& track,
                         const Phase& phase, double t) {
  using Vector3 = walker::detail::lazy_t<Eigen::Vector3d, Lazy>;
  ContactLoads loads;
  if (!phase.double_support()) {
    loads.count = 1;
    loads.contact[0] = {track.footholds.col(phase.front), Vector3::Ones()};
    return loads;
  }
  // s = (t − t_i)/τ_ds over the full double-support duration (a phase cut short by the end
  // of a run keeps its Λ(t))
  const double span = track.double_support;
  const Vector3 lambda = track.transfer.weights(span > 0 ? (t - phase.t_begin) / span : 1.0);
  loads.count = 2;
  loads.contact[0] = {track.footholds.col(phase.rear), Vector3::Ones() - lambda};  // (1.5) R_π
  loads.contact[1] = {track.footholds.col(phase.front), lambda};                    // (1.5) R_ν
  return loads;
}

inline void add_stats(ode::Statistics& a, const ode::Statistics& b) {
  a.steps += b.steps;
  a.rhs_evals += b.rhs_evals;
  a.jac_evals += b.jac_evals;
  a.linear_setups += b.linear_setups;
  a.error_test_failures += b.error_test_failures;
  a.nonlinear_iterations += b.nonlinear_iterations;
  a.nonlinear_failures += b.nonlinear_failures;
  a.root_evals += b.root_evals;
  a.restarts += b.restarts + 1;
  a.last_order = b.last_order;
  a.last_step = b.last_step;
}

inline double unwrap(double value, double previous) {
  constexpr double two_pi = 6.283185307179586476925;
  return value + two_pi * std::round((previous - value) / two_pi);
}

}  // namespace detail

/// Integrate the balancer from (t0, initial) and report it at the requested times
/// (non-decreasing, times(0) ≥ t0 ≥ track.start; the first output may come after t0). Timed
/// tracks switch at their schedule; a track with a DistanceSwitch switches where CVODE
/// locates (r0 − r_k)·u = d.
template <class Lazy = void>
BalancerMotion simulate_balancer(const walker::detail::lazy_t<Body, Lazy>& body,
                                 const walker::detail::lazy_t<SuspensionTrajectory, Lazy>& trajectory,
                                 const walker::detail::lazy_t<FootprintTrack, Lazy>& track,
                                 const walker::detail::lazy_t<BalancerState, Lazy>& initial,
                                 double t0,
                                 const Eigen::Ref<const Eigen::VectorXd>& times,
                                 const BalancerOptions& options = {}) {
  // Eigen's types spelled through Lazy (the same types): the body is analysed on use
  using Vector3 = walker::detail::lazy_t<Eigen::Vector3d, Lazy>;
  using Vector4 = walker::detail::lazy_t<Eigen::Vector4d, Lazy>;
  using Matrix3 = walker::detail::lazy_t<Eigen::Matrix3d, Lazy>;
  using Vec = walker::detail::lazy_t<Eigen::VectorXd, Lazy>;
  using ConstRef = walker::detail::lazy_t<Eigen::Ref<const Eigen::VectorXd>, Lazy>;
  using Ref = walker::detail::lazy_t<Eigen::Ref<Eigen::VectorXd>, Lazy>;
  constexpr const char* where = "simulate_balancer";
  body.validate();
  track.validate();
  require<DimensionError>(times.size() >= 1, arg_context(where, "times"), "is empty");
  require_finite(times, where, "times");
  for (Eigen::Index j = 1; j < times.size(); ++j)
    require(times[j] >= times[j - 1], arg_context(where, "times"), "must be non-decreasing (times[",
            j, "] < times[", j - 1, "])");
  require(std::isfinite(t0), arg_context(where, "t0"), "is not finite (", t0, ")");
  require(times[0] >= t0, arg_context(where, "times"), "starts at ", times[0],
          " before the initial time t0 = ", t0);
  const double t_end = times[times.size() - 1];
  require(t0 >= track.start, arg_context(where, "t0"), "is ", t0,
          ", before the footprint track (start = ", track.start, ")");
  require_finite(initial.q, where, "initial.q");
  require_finite(initial.omega_body, where, "initial.omega_body");
  const double qn = initial.q.norm();
  require(std::abs(qn - 1.0) <= 1e-8, arg_context(where, "initial.q"),
          "must be a unit quaternion (|q| = ", qn, ")");
  require(std::isfinite(options.min_rcond) && options.min_rcond >= 0, arg_context(where, "options.min_rcond"),
          "must be finite and >= 0, got ", options.min_rcond);

  const Eigen::Index n = times.size();
  walker::detail::lazy_t<BalancerMotion, Lazy> out;
  out.t = times;
  out.q.resize(4, n);
  out.euler.resize(3, n);
  out.omega_body.resize(3, n);
  out.omega.resize(3, n);
  out.L.resize(3, n);
  out.r0.resize(3, n);
  out.v0.resize(3, n);
  out.a0.resize(3, n);
  out.R.resize(3, n);
  out.R_leg[0] = Eigen::Matrix3Xd::Zero(3, n);
  out.R_leg[1] = Eigen::Matrix3Xd::Zero(3, n);
  out.foothold = Eigen::Matrix2Xi::Constant(2, n, -1);
  out.phase.resize(n);
  out.rcond.resize(n);

  // The phase the run is in; the right-hand side and the event read it.
  Phase current;
  ode::IntegratorOptions io;
  io.method = options.method;
  io.rtol = options.rtol;
  io.atol = options.atol;
  io.max_step = options.max_step;
  io.max_steps = options.max_steps;
  ode::BasicIntegrator<Lazy> integrator(
      7,
      [&](double t, const ConstRef& y, Ref ydot) {
        const Vector4 qv = y.template head<4>();
        const Vector3 w = y.template tail<3>();
        const Matrix3 Q = rotation_from_quaternion(qv);
        const BalancerAcceleration acc = balancer_acceleration(
            body, Q, w, trajectory(t), detail::phase_loads(track, current, t), options.min_rcond, t);
        // q' = ½ q ⊗ (0, ω_b) (§2)
        ydot[0] = -0.5 * (qv[1] * w[0] + qv[2] * w[1] + qv[3] * w[2]);
        ydot[1] = 0.5 * (qv[0] * w[0] + qv[2] * w[2] - qv[3] * w[1]);
        ydot[2] = 0.5 * (qv[0] * w[1] + qv[3] * w[0] - qv[1] * w[2]);
        ydot[3] = 0.5 * (qv[0] * w[2] + qv[1] * w[1] - qv[2] * w[0]);
        ydot.template tail<3>() = acc.omega_dot_body;
      },
      io);
  Vector3 switch_dir = Vector3::UnitX();
  if (track.distance_switch) {
    switch_dir = track.distance_switch->direction.normalized();
    integrator.set_events(
        1,
        [&](double t, const ConstRef&, Ref g) {
          if (current.double_support() || current.front + 1 >= track.steps()) {
            g[0] = -1;  // no switch pending
            return;
          }
          g[0] = (trajectory(t).r - track.footholds.col(current.front)).dot(switch_dir) -
                 track.distance_switch->distance;
        },
        {+1});
  }

  // Where the run starts: the phase containing t0.
  std::vector<Phase> schedule;
  std::size_t next_phase = 0;
  if (track.timed()) {
    schedule = track.phases(t_end > track.start ? t_end : track.start + 1.0);
    while (next_phase + 1 < schedule.size() && schedule[next_phase].t_end <= t0) ++next_phase;
    current = schedule[next_phase];
  } else {
    current = {track.start, t_end, 0, 0};
  }

  Vec y(7);
  y.template head<4>() = initial.q / qn;
  y.template tail<3>() = initial.omega_body;
  Eigen::Index j = 0;  // next output to fill
  double t = t0;
  auto record = [&](Eigen::Index col, const ConstRef& state) {
    const Vector4 qv = state.template head<4>().normalized();
    const Vector3 w = state.template tail<3>();
    const Matrix3 Q = rotation_from_quaternion(qv);
    const double tc = out.t[col];
    const SuspensionState s = trajectory(tc);
    const ContactLoads loads = detail::phase_loads(track, current, tc);
    const BalancerAcceleration acc = balancer_acceleration(body, Q, w, s, loads, options.min_rcond, tc);
    out.q.col(col) = qv[0] < 0 ? Vector4(-qv) : qv;
    const EulerAngles e = euler_from_rotation(Q);
    out.euler.col(col) << e.psi, e.theta, e.phi;
    if (col > 0)
      for (int r : {0, 2}) out.euler(r, col) = detail::unwrap(out.euler(r, col), out.euler(r, col - 1));
    out.omega_body.col(col) = w;
    out.omega.col(col) = Q * w;
    out.L.col(col) = Q * (body.inertia * w);
    out.r0.col(col) = s.r;
    out.v0.col(col) = s.v;
    out.a0.col(col) = s.a;
    out.R.col(col) = acc.R;
    out.rcond[col] = acc.rcond;
    out.phase[col] = static_cast<int>(out.phases.size());
    if (current.double_support()) {
      const int rear_leg = track.legs[current.rear], front_leg = track.legs[current.front];
      out.R_leg[rear_leg].col(col) = acc.R_contact[0];
      out.R_leg[front_leg].col(col) = acc.R_contact[1];
      out.foothold(rear_leg, col) = current.rear;
      out.foothold(front_leg, col) = current.front;
    } else {
      const int leg = track.legs[current.front];
      out.R_leg[leg].col(col) = acc.R_contact[0];
      out.foothold(leg, col) = current.front;
    }
  };

  while (true) {
    const double tb = std::min(current.t_end, t_end);
    const bool last = !(tb < t_end);
    // outputs of this phase: [t, tb) (the last phase also takes tb)
    Eigen::Index j_end = j;
    while (j_end < n && (out.t[j_end] < tb || (last && out.t[j_end] <= tb))) ++j_end;
    Vec phase_times(j_end - j + 1);
    phase_times.head(j_end - j) = out.t.segment(j, j_end - j);
    phase_times[j_end - j] = tb;
    double t_stop = tb;
    if (tb > t) {
      const walker::detail::lazy_t<ode::Solution, Lazy> sol = integrator.solve(
          t, y, phase_times, [](const ode::Event&, Ref) { return ode::EventAction::Stop; });
      detail::add_stats(out.stats, sol.stats);
      t_stop = sol.t_final;
      for (Eigen::Index k = j; k < j_end; ++k) {
        if (sol.stopped_by_event && !(out.t[k] < t_stop)) {
          j_end = k;
          break;
        }
        record(k, sol.y.row(k - j).transpose());
      }
      y = sol.y_final;
      y.template head<4>().normalize();
    } else {
      for (Eigen::Index k = j; k < j_end; ++k) record(k, y);
    }
    j = j_end;
    t = t_stop;
    current.t_end = t_stop;
    out.phases.push_back(current);
    if (j >= n || !(t < t_end)) break;
    // the next phase
    if (track.timed()) {
      current = schedule[++next_phase];
    } else if (!current.double_support() && track.double_support > 0) {
      current = {t, t + track.double_support, current.front, current.front + 1};
    } else {
      const int k = current.double_support() ? current.front : current.front + 1;
      current = {t, t_end, k, k};
    }
  }
  require<NumericalError>(j >= n, where, ": internal: ", n - j, " outputs not filled");
  for (Eigen::Index k = 0; k < n; ++k)
    out.phase[k] = std::min<int>(out.phase[k], static_cast<int>(out.phases.size()) - 1);
  return out;
}

/// Integrate the balancer from (times(0), initial) over the requested times (non-decreasing,
/// times(0) ≥ track.start): simulate_balancer with t0 = times(0).
template <class Lazy = void>
BalancerMotion simulate_balancer(const walker::detail::lazy_t<Body, Lazy>& body,
                                 const walker::detail::lazy_t<SuspensionTrajectory, Lazy>& trajectory,
                                 const walker::detail::lazy_t<FootprintTrack, Lazy>& track,
                                 const walker::detail::lazy_t<BalancerState, Lazy>& initial,
                                 const Eigen::Ref<const Eigen::VectorXd>& times,
                                 const BalancerOptions& options = {}) {
  require<DimensionError>(times.size() >= 1, arg_context("simulate_balancer", "times"), "is empty");
  return simulate_balancer<Lazy>(body, trajectory, track, initial, times[0], times, options);
}

WALKER_INSTANCE(biped_balancer_simulate,
                BalancerState BalancerState::from_euler<>(double, double, double,
                                                          const Eigen::Vector3d&))
WALKER_INSTANCE(biped_balancer_simulate,
                BalancerState BalancerState::from_momentum<>(const Body&, const Eigen::Matrix3d&,
                                                             const Eigen::Vector3d&))
WALKER_INSTANCE(biped_balancer_simulate,
                Eigen::Matrix3d BalancerMotion::rotation<>(Eigen::Index) const)
WALKER_INSTANCE(biped_balancer_simulate,
                ContactLoads detail::phase_loads<>(const FootprintTrack&, const Phase&, double))
WALKER_INSTANCE(biped_balancer_simulate,
                BalancerMotion simulate_balancer<>(const Body&, const SuspensionTrajectory&,
                                                   const FootprintTrack&, const BalancerState&,
                                                   const Eigen::Ref<const Eigen::VectorXd>&,
                                                   const BalancerOptions&))
WALKER_INSTANCE(biped_balancer_simulate,
                BalancerMotion simulate_balancer<>(const Body&, const SuspensionTrajectory&,
                                                   const FootprintTrack&, const BalancerState&,
                                                   double, const Eigen::Ref<const Eigen::VectorXd>&,
                                                   const BalancerOptions&))

}  // namespace walker::biped
