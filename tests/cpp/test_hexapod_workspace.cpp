// Tests of walker/hexapod/stability_workspace.hpp: the preallocated evaluation of the stability
// degree (hexapod.md §3) and the Metelitsyn margins (2.7), (2.12) equals the allocating
// library path (build_model, SmallMotionModel::matrices, stability_degree, fast_metelitsyn,
// slow_metelitsyn; the bounds and the exact per-eigenvector verdict) over random stances, gains
// and models; the bounds on a 2x2 closed form;
// update() and evaluate() do not allocate (counting malloc: sees operator new and Eigen's
// aligned_malloc alike); errors are the library's.
//
// Eigen's own check (EIGEN_RUNTIME_NO_MALLOC) is not used here: it must be defined before Eigen
// is first included, and this file compiles inside the hexapod_b unity TU (and the rest of
// walker_tests without it — defining it in one TU only would be an ODR violation). The
// counting malloc of alloc_counter.hpp covers the same allocations; examples/controller uses
// both.
#include "alloc_counter.hpp"
#include "catch.hpp"
#include "hexapod_model_util.hpp"

#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/metelitsyn.hpp>
#include <walker/hexapod/physical_model.hpp>
#include <walker/hexapod/stability_workspace.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace walker::hexapod;

namespace {

constexpr double kWsTol = 1e-10;

/// |x − ref| / max(1, |ref|), 0 for equal values (infinities included).
double ws_err(double x, double ref) {
  if (x == ref) return 0;
  return std::abs(x - ref) / std::max(1.0, std::abs(ref));
}

/// Every field of the bounds against the allocating metelitsyn() result.
void ws_check_bounds(const MetelitsynBounds& w, const MetelitsynMargins& r) {
  CHECK(ws_err(w.b0, r.b0) <= kWsTol);
  CHECK(ws_err(w.e0_sq, r.e0_sq) <= kWsTol);
  CHECK(ws_err(w.mu, r.mu) <= kWsTol);
  CHECK(ws_err(w.rho, r.rho) <= kWsTol);
  CHECK(ws_err(w.mu_scalar, r.mu_scalar) <= kWsTol);
  CHECK(ws_err(w.rho_scalar, r.rho_scalar) <= kWsTol);
  CHECK(w.matrix_condition == r.matrix_condition);
  CHECK(w.scalar_condition == r.scalar_condition);
  REQUIRE(w.exact_tested);
  CHECK(w.exact_condition == r.exact_condition);
  CHECK(ws_err(w.exact_margin_min, r.exact_margin.minCoeff()) <= kWsTol);
}

/// The report against stability_degree / fast_metelitsyn / slow_metelitsyn of the model.
void ws_check_report(const StabilityReport& r, const SmallMotionModel& model, double k, double ell) {
  CHECK(r.k == k);
  CHECK(r.ell == ell);
  CHECK(ws_err(r.stability_degree, stability_degree(model, k)) <= kWsTol);
  CHECK(r.stable == is_stable(model, k));
  ws_check_bounds(r.fast, fast_metelitsyn(model, k));
  ws_check_bounds(r.slow, slow_metelitsyn(model, k, ell));
}

/// The matrices against the model's symmetric form and aggregates (relative Frobenius).
void ws_check_matrices(const SmallMotionMatrices& m, const SmallMotionModel& model) {
  using walker_test::rel_diff;
  REQUIRE(m.num_legs() == model.num_legs());
  const AffineStiffness K = model.stiffness(Form::Symmetric);
  CHECK(rel_diff(m.M(), model.mass_matrix(Form::Symmetric)) <= 1e-14);
  CHECK(rel_diff(m.D(), model.damping_matrix(Form::Symmetric)) <= 1e-14);
  CHECK(rel_diff(m.K0(), K.K0) <= 1e-14);
  CHECK(rel_diff(m.K1(), K.K1) <= 1e-14);
  CHECK(rel_diff(m.A(), model.A()) <= 1e-14);
  CHECK(rel_diff(m.A_q(), model.A_q()) <= 1e-14);
  CHECK(rel_diff(m.A_F(), model.A_F()) <= 1e-14);
  CHECK(rel_diff(m.B_q(), model.B_q()) <= 1e-14);
  CHECK(rel_diff(m.G_q(), model.G_q()) <= 1e-14);
  CHECK(rel_diff(m.foot_inertia(), model.foot_inertia()) <= 1e-14);
  for (Eigen::Index j = 0; j < m.num_legs(); ++j) CHECK(rel_diff(m.L(j), model.L(j)) <= 1e-14);
}

/// A random stance (reach, depth) [m] of the MSU machine, possibly outside the workspace.
struct WsStance {
  double reach, depth;
};
WsStance ws_random_stance(std::mt19937& g) {
  std::uniform_real_distribution<double> R(0.02, 0.34), H(0.0, 0.27);
  return {R(g), H(g)};
}

/// Whether build_model accepts the stance.
bool ws_admissible(const PhysicalHexapod& h, const WsStance& s, const std::vector<int>& legs) {
  try {
    (void)build_model(h, s.reach, s.depth, legs);
    return true;
  } catch (const walker::Error&) {
    return false;
  }
}

}  // namespace

