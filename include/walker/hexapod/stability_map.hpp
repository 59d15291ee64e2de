// walker/hexapod/stability_map.hpp — stability maps of the physical hexapod over leg
// configurations (hexapod.md §6.5, §12): on a grid of foot positions (reach ρ × depth h in the
// leg plane, §6.2) for a stance set and a list of force-feedback gains k, per point: the exact
// stability degree of the full system (1.6), the stability degrees of the reduced fast (2.4)
// and slow (2.10) problems, the Metelitsyn margins (2.7) and (2.12) in matrix and scalar form,
// the definiteness indicator λmin sym(A_q + k A_F) (§4.2 caveat), and the distances to the
// singular sets in units of l2; points outside the workspace (or at a singular stance) are
// masked. The grid is split over threads; every point is independent and deterministic, so a
// threaded map equals the single-threaded one bit for bit.
//
// Only the outputs asked for are computed (StabilityMapOptions::outputs; the result's
// `outputs` says which): the full system's stability degree alone is one eigenvalues-only QEP
// per gain, with no reduced problem and no eigenvector. What does not depend on k is done
// once per grid point: the stance (inverse kinematics, the model's matrices, in a
// StanceWorkspace: no allocation per point) and the factorisation of M_s and D_s (the QEP is
// solved with K = K0 + k K1 on stored M_s, D_s). Each worker thread owns its workspaces.
// The values are those of characteristic_roots(), fast_metelitsyn(), slow_reduced() and
// slow_metelitsyn() on build_model() (the same kernels; the tests compare them).
#pragma once

#include <walker/detail/parallel_for.hpp>
#include <walker/error.hpp>
#include <walker/hexapod/fast_slow.hpp>
#include <walker/hexapod/metelitsyn.hpp>
#include <walker/hexapod/physical_model.hpp>
#include <walker/hexapod/stability_workspace.hpp>
#include <walker/instance.hpp>
#include <walker/linalg/quadratic_eigen.hpp>
#include <walker/linalg/symmetric.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <vector>

namespace walker::hexapod {

/// Which outputs a stability map computes (StabilityMapOptions::outputs); each is computed for
/// every gain, the others stay empty. The workspace mask and the distances are always computed.
struct MapOutputs {
  bool stability_degree = true;  ///< δ of the full system (1.6): its 6N + 12 roots, eigenvalues only
  bool fast_degree = true;       ///< −max Re w of the fast problem (2.4)
  bool fast_rho = true;          ///< fast_rho and fast_rho_scalar: the bounds of (2.7)
  bool fast_exact = true;        ///< the exact per-eigenvector test of (2.7) (the fast QEP with vectors)
  bool slow_degree = true;       ///< −max Re z of the slow problem (2.10)
  bool slow_rho = true;          ///< slow_rho and slow_rho_scalar: the bounds of (2.12)
  bool slow_exact = true;        ///< the exact per-eigenvector test of (2.12)
  bool Ps_min_eig = true;        ///< λmin sym(A_q + k A_F) (§4.2)

  /// Nothing but the mask and the distances (set the wanted fields true).
  static MapOutputs none() {
    MapOutputs o;
    o.stability_degree = o.fast_degree = o.fast_rho = o.fast_exact = false;
    o.slow_degree = o.slow_rho = o.slow_exact = o.Ps_min_eig = false;
    return o;
  }
  bool fast() const { return fast_degree || fast_rho || fast_exact; }
  bool slow_bounds() const { return slow_rho || slow_exact; }
};

struct StabilityMapOptions {
  std::vector<double> gains{40.0};
  std::vector<int> stance_legs;  ///< empty: every leg of the machine
  int threads = 0;               ///< 0: std::thread::hardware_concurrency()
  double length_unit = std::numeric_limits<double>::quiet_NaN();  ///< ℓ of (2.12); NaN: the machine's
  MapOutputs outputs;            ///< what to compute (default: everything)
  /// Called from the calling thread about every 50 ms and at the end with (points done, total).
  std::function<void(std::size_t, std::size_t)> progress;
};

/// Per gain (index g) matrices with rows = depth, columns = reach; NaN where masked. An output
/// that was not asked for (`outputs`) is an empty vector (no matrix per gain).
struct StabilityMap {
  Eigen::VectorXd reach, depth;        ///< grid axes [m]
  std::vector<double> gains;
  double length_unit = 0;              ///< ℓ used by (2.12)
  double l2 = 0;                       ///< the unit of the distances
  MapOutputs outputs;                  ///< what was computed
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

/// One worker's workspaces for a stability map: the stance, the full QEP (M_s, D_s stored across
/// the gains of a point), the reduced problems and their Metelitsyn workspaces, sized once.
template <class Lazy = void>
class BasicMapWorker {
  using Matrix6 = walker::detail::lazy_t<Eigen::Matrix<double, 6, 6>, Lazy>;
  using Mat = walker::detail::lazy_t<Eigen::MatrixXd, Lazy>;

