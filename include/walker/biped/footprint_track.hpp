// walker/biped/footprint_track.hpp — the footprint track and phase schedule (biped.md §3, §4):
// a sequence of support points (footholds) with the times at which the support switches to
// the next one, optional double-support phases of duration τ_ds with the load-transfer weights
// Λ(t) of (1.5) (scalar λ(t) or diagonal), and optional state-dependent switching ("switch when
// O passes a given distance beyond the foot"), which the simulation locates with CVODE's events.
#pragma once

#include <walker/error.hpp>
#include <walker/instance.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace walker::biped {

/// Shape of one weight λ_k(s) over a double-support phase, s = (t − t_i)/τ_ds ∈ [0, 1];
/// every shape is monotone with λ(0) = 0, λ(1) = 1 (1.5).
enum class TransferShape {
  Linear,      ///< λ = s
  Smoothstep,  ///< λ = 3s² − 2s³ (λ' = 0 at both ends)
  Cosine,      ///< λ = (1 − cos πs)/2
};

/// The load-transfer weights Λ(t) = diag(λ_1, λ_2, λ_3) of (1.5) in fixed-frame components:
/// R_ν = Λ R (front leg, next single support), R_π = (E − Λ) R (rear leg, about to lift).
/// Λ is a function of the phase fraction s = (t − t_i)/τ_ds ∈ [0, 1], the same in every
/// double-support phase: three built-in shapes, or any user law (`function`, `table`). A user
/// law is validated once: λ_k(0) = 0 and λ_k(1) = 1 (the conditions of (1.5), to 1e-12) and
/// finite values; (1.5) imposes nothing else (monotonicity, 0 ≤ λ_k ≤ 1 are not required).
struct LoadTransfer {
  using Function = std::function<Eigen::Vector3d(double s)>;

  std::array<TransferShape, 3> shapes{TransferShape::Linear, TransferShape::Linear,
                                      TransferShape::Linear};
  Function custom{};          ///< a user law s ↦ (λ_1, λ_2, λ_3); empty: the shapes
  std::string name{};         ///< description of the user law
  bool custom_scalar = false; ///< the user law has λ_1 = λ_2 = λ_3

  static LoadTransfer scalar(TransferShape s) { return LoadTransfer{{s, s, s}}; }
  static LoadTransfer diagonal(TransferShape x, TransferShape y, TransferShape z) {
    return LoadTransfer{{x, y, z}};
  }
  /// A user law s ↦ (λ_1, λ_2, λ_3), s ∈ [0, 1] (never called outside [0, 1]); `scalar`
  /// declares λ_1 = λ_2 = λ_3. Validated at s = 0 and s = 1 ((1.5)); every later value is
  /// checked for finiteness (NumericalError naming s).
  static LoadTransfer function(Function f, bool scalar_law = false,
                               std::string description = "user function") {
    constexpr const char* where = "LoadTransfer.function";
    require(static_cast<bool>(f), arg_context(where, "f"), "is empty");
    LoadTransfer t;
    t.custom = std::move(f);
    t.name = std::move(description);
    t.custom_scalar = scalar_law;
    t.validate_ends(where, "f");
    return t;
  }
  /// A sampled law: λ_k(s) piecewise linear through (s_j, values(k, j)); s strictly increasing
  /// from 0 to 1 (both included), values finite with λ_k(0) = 0, λ_k(1) = 1 (1.5). `values` has
  /// 1 row (scalar λ) or 3 rows (diagonal Λ) and one column per sample.
  static LoadTransfer table(const Eigen::VectorXd& s, const Eigen::MatrixXd& values) {
    constexpr const char* where = "LoadTransfer.table";
    const Eigen::Index n = s.size();
    require<DimensionError>(n >= 2, arg_context(where, "s"), "needs at least 2 samples, got ", n);
    require<DimensionError>((values.rows() == 1 || values.rows() == 3) && values.cols() == n,
                            arg_context(where, "values"), "must have 1 or 3 components per sample (",
                            n, " samples), got ", values.rows(), " x ", values.cols());
    require_finite(s, where, "s");
    require_finite(values, where, "values");
    require(s[0] == 0.0 && s[n - 1] == 1.0, arg_context(where, "s"),
            "must run from 0 to 1 (the phase fraction (t - t_i)/tau_ds), got ", s[0], " .. ", s[n - 1]);
    for (Eigen::Index j = 1; j < n; ++j)
      require(s[j] > s[j - 1], arg_context(where, "s"), "must be strictly increasing (s[", j,
              "] = ", s[j], " <= s[", j - 1, "] = ", s[j - 1], ")");
    Eigen::Matrix3Xd v(3, n);
    for (int k = 0; k < 3; ++k) v.row(k) = values.row(values.rows() == 1 ? 0 : k);
    LoadTransfer t;
    t.custom_scalar = values.rows() == 1;
    t.name = "table of " + std::to_string(n) + " samples";
    t.custom = [s, v](double x) -> Eigen::Vector3d {
      const Eigen::Index m = s.size();
      const Eigen::Index j = std::clamp<Eigen::Index>(
          static_cast<Eigen::Index>(std::upper_bound(s.data(), s.data() + m, x) - s.data()) - 1, 0, m - 2);
      const double w = (x - s[j]) / (s[j + 1] - s[j]);
      return (1.0 - w) * v.col(j) + w * v.col(j + 1);
    };
    t.validate_ends(where, "values");
    return t;
  }

