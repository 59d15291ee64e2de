// walker/locus/adaptive.hpp — root locus with the p points chosen by step control.
//
// From an accepted point p with branches z_b (locus/root_locus.hpp, (T1)–(T3)) a trial step
// h gives p' = p + h, the roots at p' and the assignment. The step is
//   * rejected and halved if   max_b |z_pred,b − z_b(p')| > tol (1 + |z_b(p')|)            (A1)
//     (the first-order predictor error is ~ |z''| h²/2: it is the local error estimate), unless
//     h <= min_step (then accepted and counted in RootLocus::forced_steps);
//   * rejected and halved while h > event_step if an event lies inside it: the sign of Re z
//     changes on a branch (an imaginary-axis crossing, locus/crossings.hpp) or the number of
//     real roots changes (a collision on the real axis, where dz/dp is unbounded);      (A2)
//   * accepted otherwise; after an easy step (error <= tol/4) the next h is doubled, up to
//     max_step (the error grows ~4x per doubling).                                      (A3)
// The last point is exactly pmax. Sequential (each step depends on the last); one solver.
#pragma once

#include <walker/error.hpp>
#include <walker/locus/root_locus.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace walker::locus {

namespace detail {
inline Eigen::Index real_root_count(const Eigen::VectorXcd& z) {
  Eigen::Index c = 0;
  for (Eigen::Index i = 0; i < z.size(); ++i)
    if (finite(z[i]) && std::abs(z[i].imag()) <= 1e-10 * std::abs(z[i])) ++c;  // (rounding-split
                                                                              // real multiples)
  return c;
}
/// (A2): an axis crossing on a branch, or a real-axis collision, between the two states.
inline bool has_event(const Eigen::VectorXcd& z0, const Eigen::VectorXcd& w,
                      const std::vector<Eigen::Index>& perm) {
  for (Eigen::Index b = 0; b < z0.size(); ++b) {
    const Complex a = z0[b], c = w[perm[static_cast<std::size_t>(b)]];
    if (finite(a) && finite(c) && ((a.real() < 0) != (c.real() < 0))) return true;
  }
  return real_root_count(z0) != real_root_count(w);
}
}  // namespace detail

/// Adaptive root locus on [pmin, pmax] (pmin < pmax finite) with predictor tolerance tol > 0
/// (file header (A1)–(A3)); RootLocus::p holds the points used. Throws InvalidArgument for bad
/// input, NumericalError when more than options.max_points points would be needed.
inline RootLocus root_locus_adaptive(const AffineQep& qep, double pmin, double pmax, double tol,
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
    require(std::isfinite(v) && v >= 0, arg_context(where, name), "must be finite and >= 0, got ",
            v);
    return v > 0 ? v : def;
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
    const bool small = hh <= h_min * (1 + 1e-12);
    if (!(e <= tol) && !small) {  // (A1)
      h = std::max(hh / 2, h_min);
      ++rejected;
      continue;
    }
    if (hh > h_evt && detail::has_event(tracker.values(), d.z, perm)) {  // (A2)
      h = std::max(hh / 2, h_min);
      ++rejected;
      continue;
    }
    if (!(e <= tol)) ++forced;
    tracker.advance(d, perm);
    p = pn;
    ps.push_back(p);
    zs.push_back(tracker.values());
    ss.push_back(tracker.slopes());
    es.push_back(err);
    h = (e <= tol / 4) ? std::min(2 * hh, h_max) : hh;  // (A3)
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
  return L;
}

}  // namespace walker::locus