 public:
  BasicMapWorker(const PhysicalHexapod& machine, const std::vector<int>& stance,
                 const MapOutputs& out);

  /// The stance (reach, depth): build_model()'s errors (InvalidArgument, NumericalError).
  const BasicSmallMotionMatrices<Lazy>& stance(double reach, double depth) {
    return stance_.update(reach, depth);
  }
  const BasicStanceWorkspace<Lazy>& stance_workspace() const { return stance_; }

  /// The outputs asked for at gain k into `m` at (i, j); NumericalError from the solvers.
  void evaluate(const BasicSmallMotionMatrices<Lazy>& s, double k, double ell, std::size_t g,
                Eigen::Index i, Eigen::Index j, StabilityMap& m);

 private:
  MapOutputs out_;
  BasicStanceWorkspace<Lazy> stance_;
  linalg::BasicQuadraticEigenSolver<Lazy> full_, fast_q_, slow_q_;
  BasicMetelitsynWorkspace<Lazy> fast_m_, slow_m_;
  Eigen::LLT<Matrix6> aq_llt_;
  FastReducedWork fw_;
  Matrix6 P_;
  Mat G6_, B6_, P6_;
};
using MapWorker = BasicMapWorker<>;

template <class Lazy>
BasicMapWorker<Lazy>::BasicMapWorker(const PhysicalHexapod& machine, const std::vector<int>& stance,
                                     const MapOutputs& out)
    : out_(out),
      stance_(machine, stance),
      full_(6 + 3 * static_cast<Eigen::Index>(stance.size())),
      fast_q_(3 * static_cast<Eigen::Index>(stance.size())),
      slow_q_(6),
      fast_m_(3 * static_cast<Eigen::Index>(stance.size()), out.fast_exact),
      slow_m_(6, out.slow_exact),
      fw_(static_cast<Eigen::Index>(stance.size())) {
  G6_.setZero(6, 6);
  B6_.setZero(6, 6);
  P6_.setZero(6, 6);
}

template <class Lazy>
void BasicMapWorker<Lazy>::evaluate(const BasicSmallMotionMatrices<Lazy>& s, double k, double ell,
                                    std::size_t g, Eigen::Index i, Eigen::Index j, StabilityMap& m) {
  constexpr const char* where = "stability_map";
  if (out_.stability_degree)  // (1.6): K = K0 + k K1 on the stored M_s, D_s; eigenvalues only
    m.stability_degree[g](i, j) =
        -max_real_finite(full_.compute_affine(s.M(), s.D(), s.K0(), s.K1(), k).values);
  if (out_.fast()) {  // (2.4)–(2.5), fast_metelitsyn()'s computation
    detail::fast_reduced_into(s, k, aq_llt_, fw_, where);
    require<NumericalError>(fw_.Ncal.allFinite(), where, ": the fast stiffness (2.5) overflows at k = ", k);
    if (out_.fast_rho || out_.fast_exact) {
      const MetelitsynBounds b = fast_m_.evaluate(fw_.Lambda, fw_.Mcal, fw_.Ncal);  // (2.7)
      if (out_.fast_rho) {
        m.fast_rho[g](i, j) = b.rho;
        m.fast_rho_scalar[g](i, j) = b.rho_scalar;
      }
      if (out_.fast_exact) m.fast_exact[g](i, j) = b.exact_condition ? 1.0 : 0.0;
    }
    if (out_.fast_degree)  // the roots of the exact test's QEP when it ran, else eigenvalues only
      m.fast_degree[g](i, j) = -max_real_finite(
          out_.fast_exact ? fast_m_.roots() : fast_q_.compute(fw_.Lambda, fw_.Mcal, fw_.Ncal).values);
  }
  if (out_.slow_degree || out_.Ps_min_eig) {
    P_ = s.A_q() + k * s.A_F();  // (2.10)
    require<NumericalError>(P_.allFinite(), where, ": P = A_q + k A_F (2.10) overflows at k = ", k);
    if (out_.slow_degree) m.slow_degree[g](i, j) = -max_real_finite(slow_q_.compute(P_, s.B_q(), s.G_q()).values);
    if (out_.Ps_min_eig) {
      // λmin of S P_s S with S = diag(E3, E3/ℓ): the definiteness indicator in the units of (2.12)
      walker::detail::lazy_t<Eigen::Matrix<double, 6, 1>, Lazy> sd;
      sd << 1, 1, 1, 1 / ell, 1 / ell, 1 / ell;
      const Matrix6 Ps = linalg::sym(P_);
      const Matrix6 SPS = sd.asDiagonal() * Ps * sd.asDiagonal();
      m.Ps_min_eig[g](i, j) =
          Eigen::SelfAdjointEigenSolver<Matrix6>(SPS, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
    }
  }
  if (out_.slow_bounds()) {  // (2.11)–(2.12), slow_metelitsyn()'s computation
    detail::slow_scaled_into(s, k, ell, G6_, B6_, P6_);
    const MetelitsynBounds b = slow_m_.evaluate(G6_, B6_, P6_);
    if (out_.slow_rho) {
      m.slow_rho[g](i, j) = b.rho;
      m.slow_rho_scalar[g](i, j) = b.rho_scalar;
    }
    if (out_.slow_exact) m.slow_exact[g](i, j) = b.exact_condition ? 1.0 : 0.0;
  }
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
  const MapOutputs& want = o.outputs;
  walker::detail::lazy_t<StabilityMap, Lazy> m;
  m.reach = reach;
  m.depth = depth;
  m.gains = o.gains;
  m.length_unit = ell;
  m.l2 = machine.legs.front().l2;
  m.outputs = want;
  m.workspace = Eigen::MatrixXi::Zero(nd, nr);
  m.d_axis = m.d_out = m.d_in = Eigen::MatrixXd::Constant(nd, nr, nan);
  const std::pair<std::vector<Eigen::MatrixXd>*, bool> arrays[] = {
      {&m.stability_degree, want.stability_degree}, {&m.fast_degree, want.fast_degree},
      {&m.slow_degree, want.slow_degree},           {&m.fast_rho, want.fast_rho},
      {&m.fast_rho_scalar, want.fast_rho},          {&m.slow_rho, want.slow_rho},
      {&m.slow_rho_scalar, want.slow_rho},          {&m.fast_exact, want.fast_exact},
      {&m.slow_exact, want.slow_exact},             {&m.Ps_min_eig, want.Ps_min_eig}};
  for (const auto& [v, on] : arrays)
    if (on) v->assign(G, Eigen::MatrixXd::Constant(nd, nr, nan));

  const std::size_t total = static_cast<std::size_t>(nr * nd);
  walker::detail::ParallelOptions po;
  po.threads = walker::detail::resolve_threads(o.threads, total, where);
  po.chunk = 1;
  po.progress = o.progress;
  // one worker's workspaces per thread (allocated here, before the sweep)
  std::vector<detail::BasicMapWorker<Lazy>> workers;
  workers.reserve(po.threads);
  for (unsigned w = 0; w < po.threads; ++w) workers.emplace_back(machine, stance, want);
  std::atomic<std::size_t> failed{0};
  auto point = [&](detail::BasicMapWorker<Lazy>& wk, std::size_t idx) {
    const Eigen::Index i = static_cast<Eigen::Index>(idx) / nr, j = static_cast<Eigen::Index>(idx) % nr;
    const BasicSmallMotionMatrices<Lazy>* s = nullptr;
    try {
      s = &wk.stance(reach[j], depth[i]);  // once per point: nothing below depends on the stance
    } catch (const InvalidArgument&) {
      return;  // outside the workspace or singular: masked
    } catch (const NumericalError&) {
      return;
    }
    const BasicStanceWorkspace<Lazy>& st = wk.stance_workspace();
    m.workspace(i, j) = 1;
    m.d_axis(i, j) = st.d_axis() / m.l2;
    m.d_out(i, j) = st.d_out() / m.l2;
    m.d_in(i, j) = st.d_in() / m.l2;
    for (std::size_t g = 0; g < G; ++g) {
      try {
        wk.evaluate(*s, o.gains[g], ell, g, i, j, m);
      } catch (const NumericalError&) {
        failed.fetch_add(1);
      }
    }
  };
  // the one pool (walker/detail/parallel_for.hpp): one point per chunk; with a progress
  // callback the calling thread reports (a callback that throws, e.g. a KeyboardInterrupt from
  // Python, stops the pool and is rethrown after the join)
  walker::detail::parallel_for(total, po, [&](unsigned w, std::size_t b, std::size_t e) {
    for (std::size_t idx = b; idx < e; ++idx) point(workers[w], idx);
  });
  m.failed_points = failed.load();
  return m;
}

// ---- compiled instances (walker/instance.hpp) -----------------------------------------------

WALKER_INSTANCE(hexapod_stability_map, double detail::max_real_finite<>(const Eigen::VectorXcd&))
WALKER_INSTANCE(hexapod_stability_map, class detail::BasicMapWorker<void>)
WALKER_INSTANCE(hexapod_stability_map,
                StabilityMap stability_map<>(const PhysicalHexapod&,
                                             const Eigen::Ref<const Eigen::VectorXd>&,
                                             const Eigen::Ref<const Eigen::VectorXd>&,
                                             const StabilityMapOptions&))

}  // namespace walker::hexapod