  bool is_custom() const { return static_cast<bool>(custom); }
  /// One weight λ(t) for all components, i.e. the contact point r_λ of (1.6).
  bool is_scalar() const {
    return is_custom() ? custom_scalar : shapes[0] == shapes[1] && shapes[1] == shapes[2];
  }

  static double value(TransferShape shape, double s) {
    s = std::clamp(s, 0.0, 1.0);
    switch (shape) {
      case TransferShape::Linear: return s;
      case TransferShape::Smoothstep: return s * s * (3.0 - 2.0 * s);
      case TransferShape::Cosine: return 0.5 * (1.0 - std::cos(3.14159265358979323846 * s));
    }
    return s;
  }
  /// (λ_1, λ_2, λ_3) at s ∈ [0, 1] (clamped).
  Eigen::Vector3d weights(double s) const {
    if (!is_custom()) return {value(shapes[0], s), value(shapes[1], s), value(shapes[2], s)};
    s = std::clamp(s, 0.0, 1.0);
    Eigen::Vector3d w = custom(s);
    if (!w.allFinite())
      fail<NumericalError>("LoadTransfer (", name, "): non-finite weights at s = ", s);
    return w;
  }

 private:
  void validate_ends(const char* where, const char* arg) const {
    const Eigen::Vector3d w0 = custom(0.0), w1 = custom(1.0);
    require(w0.allFinite() && w1.allFinite(), arg_context(where, arg), "gives non-finite weights at s = 0 or 1");
    require(w0.cwiseAbs().maxCoeff() <= 1e-12, arg_context(where, arg),
            "must give Lambda(0) = 0 at the start of double support (1.5), got (", w0[0], ", ", w0[1],
            ", ", w0[2], ")");
    require((w1.array() - 1.0).abs().maxCoeff() <= 1e-12, arg_context(where, arg),
            "must give Lambda(1) = E at the end of double support (1.5), got (", w1[0], ", ", w1[1],
            ", ", w1[2], ")");
  }
};

/// State-dependent switching: single support on foothold k ends when O has passed `distance`
/// beyond it along `direction`, (r0(t) − r_k) · direction = distance (crossing upwards).
struct DistanceSwitch {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  double distance = 0;
};

/// One phase of the schedule: single support on foothold `front` (rear == front) or double
/// support from foothold `rear` (π) to `front` (ν) over [t_begin, t_end].
struct Phase {
  double t_begin = 0;
  double t_end = 0;
  int rear = 0;
  int front = 0;
  bool double_support() const { return rear != front; }
};

