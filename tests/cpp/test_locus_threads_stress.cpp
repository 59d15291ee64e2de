// Thread stress of the std::thread pools (locus detail::parallel_for, the stability_map pool):
// several caller threads at once, each sweep on its own inner pool, against the serial
// (threads = 1) results bit for bit (invariant: results do not depend on the threads); a
// failing point inside a pool rethrows the serial call's error (the lowest failing index);
// a QepCallback called concurrently from the workers; a progress callback that throws stops a
// stability_map pool. Written to be run under ThreadSanitizer (scripts/tsan.sh, tag [threads]):
// the MSU tripod (15 x 15 QEP, real roots through 0 near k = -1.5, so that the crossing
// refinements run in the pool too) keeps it fast there.
// Unity group "locus" (with test_locus.cpp): every helper lives in namespace locus_stress.
#include "catch.hpp"

#include <walker/hexapod/physical_model.hpp>
#include <walker/hexapod/stability_map.hpp>
#include <walker/locus/adaptive.hpp>
#include <walker/locus/batch.hpp>
#include <walker/locus/crossings.hpp>
#include <walker/locus/gain_family.hpp>
#include <walker/locus/qep_callback.hpp>
#include <walker/locus/root_locus.hpp>

#include <Eigen/Core>

#include <cmath>
#include <complex>
#include <cstring>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

namespace locus_stress {

using walker::locus::AffineQep;
using walker::locus::Crossing;
using walker::locus::LocusOptions;
using walker::locus::RootLocus;

/// Same bits (NaN payloads and signed zeros included), same shape.
template <class A, class B>
bool same_bits(const A& a, const B& b) {
  using S = typename A::Scalar;
  static_assert(std::is_same<S, typename B::Scalar>::value, "same scalar");
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.derived().data(), b.derived().data(),
                     sizeof(S) * static_cast<std::size_t>(a.size())) == 0;
}

bool same_locus(const RootLocus& a, const RootLocus& b) {
  return same_bits(a.p, b.p) && same_bits(a.roots, b.roots) && same_bits(a.slope, b.slope) &&
         same_bits(a.predictor_error, b.predictor_error) &&
         same_bits(a.max_predictor_error, b.max_predictor_error) &&
         a.forced_steps == b.forced_steps && a.rejected_steps == b.rejected_steps;
}

bool same_bits_scalar(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

bool same_crossings(const std::vector<Crossing>& a, const std::vector<Crossing>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits_scalar(a[i].p, b[i].p) || !same_bits_scalar(a[i].omega, b[i].omega) ||
        a[i].branch != b[i].branch || a[i].direction != b[i].direction || a[i].z != b[i].z ||
        !same_bits_scalar(a[i].dre_dp, b[i].dre_dp) || a[i].multiplicity != b[i].multiplicity ||
        a[i].iterations != b[i].iterations)
      return false;
  return true;
}

/// The family as a QepCallback (exact derivatives M1, D1, K1): called concurrently by the pool.
walker::locus::QepCallback as_callback(const AffineQep& q) {
  walker::locus::QepCallback f;
  f.n = q.M0.rows();
  f.at = [q](double p, walker::locus::QepPoint& pt) {
    pt.M = q.M0 + p * q.M1;
    pt.D = q.D0 + p * q.D1;
    pt.K = q.K0 + p * q.K1;
    pt.dM = q.M1;
    pt.dD = q.D1;
    pt.dK = q.K1;
  };
  return f;
}

/// Everything one caller computes with `inner` pool threads.
struct Sweeps {
  RootLocus grid, grid_vectors, adaptive, callback_grid;
  std::vector<Crossing> crossings;
  std::vector<walker::locus::StableInterval> intervals;
  std::vector<RootLocus> batch;
};

Sweeps sweep_all(const AffineQep& q, const std::vector<AffineQep>& qs, unsigned inner) {
  LocusOptions o;
  o.threads = inner;
  LocusOptions ov = o;
  ov.vectors = true;
  const Eigen::VectorXd ps = walker::locus::uniform_grid(-5, 60, 66);
  Sweeps s;
  s.grid = walker::locus::root_locus(q, ps, o);
  s.grid_vectors = walker::locus::root_locus(q, ps, ov);
  s.adaptive = walker::locus::root_locus_adaptive(q, -5, 5, 5e-2, o);
  s.callback_grid = walker::locus::root_locus(as_callback(q), ps, o);
  LocusOptions oc = o;
  oc.sweep_tol = 5e-2;
  s.crossings = walker::locus::imaginary_axis_crossings(q, -2.5, 0.5, oc);
  s.intervals = walker::locus::stable_intervals(q, -2.5, 0.5, oc);
  s.batch = walker::locus::root_locus_batch(qs, walker::locus::uniform_grid(-5, 5, 21), o);
  return s;
}

