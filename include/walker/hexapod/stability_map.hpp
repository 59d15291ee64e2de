// walker/hexapod/stability_map.hpp — stability maps of the physical hexapod over leg
// configurations (hexapod.md §6.5, §12): on a grid of foot positions (reach ρ × depth h in the
// leg plane, §6.2) for a stance set and a list of force-feedback gains k, per point: the exact
// stability degree of the full system (1.6), the stability degrees of the reduced fast (2.4)
// and slow (2.10) problems, the Metelitsyn margins (2.7) and (2.12) in matrix and scalar form,
// the definiteness indicator λmin sym(A_q + k A_F) (§4.2 caveat), and the distances to the
// singular sets in units of l2; points outside the workspace (or at a singular stance) are
// masked. The grid is split over threads; every point is independent and deterministic, so a
// threaded map equals the single-threaded one bit for bit.
#pragma once

#include <walker/detail/parallel_for.hpp>
#include <walker/error.hpp>
#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/fast_slow.hpp>
#include <walker/hexapod/metelitsyn.hpp>
#include <walker/hexapod/physical_model.hpp>
#include <walker/instance.hpp>

#include <Eigen/Core>

#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

namespace walker::hexapod {

struct StabilityMapOptions {
  std::vector<double> gains{40.0};
  std::vector<int> stance_legs;  ///< empty: every leg of the machine
  int threads = 0;               ///< 0: std::thread::hardware_concurrency()
  double length_unit = std::numeric_limits<double>::quiet_NaN();  ///< ℓ of (2.12); NaN: the machine's
  /// Called from the calling thread about every 50 ms and at the end with (points done, total).
  std::function<void(std::size_t, std::size_t)> progress;
};

/// Per gain (index g) matrices with rows = depth, columns = reach; NaN where masked.
struct StabilityMap {
  Eigen::VectorXd reach, depth;        ///< grid axes [m]
  std::vector<double> gains;
  double length_unit = 0;              ///< ℓ used by (2.12)
  double l2 = 0;                       ///< the unit of the distances
  Eigen::MatrixXi workspace;           ///< 1 where the stance was built (inside the workspace)
  Eigen::MatrixXd d_axis, d_out, d_in;  ///< distances to the singular sets / l2 (minima over legs)
  std::vector<Eigen::MatrixXd> stability_degree;  ///< δ of the full system (> 0: stable)
  std::vector<Eigen::MatrixXd> fast_degree;       ///< −max Re w of (2.4) (C¹ = C, B¹ = B)
  std::vector<Eigen::MatrixXd> slow_degree;       ///< −max Re z of (2.10) (finite roots)
  std::vector<Eigen::MatrixXd> fast_rho, fast_rho_scalar;  ///< (2.7): > 1 means the condition holds
  std::vector<Eigen::MatrixXd> slow_rho, slow_rho_scalar;  ///< (2.12) with ℓ
  std::vector<Eigen::MatrixXd> fast_exact;        ///< 1 where every eigenvector passes b²p > e²a (2.7)
  std::vector<Eigen::MatrixXd> slow_exact;        ///< same for (2.12)
  std::vector<Eigen::MatrixXd> Ps_min_eig;        ///< λmin sym(A_q + k A_F) (scaled by ℓ)
  std::size_t failed_points = 0;                  ///< inside the workspace but an analysis failed
};

namespace detail {

template <class = void>
double max_real_finite(const Eigen::VectorXcd& z) {
  double m = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < z.size(); ++i)
    if (std::isfinite(z[i].real()) && std::isfinite(z[i].imag())) m = std::max(m, z[i].real());
  return m;
}

}  // namespace detail