TEST_CASE("stability workspace: Metelitsyn bounds of 2x2 problems equal the closed form "
          "mu = b^2 p - e^2, rho = b^2 p / e^2 and metelitsyn()") {
  // 𝒜 = E, ℬ = b E, 𝒫 = p E + e J (J = [[0, 1], [-1, 0]]): 𝒫_s = p E, 𝒫_a = e J, σmax = |e|.
  MetelitsynWorkspace ws(2);
  for (double e : {0.5, 2.0, 7.0}) {
    const double b = 3, p = 1.5;
    Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2), B = b * A, P = p * A;
    P(0, 1) = e;
    P(1, 0) = -e;
    const MetelitsynBounds m = ws.evaluate(A, B, P);
    CHECK(m.b0 == Approx(b).epsilon(1e-14));
    CHECK(m.e0_sq == Approx(e * e).epsilon(1e-14));
    CHECK(m.mu == Approx(b * b * p - e * e).epsilon(1e-13));
    CHECK(m.mu_scalar == Approx(b * b * p - e * e).epsilon(1e-13));
    CHECK(m.rho == Approx(b * b * p / (e * e)).epsilon(1e-13));
    CHECK(m.rho_scalar == Approx(b * b * p / (e * e)).epsilon(1e-13));
    CHECK(m.matrix_condition == (b * b * p > e * e));
  }
  // the exact test against metelitsyn() on the same 2x2 data (and switched off)
  {
    Eigen::MatrixXd A(2, 2), B(2, 2), P(2, 2);
    A << 2, 0.3, 0.3, 1;
    B << 1, 0.1, 0.1, 0.5;
    P << 4, 2.5, -1.5, 3;
    const MetelitsynBounds m = ws.evaluate(A, B, P);
    const MetelitsynMargins r = metelitsyn(A, B, P);
    ws_check_bounds(m, r);
    MetelitsynWorkspace bounds_only(2, /*exact_test=*/false);
    const MetelitsynBounds mb = bounds_only.evaluate(A, B, P);
    CHECK_FALSE(mb.exact_tested);
    CHECK(std::isnan(mb.exact_margin_min));
    CHECK(mb.mu == m.mu);
    CHECK(mb.rho == m.rho);
  }
  // 𝒫_a = 0: ρ = ±inf with the sign of λmin(𝒫_s, 𝒜)
  const Eigen::MatrixXd E = Eigen::MatrixXd::Identity(2, 2);
  CHECK(ws.evaluate(E, E, E).rho == std::numeric_limits<double>::infinity());
  CHECK(ws.evaluate(E, E, -E).rho == -std::numeric_limits<double>::infinity());
}

TEST_CASE("stability workspace: SmallMotionMatrices::assign equals the model's symmetric form "
          "(library path, random models of 6 and 3 legs)") {
  std::mt19937 g(801);
  for (int legs : {6, 3}) {
    SmallMotionMatrices m(legs);
    for (int trial = 0; trial < 8; ++trial) {
      walker_test::RandomModelSpec spec;
      spec.legs = legs;
      const SmallMotionModel model = walker_test::random_model(g, spec);
      m.assign(model);
      ws_check_matrices(m, model);
    }
  }
}