/// The footprint track. Step k is carried by footholds(:, k) on leg legs(k) from the switch
/// time t_k (t_0 = start) to t_{k+1}; for k ≥ 1 it opens with a double-support phase
/// [t_k, t_k + τ_ds] from foothold k−1 to foothold k when double_support = τ_ds > 0. The last
/// foothold carries the body until the end of any simulation. Timed switching: switch_times =
/// (t_1, …, t_{K−1}) strictly increasing after start; state-dependent switching
/// (distance_switch set): switch_times is empty and the times are located by events.
template <class Lazy = void>
struct BasicFootprintTrack {
  Eigen::Matrix3Xd footholds;
  Eigen::VectorXi legs;
  double start = 0;
  Eigen::VectorXd switch_times;
  double double_support = 0;
  LoadTransfer transfer;
  std::optional<DistanceSwitch> distance_switch;

  BasicFootprintTrack() = default;
  BasicFootprintTrack(Eigen::Matrix3Xd points, Eigen::VectorXi leg_of_step, double t_start,
                      Eigen::VectorXd switches, double tau_ds = 0, LoadTransfer weights = {},
                      std::optional<DistanceSwitch> by_distance = std::nullopt)
      : footholds(std::move(points)),
        legs(std::move(leg_of_step)),
        start(t_start),
        switch_times(std::move(switches)),
        double_support(tau_ds),
        transfer(std::move(weights)),
        distance_switch(std::move(by_distance)) {
    validate();
  }

  Eigen::Index steps() const { return footholds.cols(); }
  bool timed() const { return !distance_switch.has_value(); }

  void validate() const;

  /// The phases of a timed track over [start, t_end] (the last one ends at t_end).
  std::vector<Phase> phases(double t_end) const;
};

using FootprintTrack = BasicFootprintTrack<>;

template <class Lazy>
void BasicFootprintTrack<Lazy>::validate() const {
  constexpr const char* where = "FootprintTrack";
  const Eigen::Index K = footholds.cols();
  require<DimensionError>(K >= 1, arg_context(where, "footholds"), "is empty");
  require_finite(footholds, where, "footholds");
  require<DimensionError>(legs.size() == K, arg_context(where, "legs"), "has ", legs.size(),
                          " entries, expected one per foothold (", K, ")");
  for (Eigen::Index k = 0; k < K; ++k)
    require(legs[k] == 0 || legs[k] == 1, arg_context(where, "legs"), "entry ", k,
            " must be 0 or 1, got ", legs[k]);
  for (Eigen::Index k = 1; k < K; ++k)
    require(legs[k] != legs[k - 1], arg_context(where, "legs"), "steps ", k - 1, " and ", k,
            " are on the same leg ", legs[k], " (a walking biped alternates its legs)");
  require(std::isfinite(start), arg_context(where, "start"), "is not finite (", start, ")");
  require(std::isfinite(double_support) && double_support >= 0, arg_context(where, "double_support"),
          "must be finite and >= 0, got ", double_support);
  require_finite(switch_times, where, "switch_times");
  if (distance_switch) {
    require<DimensionError>(switch_times.size() == 0, arg_context(where, "switch_times"),
                            "must be empty with state-dependent switching (the times are located "
                            "by events), got ", switch_times.size(), " entries");
    const double n = distance_switch->direction.norm();
    require(std::isfinite(n) && n > 0, arg_context(where, "distance_switch.direction"),
            "must be a finite non-zero vector");
    require(std::isfinite(distance_switch->distance), arg_context(where, "distance_switch.distance"),
            "is not finite");
    return;
  }
  require<DimensionError>(switch_times.size() == K - 1, arg_context(where, "switch_times"), "has ",
                          switch_times.size(), " entries, expected one per step change (", K - 1, ")");
  double prev = start;
  for (Eigen::Index k = 0; k + 1 < K; ++k) {
    const double tk = switch_times[k];
    require(tk > prev, arg_context(where, "switch_times"), "is out of time order: t_", k + 1, " = ",
            tk, " is not after ", k == 0 ? "start = " : "the previous switch ", prev);
    if (k > 0)
      require(double_support < tk - prev, arg_context(where, "double_support"), "(", double_support,
              ") does not fit in step ", k, " of duration ", tk - prev);
    prev = tk;
  }
}

