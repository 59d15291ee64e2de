// walker/locus/adaptive.hpp — root locus with the p points chosen by step control.
//
// From an accepted point p with branches z_b (locus/root_locus.hpp, (T1)–(T3)) a trial step
// h gives p' = p + h, the roots at p' and the assignment. The step is
//   * judged by the rule of locus/step_rule.hpp, shared with the internal steps of a grid:
//     rejected if   e = max_b |z_pred,b − z_b(p')| / (1 + |z_b(p')|) > tol                  (A1)
//     (the first-order predictor error is ~ |z''| h²/2: it is the local error estimate), unless
//     h <= min_step (then accepted and counted in RootLocus::forced_steps), and rejected if
//     its assignment is not certified (A5) (at min_step: NumericalError); retried with
//     h · clamp(0.8 sqrt(1 / E), 0.2, 0.5), E = max(e / tol, rho (A5));
//   * rejected and halved while h > event_step if an event lies inside it: the sign of Re z
//     changes on a branch (an imaginary-axis crossing, locus/crossings.hpp) or the number of
//     real roots changes (a collision on the real axis, where dz/dp is unbounded);      (A2)
//   * accepted otherwise; the next step is h · clamp(0.8 sqrt(1 / E), 0.5, 2), within
//     [min_step, max_step].                                                             (A3)
//   * (A4) as (A2) when the cubic Hermite interpolant of Re z_b on the step (end values and
//     sensitivities (L1)) reaches the other side of the imaginary axis inside the step while
//     both ends are on the same side: two crossings hidden in one step are split apart.
// The last point is exactly pmax. Sequential (each step depends on the last); one solver.
#pragma once

#include <walker/error.hpp>
#include <walker/instance.hpp>
#include <walker/locus/root_locus.hpp>
#include <walker/locus/step_rule.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace walker::locus {

namespace detail {
template <class = void>
Eigen::Index real_root_count(const Eigen::VectorXcd& z) {
  Eigen::Index c = 0;
  for (Eigen::Index i = 0; i < z.size(); ++i)
    if (finite(z[i]) && is_real(z[i])) ++c;  // (step_rule.hpp: rounding-split real multiples)
  return c;
}
/// (A4): the cubic Hermite interpolant of Re z on a step (end values f0, f1, end slopes times
/// the step m0, m1) has an extremum inside on the other side of the axis than both ends (an
/// even number of crossings hidden inside the step).
inline bool hidden_crossing(double f0, double f1, double m0, double m1) {
  if ((f0 < 0) != (f1 < 0)) return false;
  const double a = 2 * (f0 - f1) + m0 + m1, b = 3 * (f1 - f0) - 2 * m0 - m1, c = m0;
  auto f = [&](double t) { return ((a * t + b) * t + c) * t + f0; };
  auto other_side = [&](double t) { return t > 0 && t < 1 && ((f(t) < 0) != (f0 < 0)); };
  const double A = 3 * a, B = 2 * b;  // f'(t) = A t² + B t + c
  if (A == 0) return B != 0 && other_side(-c / B);
  const double disc = B * B - 4 * A * c;
  if (disc < 0) return false;
  const double sq = std::sqrt(disc);
  return other_side((-B - sq) / (2 * A)) || other_side((-B + sq) / (2 * A));
}

/// (A2) and (A4): an axis crossing on a branch, a hidden double crossing, or a real-axis
/// collision, between the two states (step h; slopes NaN where unreliable).
template <class = void>
bool has_event(const Eigen::VectorXcd& z0, const Eigen::VectorXcd& s0, const Eigen::VectorXcd& w,
               const Eigen::VectorXcd& sw, double h, const std::vector<Eigen::Index>& perm) {
  for (Eigen::Index b = 0; b < z0.size(); ++b) {
    const auto j = perm[static_cast<std::size_t>(b)];
    const Complex a = z0[b], c = w[j];
    if (!finite(a) || !finite(c)) continue;
    if ((a.real() < 0) != (c.real() < 0)) return true;
    if (finite(s0[b]) && finite(sw[j]) &&
        hidden_crossing(a.real(), c.real(), h * s0[b].real(), h * sw[j].real()))
      return true;
  }
  return real_root_count(z0) != real_root_count(w);
}
}  // namespace detail