TEST_CASE("stability workspace: StanceWorkspace::update equals build_model over random stances "
          "(library path, MSU variants, six legs and tripod)") {
  std::mt19937 g(802);
  MsuOptions down;
  down.knee = KneeBranch::Down;
  MsuOptions joint;
  joint.sensor = SensorModel::JointCompliance;
  joint.l0_elevation = 0.25;
  joint.axial_ratio = 4;
  int compared = 0, rejected = 0;
  for (const MsuOptions& o : {MsuOptions{}, down, joint}) {
    const PhysicalHexapod h = msu_hexapod(o);
    for (const std::vector<int>& legs : {all_legs(h), h.tripod}) {
      StanceWorkspace ws(h, legs);
      for (int trial = 0; trial < 12; ++trial) {
        const WsStance s = ws_random_stance(g);
        if (!ws_admissible(h, s, legs)) {  // the workspace throws what build_model throws
          ++rejected;
          std::string expected;
          try {
            (void)build_model(h, s.reach, s.depth, legs);
          } catch (const walker::Error& e) {
            expected = e.what();
          }
          REQUIRE_THROWS_WITH(ws.update(s.reach, s.depth), expected);
          continue;
        }
        ++compared;
        const BuiltModel b = build_model(h, s.reach, s.depth, legs);
        const SmallMotionMatrices& m = ws.update(s.reach, s.depth);
        ws_check_matrices(m, b.model);
        CHECK(ws.d_axis() == b.d_axis);
        CHECK(ws.d_out() == b.d_out);
        CHECK(ws.d_in() == b.d_in);
        for (std::size_t i = 0; i < h.legs.size(); ++i) {
          CHECK((ws.stances()[i].foot - b.stances[i].foot).norm() == 0);
          CHECK((ws.stances()[i].Jf_inv - b.stances[i].Jf_inv).norm() == 0);
        }
      }
    }
  }
  CHECK(compared >= 40);  // the random stances hit the workspace and its outside both
  CHECK(rejected >= 10);
}

TEST_CASE("stability workspace: evaluate equals stability_degree, fast_metelitsyn and "
          "slow_metelitsyn over random stances and gains (library path, 1e-10)") {
  std::mt19937 g(803);
  std::uniform_real_distribution<double> K(0.0, 400.0);
  const PhysicalHexapod h = msu_hexapod();
  for (const std::vector<int>& legs : {all_legs(h), h.tripod}) {
    StanceWorkspace stance(h, legs);
    StabilityWorkspace ws(static_cast<Eigen::Index>(legs.size()));
    int done = 0;
    while (done < 10) {
      const WsStance s = ws_random_stance(g);
      if (!ws_admissible(h, s, legs)) continue;
      const BuiltModel b = build_model(h, s.reach, s.depth, legs);
      for (double k : {K(g), K(g)}) {
        const StabilityReport r = ws.evaluate(stance.update(s.reach, s.depth), k, h.length_unit);
        ws_check_report(r, b.model, k, h.length_unit);
        // the full roots are the library's (same order)
        const Eigen::VectorXcd ref = characteristic_roots(b.model, k).qep.values;
        REQUIRE(ws.roots().size() == ref.size());
        CHECK((ws.roots() - ref).norm() <= kWsTol * ref.norm());
      }
      ++done;
    }
  }
  // generic random models through evaluate(model, k, ell), incl. stiff legs (λ = 30, (2.1))
  for (double stiff : {1.0, 30.0}) {
    for (int legs : {6, 3}) {
      StabilityWorkspace ws(legs);
      for (int trial = 0; trial < 4; ++trial) {
        walker_test::RandomModelSpec spec;
        spec.legs = legs;
        spec.stiff = stiff;
        const SmallMotionModel model = walker_test::random_model(g, spec);
        const double k = K(g), ell = 0.3 + 0.4 * std::uniform_real_distribution<double>(0, 1)(g);
        ws_check_report(ws.evaluate(model, k, ell), model, k, ell);
      }
    }
  }
}