/// The gain family of the MSU tripod (legs 0, 3, 4) at one stance.
AffineQep msu_tripod_family(double reach, double depth) {
  return walker::locus::gain_family(
      walker::hexapod::build_model(walker::hexapod::msu_hexapod(), reach, depth, {0, 3, 4}).model);
}

bool same_sweeps(const Sweeps& a, const Sweeps& b) {
  if (!same_locus(a.grid, b.grid) || !same_locus(a.grid_vectors, b.grid_vectors) ||
      !same_locus(a.adaptive, b.adaptive) || !same_locus(a.callback_grid, b.callback_grid) ||
      !same_crossings(a.crossings, b.crossings) || a.intervals.size() != b.intervals.size() ||
      a.batch.size() != b.batch.size())
    return false;
  for (std::size_t i = 0; i < a.intervals.size(); ++i)
    if (!same_bits_scalar(a.intervals[i].lower, b.intervals[i].lower) ||
        !same_bits_scalar(a.intervals[i].upper, b.intervals[i].upper) ||
        a.intervals[i].lower_closed != b.intervals[i].lower_closed ||
        a.intervals[i].upper_closed != b.intervals[i].upper_closed)
      return false;
  for (std::size_t i = 0; i < a.batch.size(); ++i)
    if (!same_locus(a.batch[i], b.batch[i])) return false;
  return true;
}

/// Runs body(c) on `callers` std::threads started together; exceptions are rethrown.
template <class Body>
void on_threads(int callers, Body body) {
  std::vector<std::exception_ptr> errs(static_cast<std::size_t>(callers));
  std::vector<std::thread> pool;
  for (int c = 0; c < callers; ++c)
    pool.emplace_back([&, c] {
      try {
        body(c);
      } catch (...) {
        errs[static_cast<std::size_t>(c)] = std::current_exception();
      }
    });
  for (auto& t : pool) t.join();
  for (auto& e : errs)
    if (e) std::rethrow_exception(e);
}

walker::hexapod::StabilityMap small_stress_map(int threads, bool with_progress) {
  walker::hexapod::StabilityMapOptions o;
  o.gains = {40.0, 320.0};
  o.threads = threads;
  std::size_t calls = 0;
  if (with_progress) o.progress = [&calls](std::size_t, std::size_t) { ++calls; };
  const Eigen::VectorXd reach = Eigen::VectorXd::LinSpaced(5, 0.05, 0.3);
  const Eigen::VectorXd depth = Eigen::VectorXd::LinSpaced(4, 0.05, 0.25);
  walker::hexapod::StabilityMap m = walker::hexapod::stability_map(walker::hexapod::msu_hexapod(), reach, depth, o);
  if (with_progress && calls == 0) throw std::runtime_error("progress was never called");
  return m;
}

bool same_map(const walker::hexapod::StabilityMap& a, const walker::hexapod::StabilityMap& b) {
  if (!(a.workspace == b.workspace) || !same_bits(a.d_axis, b.d_axis) || !same_bits(a.d_out, b.d_out) ||
      !same_bits(a.d_in, b.d_in) || a.failed_points != b.failed_points || a.gains != b.gains)
    return false;
  using V = std::vector<Eigen::MatrixXd> walker::hexapod::StabilityMap::*;
  for (V f : {&walker::hexapod::StabilityMap::stability_degree, &walker::hexapod::StabilityMap::fast_degree,
              &walker::hexapod::StabilityMap::slow_degree, &walker::hexapod::StabilityMap::fast_rho,
              &walker::hexapod::StabilityMap::fast_rho_scalar, &walker::hexapod::StabilityMap::slow_rho,
              &walker::hexapod::StabilityMap::slow_rho_scalar, &walker::hexapod::StabilityMap::fast_exact,
              &walker::hexapod::StabilityMap::slow_exact, &walker::hexapod::StabilityMap::Ps_min_eig}) {
    if ((a.*f).size() != (b.*f).size()) return false;
    for (std::size_t g = 0; g < (a.*f).size(); ++g)
      if (!same_bits((a.*f)[g], (b.*f)[g])) return false;
  }
  return true;
}

}  // namespace locus_stress