/// The stability map of `machine` over reach × depth (see the file header).
template <class Lazy = void>
StabilityMap stability_map(const PhysicalHexapod& machine, const Eigen::Ref<const Eigen::VectorXd>& reach,
                           const Eigen::Ref<const Eigen::VectorXd>& depth,
                           const StabilityMapOptions& o = {}) {
  constexpr const char* where = "stability_map";
  require<DimensionError>(reach.size() >= 1, arg_context(where, "reach"), "is empty");
  require<DimensionError>(depth.size() >= 1, arg_context(where, "depth"), "is empty");
  require_finite(reach, where, "reach");
  require_finite(depth, where, "depth");
  require(!o.gains.empty(), arg_context(where, "gains"), "is empty");
  for (double k : o.gains)
    require(std::isfinite(k) && k >= 0, arg_context(where, "gains"), "must be finite and >= 0, got ", k);
  require(o.threads >= 0, arg_context(where, "threads"), "must be >= 0, got ", o.threads);
  validate(machine);  // bad data raises here, not as masked points
  const std::vector<int> stance = o.stance_legs.empty() ? all_legs(machine) : o.stance_legs;
  require(stance.size() >= 3, arg_context(where, "stance_legs"), "needs at least 3 legs, got ", stance.size());
  for (std::size_t a = 0; a < stance.size(); ++a) {
    require(stance[a] >= 0 && stance[a] < static_cast<int>(machine.legs.size()), arg_context(where, "stance_legs"),
            "entry ", a, " = ", stance[a], " is not a leg of the machine (0 .. ", machine.legs.size() - 1, ")");
    for (std::size_t b = 0; b < a; ++b)
      require(stance[a] != stance[b], arg_context(where, "stance_legs"), "leg ", stance[a], " appears twice");
  }
  const double ell = std::isnan(o.length_unit) ? machine.length_unit : o.length_unit;
  require(std::isfinite(ell) && ell > 0, arg_context(where, "length_unit"), "must be finite and positive, got ", ell);

  const Eigen::Index nr = reach.size(), nd = depth.size();
  const std::size_t G = o.gains.size();
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  using Matrix6 = walker::detail::lazy_t<Eigen::Matrix<double, 6, 6>, Lazy>;
  walker::detail::lazy_t<StabilityMap, Lazy> m;
  m.reach = reach;
  m.depth = depth;
  m.gains = o.gains;
  m.length_unit = ell;
  m.l2 = machine.legs.front().l2;
  m.workspace = Eigen::MatrixXi::Zero(nd, nr);
  m.d_axis = m.d_out = m.d_in = Eigen::MatrixXd::Constant(nd, nr, nan);
  for (auto* v : {&m.stability_degree, &m.fast_degree, &m.slow_degree, &m.fast_rho, &m.fast_rho_scalar, &m.slow_rho,
                  &m.slow_rho_scalar, &m.fast_exact, &m.slow_exact, &m.Ps_min_eig})
    v->assign(G, Eigen::MatrixXd::Constant(nd, nr, nan));

  const std::size_t total = static_cast<std::size_t>(nr * nd);
  std::atomic<std::size_t> failed{0};
  auto point = [&](std::size_t idx) {
    const Eigen::Index i = static_cast<Eigen::Index>(idx) / nr, j = static_cast<Eigen::Index>(idx) % nr;
    std::optional<BuiltModel> built;
    try {
      built.emplace(build_model(machine, reach[j], depth[i], stance));
    } catch (const InvalidArgument&) {
      return;  // outside the workspace or singular: masked
    } catch (const NumericalError&) {
      return;
    }
    const BuiltModel& b = *built;
    m.workspace(i, j) = 1;
    m.d_axis(i, j) = b.d_axis / m.l2;
    m.d_out(i, j) = b.d_out / m.l2;
    m.d_in(i, j) = b.d_in / m.l2;
    for (std::size_t g = 0; g < G; ++g) {
      const double k = o.gains[g];
      try {
        m.stability_degree[g](i, j) = characteristic_roots(b.model, k).stability_degree;
        const MetelitsynMargins fm = fast_metelitsyn(b.model, k);
        m.fast_degree[g](i, j) = -detail::max_real_finite(fm.roots);
        m.fast_rho[g](i, j) = fm.rho;
        m.fast_rho_scalar[g](i, j) = fm.rho_scalar;
        m.fast_exact[g](i, j) = fm.exact_condition ? 1.0 : 0.0;
        const SlowReduced s = slow_reduced(b.model, k);
        m.slow_degree[g](i, j) = -detail::max_real_finite(s.roots);
        const MetelitsynMargins sm = slow_metelitsyn(b.model, k, ell);
        m.slow_rho[g](i, j) = sm.rho;
        m.slow_rho_scalar[g](i, j) = sm.rho_scalar;
        m.slow_exact[g](i, j) = sm.exact_condition ? 1.0 : 0.0;
        // λmin of S P_s S with S = diag(E3, E3/ℓ): the definiteness indicator in the units of (2.12)
        walker::detail::lazy_t<Eigen::Matrix<double, 6, 1>, Lazy> sd;
        sd << 1, 1, 1, 1 / ell, 1 / ell, 1 / ell;
        const Matrix6 Ps = sd.asDiagonal() * s.Ps * sd.asDiagonal();
        m.Ps_min_eig[g](i, j) = Eigen::SelfAdjointEigenSolver<Matrix6>(Ps, Eigen::EigenvaluesOnly)
                                    .eigenvalues()
                                    .minCoeff();
      } catch (const NumericalError&) {
        failed.fetch_add(1);
      }
    }
  };
  // the one pool (walker/detail/parallel_for.hpp): one point per chunk; with a progress
  // callback the calling thread reports (a callback that throws, e.g. a KeyboardInterrupt from
  // Python, stops the pool and is rethrown after the join)
  walker::detail::ParallelOptions po;
  po.threads = walker::detail::resolve_threads(o.threads, total, where);
  po.chunk = 1;
  po.progress = o.progress;
  walker::detail::parallel_for(total, po, [&point](unsigned, std::size_t b, std::size_t e) {
    for (std::size_t idx = b; idx < e; ++idx) point(idx);
  });
  m.failed_points = failed.load();
  return m;
}

// ---- compiled instances (walker/instance.hpp) -----------------------------------------------

WALKER_INSTANCE(hexapod_stability_map, double detail::max_real_finite<>(const Eigen::VectorXcd&))
WALKER_INSTANCE(hexapod_stability_map,
                StabilityMap stability_map<>(const PhysicalHexapod&,
                                             const Eigen::Ref<const Eigen::VectorXd>&,
                                             const Eigen::Ref<const Eigen::VectorXd>&,
                                             const StabilityMapOptions&))

}  // namespace walker::hexapod