TEST_CASE("stability workspace: update and evaluate perform no heap allocation once constructed "
          "(counting malloc)") {
  if (!walker_test::kCanCountAllocations) {
    WARN("allocation counting unavailable (sanitizer or non-glibc build): not checked");
    return;
  }
  const PhysicalHexapod h = msu_hexapod();
  StanceWorkspace six(h, all_legs(h)), tri(h, h.tripod);
  StabilityWorkspace ws6(6), ws3(3, /*exact_test=*/false);
  // the counter counts: the allocating path allocates
  CHECK(walker_test::count_allocations([&] {
          (void)stability_degree(build_model(h, 0.16, 0.15, all_legs(h)).model, 100.0);
        }) > 0);
  double acc = 0;
  const long allocs = walker_test::count_allocations([&] {
    for (int t = 0; t < 40; ++t) {  // a path through the workspace and a gain ramp
      const double reach = 0.16 + 0.03 * std::sin(0.3 * t), depth = 0.15 + 0.02 * std::cos(0.5 * t);
      const double k = 40.0 + 7.0 * t;
      const StabilityReport a = ws6.evaluate(six.update(reach, depth), k, h.length_unit);
      const StabilityReport b = ws3.evaluate(tri.update(reach, depth), k, h.length_unit);
      acc += a.stability_degree + a.fast.rho + a.slow.rho + b.stability_degree + b.fast.mu + b.slow.mu;
    }
  });
  CHECK(std::isfinite(acc));
  CHECK(allocs == 0);
  // evaluate(model) copies the model into preallocated storage: no allocation either
  const BuiltModel b = build_model(h, 0.17, 0.14, all_legs(h));
  CHECK(walker_test::count_allocations([&] { acc += ws6.evaluate(b.model, 200.0, 0.5).fast.rho; }) == 0);
}

TEST_CASE("stability workspace: bad arguments raise errors naming the argument, and a failed "
          "update leaves the workspace usable") {
  const PhysicalHexapod h = msu_hexapod();
  StanceWorkspace six(h, all_legs(h));
  StabilityWorkspace ws(6);
  const SmallMotionMatrices& m = six.update(0.16, 0.15);
  REQUIRE_THROWS_AS(ws.evaluate(m, std::nan(""), 0.5), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(ws.evaluate(m, std::nan(""), 0.5),
                      Catch::Contains("StabilityWorkspace::evaluate: argument 'k'"));
  REQUIRE_THROWS_WITH(ws.evaluate(m, 100.0, 0.0), Catch::Contains("argument 'ell'"));
  StabilityWorkspace ws3(3);
  REQUIRE_THROWS_AS(ws3.evaluate(m, 100.0, 0.5), walker::DimensionError);
  REQUIRE_THROWS_WITH(ws3.evaluate(m, 100.0, 0.5), Catch::Contains("argument 'matrices'"));
  SmallMotionMatrices three(3);
  REQUIRE_THROWS_AS(three.assign(build_model(h, 0.16, 0.15, all_legs(h)).model),
                    walker::DimensionError);
  REQUIRE_THROWS_WITH(StabilityWorkspace(2), Catch::Contains("StabilityWorkspace: argument 'num_legs'"));
  REQUIRE_THROWS_WITH(StanceWorkspace(h, {0, 1}), Catch::Contains("argument 'stance_legs'"));
  REQUIRE_THROWS_WITH(StanceWorkspace(h, {0, 1, 1}), Catch::Contains("listed twice"));
  REQUIRE_THROWS_WITH(StanceWorkspace(h, {0, 1, 7}), Catch::Contains("out of range"));
  REQUIRE_THROWS_WITH(MetelitsynWorkspace(0), Catch::Contains("argument 'n'"));
  MetelitsynWorkspace mw(2);
  REQUIRE_THROWS_AS(mw.evaluate(Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Identity(3, 3),
                                Eigen::MatrixXd::Identity(3, 3)),
                    walker::DimensionError);
  // unreachable stance: build_model's exception and message, then the workspace still works
  REQUIRE_THROWS_AS(six.update(0.5, 0.2), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(six.update(0.5, 0.2), Catch::Contains("unreachable"));
  REQUIRE_THROWS_WITH(six.update(std::nan(""), 0.2), Catch::Contains("must be finite"));
  const BuiltModel b = build_model(h, 0.18, 0.12, all_legs(h));
  ws_check_matrices(six.update(0.18, 0.12), b.model);
}