/// Adaptive root locus of an AffineQep or a QepCallback on [pmin, pmax] (pmin < pmax finite)
/// with predictor tolerance tol > 0
/// (file header (A1)–(A5)); RootLocus::p holds the points used. Throws InvalidArgument for bad
/// input, NumericalError when more than options.max_points points would be needed or when a
/// step cannot be certified at options.min_step (naming p).
template <class Family>
RootLocus root_locus_adaptive(const Family& qep, double pmin, double pmax, double tol,
                              const LocusOptions& options = {}) {
  constexpr const char* where = "root_locus_adaptive";
  const Eigen::Index n = validate(qep, where);
  require(std::isfinite(pmin), arg_context(where, "pmin"), "is not finite (", pmin, ")");
  require(std::isfinite(pmax), arg_context(where, "pmax"), "is not finite (", pmax, ")");
  require(pmin < pmax, arg_context(where, "pmin"), "must be < pmax, got pmin = ", pmin,
          ", pmax = ", pmax);
  require(std::isfinite(tol) && tol > 0, arg_context(where, "tol"),
          "must be finite and > 0, got ", tol);
  detail::check_options(options, where);
  auto step_opt = [&](double v, double def, const char* name) {
    return detail::step_option(v, def, where, name);
  };
  const double span = pmax - pmin;
  const double h_max = step_opt(options.max_step, span / 8, "options.max_step");
  const double h_min = std::min(step_opt(options.min_step, 1e-10 * span, "options.min_step"), h_max);
  const double h_evt = step_opt(options.event_step, 1e-3 * span, "options.event_step");
  double h = std::clamp(step_opt(options.initial_step, span / 64, "options.initial_step"), h_min,
                        h_max);

  const Eigen::Index N = 2 * n;
  detail::PointSolver solver(qep, options.method);
  detail::Tracker tracker(options.vector_weight);
  detail::Certifier certifier;
  detail::PointData d;
  solver.solve(pmin, d);
  tracker.start(d);

  std::vector<double> ps{pmin};
  std::vector<Eigen::VectorXcd> zs{tracker.values()}, ss{tracker.slopes()};
  std::vector<Eigen::VectorXd> es{Eigen::VectorXd::Zero(N)};
  std::vector<Eigen::Index> perm;
  Eigen::VectorXd err;
  Eigen::Index forced = 0, rejected = 0;
  double p = pmin;
  while (p < pmax) {
    require<NumericalError>(ps.size() < options.max_points, where, ": more than ",
                            options.max_points, " points needed (tol = ", tol,
                            "); raise options.max_points or tol");
    const bool last = p + h >= pmax;
    const double pn = last ? pmax : p + h;
    const double hh = pn - p;
    solver.solve(pn, d);
    const double e = tracker.assign(d, perm, err);
    const detail::StepCheck check =
        certifier.check(tracker.values(), tracker.assignment_prediction(), nullptr, d.z, perm,
                        &tracker.vectors(), &d.U, true);
    // h is exactly h_min after a halving that reached it; hh = pn − p may differ from h by
    // rounding, so it is tested separately (only the last, shortened step has hh < h)
    const bool small = h <= h_min || hh <= h_min;
    const detail::StepVerdict v = detail::step_verdict(e, tol, check, small);  // (A1), (A5)
    if (!v.accept) {
      if (!check.certified && small)
        detail::fail_uncertified(where, p, pn, h_min, check, tracker.values());
      h = std::max(hh * v.factor, h_min);
      ++rejected;
      continue;
    }
    if (hh > h_evt &&
        detail::has_event(tracker.values(), tracker.slopes(), d.z, d.slope, hh, perm)) {  // (A2)
      h = std::max(hh / 2, h_min);
      ++rejected;
      continue;
    }
    if (v.forced) ++forced;
    tracker.advance(d, perm);
    p = pn;
    ps.push_back(p);
    zs.push_back(tracker.values());
    ss.push_back(tracker.slopes());
    es.push_back(err);
    h = std::clamp(hh * v.factor, h_min, h_max);  // (A3)
    if (last) break;
  }

  RootLocus L;
  const auto np = static_cast<Eigen::Index>(ps.size());
  detail::init_locus(L, np, N);
  for (Eigen::Index i = 0; i < np; ++i) {
    const auto u = static_cast<std::size_t>(i);
    L.p[i] = ps[u];
    L.roots.row(i) = zs[u].transpose();
    L.slope.row(i) = ss[u].transpose();
    L.predictor_error.row(i) = es[u].transpose();
    for (Eigen::Index b = 0; b < N; ++b) {
      const std::complex<double> z = zs[u][b];
      const double rel = detail::finite(z) ? es[u][b] / (1.0 + std::abs(z)) : es[u][b];
      L.max_predictor_error[b] = std::max(L.max_predictor_error[b], rel);
    }
  }
  L.forced_steps = forced;
  L.rejected_steps = rejected;
  L.internal_steps = np - 1;
  return L;
}

WALKER_INSTANCE(locus_adaptive, Eigen::Index detail::real_root_count<>(const Eigen::VectorXcd&))
WALKER_INSTANCE(locus_adaptive,
                bool detail::has_event<>(const Eigen::VectorXcd&, const Eigen::VectorXcd&,
                                         const Eigen::VectorXcd&, const Eigen::VectorXcd&, double,
                                         const std::vector<Eigen::Index>&))
WALKER_INSTANCE(locus_adaptive,
                RootLocus root_locus_adaptive<AffineQep>(const AffineQep&, double, double, double,
                                                         const LocusOptions&))
WALKER_INSTANCE(locus_adaptive,
                RootLocus root_locus_adaptive<QepCallback>(const QepCallback&, double, double,
                                                           double, const LocusOptions&))

}  // namespace walker::locus