template <class Lazy>
std::vector<Phase> BasicFootprintTrack<Lazy>::phases(double t_end) const {
  require(timed(), "FootprintTrack.phases: state-dependent switching has no schedule before "
                   "the simulation (use the switch times the simulation reports)");
  require(std::isfinite(t_end) && t_end > start, arg_context("FootprintTrack.phases", "t_end"),
          "must be after start = ", start, ", got ", t_end);
  std::vector<Phase> out;
  const Eigen::Index K = steps();
  for (Eigen::Index k = 0; k < K; ++k) {
    const double tk = k == 0 ? start : switch_times[k - 1];
    if (tk >= t_end) break;
    const double tnext = k + 1 < K ? std::min(switch_times[k], t_end) : t_end;
    double ts = tk;
    if (k > 0 && double_support > 0) {
      ts = std::min(tk + double_support, tnext);
      out.push_back({tk, ts, static_cast<int>(k - 1), static_cast<int>(k)});
    }
    if (ts < tnext) out.push_back({ts, tnext, static_cast<int>(k), static_cast<int>(k)});
  }
  return out;
}

/// Parameters of the paper's gait (4.1), (4.2): O at (x0 + V t, 0, z0); step i on
/// [t_i, t_{i+1}), t_i = start + iT/2, foothold (x_ν⁰ + V t_i, (−1)^i y0, 0), x_ν⁰ = x0 − Δ0.
struct ComfortableGaitSpec {
  double V = 1;        ///< speed of O along x
  double T = 1;        ///< period (two steps)
  double y0 = 0.1;     ///< half track width
  double x0 = 0;       ///< x of O at t = 0
  int steps = 8;       ///< number of footholds
  /// Δ0 = x0 − x_ν⁰; NaN (default): the feasibility condition (4.4) Δ0 = −VT/4.
  double Delta0 = std::numeric_limits<double>::quiet_NaN();
  double start = 0;
  double double_support = 0;  ///< τ_ds (0: the paper's single-support walking)
  LoadTransfer transfer{};
};

/// The footprint track of (4.2) (the (−1)^i alternation of §13), with (4.4) by default.
template <class Lazy = void>
FootprintTrack comfortable_gait_track(const ComfortableGaitSpec& s) {
  constexpr const char* where = "comfortable_gait_track";
  require(std::isfinite(s.V), arg_context(where, "V"), "is not finite (", s.V, ")");
  require(std::isfinite(s.T) && s.T > 0, arg_context(where, "T"), "must be finite and positive, got ", s.T);
  require(std::isfinite(s.y0), arg_context(where, "y0"), "is not finite (", s.y0, ")");
  require(std::isfinite(s.x0), arg_context(where, "x0"), "is not finite (", s.x0, ")");
  require(s.steps >= 1, arg_context(where, "steps"), "must be >= 1, got ", s.steps);
  require(!std::isinf(s.Delta0), arg_context(where, "Delta0"), "is infinite");
  const double Delta0 = std::isnan(s.Delta0) ? -s.V * s.T / 4.0 : s.Delta0;  // (4.4)
  const double xnu0 = s.x0 - Delta0;
  walker::detail::lazy_t<Eigen::Matrix3Xd, Lazy> points(3, s.steps);
  Eigen::VectorXi legs(s.steps);
  Eigen::VectorXd switches(s.steps - 1);
  for (int i = 0; i < s.steps; ++i) {
    const double ti = s.start + 0.5 * i * s.T;
    points.col(i) << xnu0 + s.V * ti, (i % 2 == 0 ? 1.0 : -1.0) * s.y0, 0.0;  // (4.2)
    legs[i] = i % 2;
    if (i > 0) switches[i - 1] = ti;
  }
  return FootprintTrack(points, legs, s.start, switches, s.double_support, s.transfer);
}

WALKER_INSTANCE(biped_footprint_track, struct BasicFootprintTrack<void>)
WALKER_INSTANCE(biped_footprint_track,
                FootprintTrack comfortable_gait_track<>(const ComfortableGaitSpec&))

}  // namespace walker::biped