TEST_CASE("locus threads stress: 4 caller threads, each sweeping on its own 2- or 3-thread "
          "pool, give the serial sweeps bit for bit (grid, vectors, adaptive, callback, "
          "crossings, intervals, batch: invariant)",
          "[locus][threads]") {
  using namespace locus_stress;
  const AffineQep q = msu_tripod_family(0.2, 0.15);
  const std::vector<AffineQep> qs{msu_tripod_family(0.18, 0.15), msu_tripod_family(0.2, 0.13),
                                  msu_tripod_family(0.16, 0.14)};
  const Sweeps serial = sweep_all(q, qs, 1);
  REQUIRE(serial.grid.roots.cols() == 30);
  REQUIRE(serial.crossings.size() >= 2);  // the refinements ran in the pool
  REQUIRE_FALSE(serial.intervals.empty());
  std::vector<Sweeps> got(4);
  on_threads(4, [&](int c) { got[static_cast<std::size_t>(c)] = sweep_all(q, qs, c % 2 == 0 ? 2u : 3u); });
  for (std::size_t c = 0; c < got.size(); ++c) {
    CAPTURE(c);
    CHECK(same_sweeps(got[c], serial));
  }
}

TEST_CASE("locus threads stress: a point that fails inside the pool rethrows the serial call's "
          "error (lowest failing index), also from concurrent callers (invariant)",
          "[locus][threads]") {
  using namespace locus_stress;
  const AffineQep q = msu_tripod_family(0.2, 0.15);
  walker::locus::QepCallback bad = as_callback(q);
  const auto good_at = bad.at;
  // non-finite K for p > 7.35: the grid points from index 74 of the 0.1-spaced [0, 10] fail
  bad.at = [good_at](double p, walker::locus::QepPoint& pt) {
    good_at(p, pt);
    if (p > 7.35) pt.K(0, 0) = std::numeric_limits<double>::quiet_NaN();
  };
  const Eigen::VectorXd ps = walker::locus::uniform_grid(0, 10, 101);
  auto message = [&](unsigned threads) {
    LocusOptions o;
    o.threads = threads;
    try {
      (void)walker::locus::root_locus(bad, ps, o);
    } catch (const walker::InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string serial = message(1);
  INFO(serial);
  REQUIRE(serial.find("QepCallback at p = ") != std::string::npos);
  REQUIRE(serial.find("'K' has a non-finite entry") != std::string::npos);
  std::vector<std::string> got(4);
  on_threads(4, [&](int c) { got[static_cast<std::size_t>(c)] = message(c % 2 == 0 ? 2u : 3u); });
  for (const auto& s : got) CHECK(s == serial);
}

TEST_CASE("stability_map threads stress: 3 concurrent maps on 2-thread pools (one reporting "
          "progress) give the serial map bit for bit (invariant)",
          "[hexapod][map][threads]") {
  using namespace locus_stress;
  const walker::hexapod::StabilityMap serial = small_stress_map(1, false);
  REQUIRE(serial.workspace.sum() > 5);
  std::vector<walker::hexapod::StabilityMap> got(3);
  on_threads(3, [&](int c) { got[static_cast<std::size_t>(c)] = small_stress_map(2, c == 0); });
  for (std::size_t c = 0; c < got.size(); ++c) {
    CAPTURE(c);
    CHECK(same_map(got[c], serial));
  }
}

TEST_CASE("stability_map threads stress: a progress callback that throws stops the 2-thread pool "
          "and its exception is rethrown, from 3 concurrent callers",
          "[hexapod][map][threads]") {
  std::vector<std::string> got(3);
  locus_stress::on_threads(3, [&](int c) {
    walker::hexapod::StabilityMapOptions o;
    o.gains = {40.0};
    o.threads = 2;
    // the first call comes from the calling thread while the pool works (or, on a fast
    // machine, after the join): either way its exception must come out of stability_map
    o.progress = [c](std::size_t, std::size_t) { throw std::runtime_error("cancelled by caller " + std::to_string(c)); };
    try {
      (void)walker::hexapod::stability_map(walker::hexapod::msu_hexapod(), Eigen::VectorXd::LinSpaced(6, 0.05, 0.3),
                                           Eigen::VectorXd::LinSpaced(5, 0.05, 0.25), o);
      got[static_cast<std::size_t>(c)] = "no error";
    } catch (const std::runtime_error& e) {
      got[static_cast<std::size_t>(c)] = e.what();
    }
  });
  for (int c = 0; c < 3; ++c) CHECK(got[static_cast<std::size_t>(c)] == "cancelled by caller " + std::to_string(c));
}
