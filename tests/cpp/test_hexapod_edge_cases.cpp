// Numerical edge cases of the QEP solver and the hexapod models with their stated behaviour
//: M singular or nearly singular (QZ path, infinite eigenvalues, the companion path
// refusing), repeated QEP eigenvalues with honest backward errors / condition numbers, the
// massless leg A_i = 0, physical stances at and near the singular sets; a gain exactly at (or
// computed at) an imaginary-axis crossing: hexapod::is_stable / stability_degree on the QEP,
// locus::stable_intervals (crossings excluded: open ends), and the isotropic model at the
// exactly representable crossing k = -1 - gamma/c where the pair (5.1) has a root at 0.
// (One file, in the hexapod_b unity group: a separate test_locus_* file would be a new TU.)
#include "hexapod_model_util.hpp"
#include "test_util.hpp"

#include "catch.hpp"

#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/fast_slow.hpp>
#include <walker/hexapod/isotropic_model.hpp>
#include <walker/hexapod/physical_model.hpp>
#include <walker/linalg/quadratic_eigen.hpp>
#include <walker/locus/crossings.hpp>
#include <walker/locus/gain_family.hpp>
#include <walker/poly/hurwitz.hpp>

#include <Eigen/Core>

#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <string>
#include <vector>

using walker::linalg::QepMethod;
using walker::linalg::QepOptions;
using walker::linalg::QepResult;
using walker::linalg::quadratic_eigen;

namespace {

using EdgeCd = std::complex<double>;
constexpr double kEdgeInf = std::numeric_limits<double>::infinity();

QepOptions edge_qep_with(QepMethod m, bool vectors = false) {
  QepOptions o;
  o.method = m;
  o.eigenvectors = vectors;
  o.left_eigenvectors = vectors;
  o.condition_numbers = vectors;
  return o;
}

bool edge_hex_contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// M = diag(1, m2), D = diag(3, 1), K = diag(2, 2): z^2 + 3z + 2 (roots -1, -2) and
// m2 z^2 + z + 2 (roots (-1 ± sqrt(1 - 8 m2)) / (2 m2): ~ -2 - 8 m2 and ~ -1/m2 + 2).
struct EdgeDiagQep {
  Eigen::MatrixXd M, D, K;
  explicit EdgeDiagQep(double m2) : M(2, 2), D(2, 2), K(2, 2) {
    M << 1, 0, 0, m2;
    D << 3, 0, 0, 1;
    K << 2, 0, 0, 2;
  }
};

}  // namespace

TEST_CASE("hexapod edge: QEP with singular M = diag(1, 0) (QZ, Auto): the three finite roots "
          "(closed form) and one infinite eigenvalue reported last as (inf, 0), never dropped") {
  const EdgeDiagQep q(0.0);
  for (QepMethod m : {QepMethod::Auto, QepMethod::QZ}) {
    const QepResult r = quadratic_eigen(q.M, q.D, q.K, edge_qep_with(m, true));
    REQUIRE(r.values.size() == 4);
    CHECK(r.method_used == QepMethod::QZ);
    CHECK(std::abs(r.values[0] - EdgeCd(-1, 0)) <= 1e-14);
    CHECK(std::abs(r.values[1] - EdgeCd(-2, 0)) <= 1e-14);
    CHECK(std::abs(r.values[2] - EdgeCd(-2, 0)) <= 1e-14);
    CHECK(r.values[3] == EdgeCd(kEdgeInf, 0));
    CHECK(std::isinf(r.condition[3]));
    CHECK(r.backward_error[3] <= 1e-15);  // ||M x|| / (||M|| ||x||): x = e2, M e2 = 0
  }
  // the companion path refuses (no silent switch)
  CHECK_THROWS_AS(quadratic_eigen(q.M, q.D, q.K, edge_qep_with(QepMethod::Companion)),
                  walker::NumericalError);
}

TEST_CASE("hexapod edge: QEP with nearly singular M = diag(1, m2): QZ reports the huge "
          "eigenvalue -1/m2 finite (m2 = 1e-12) or as inf (m2 = 1e-20, 1e-300), forced "
          "Companion refuses rcond <= eps (before the fix: roots 0, 0, -3 at m2 = 1e-300)") {
  for (double m2 : {1e-12, 1e-20, 1e-300}) {
    INFO("m2 = " << m2);
    const EdgeDiagQep q(m2);
    const QepResult r = quadratic_eigen(q.M, q.D, q.K);  // Auto
    CHECK(r.method_used == QepMethod::QZ);               // rcond = m2 < 1e-10
    REQUIRE(r.values.size() == 4);
    CHECK(std::abs(r.values[0] - EdgeCd(-1, 0)) <= 1e-13);
    CHECK(std::abs(r.values[1] - EdgeCd(-2, 0)) <= 1e-11);
    CHECK(std::abs(r.values[2] - EdgeCd(-2, 0)) <= 1e-11);
    const double big = (-1 - std::sqrt(1 - 8 * m2)) / (2 * m2);  // closed form, ~ -1/m2
    if (m2 == 1e-12)
      CHECK(std::abs(r.values[3].real() - big) <= 1e-8 * std::abs(big));
    else
      CHECK(r.values[3] == EdgeCd(kEdgeInf, 0));
    if (m2 < std::numeric_limits<double>::epsilon()) {
      try {
        (void)quadratic_eigen(q.M, q.D, q.K, edge_qep_with(QepMethod::Companion));
        FAIL("expected NumericalError");
      } catch (const walker::NumericalError& e) {
        INFO(e.what());
        CHECK(edge_hex_contains(e.what(), "numerically singular"));
        CHECK(edge_hex_contains(e.what(), "'M'"));
      }
    } else {  // m2 = 1e-12 > eps: the companion path runs and agrees (closed form)
      const QepResult c = quadratic_eigen(q.M, q.D, q.K, edge_qep_with(QepMethod::Companion));
      CHECK(c.method_used == QepMethod::Companion);
      CHECK(std::abs(c.values[0] - EdgeCd(-1, 0)) <= 1e-13);
      CHECK(std::abs(c.values[3].real() - big) <= 1e-8 * std::abs(big));
    }
  }
}

TEST_CASE("hexapod edge: repeated QEP eigenvalues: semisimple -1, -1, -2, -2 to 1e-14 with "
          "backward errors <= 4 eps, a defective double root (z + 1)^2 I is off by ~sqrt(eps), "
          "its backward error stays tiny and its condition number is large (honest)") {
  const int n = 3;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  // semisimple: z^2 + 3z + 2 on every coordinate -> -1 (x3), -2 (x3)
  for (QepMethod m : {QepMethod::Companion, QepMethod::QZ}) {
    const QepResult r = quadratic_eigen(I, 3 * I, 2 * I, edge_qep_with(m, true));
    REQUIRE(r.values.size() == 2 * n);
    for (int j = 0; j < n; ++j) {
      CHECK(std::abs(r.values[j] - EdgeCd(-1, 0)) <= 1e-14);
      CHECK(std::abs(r.values[n + j] - EdgeCd(-2, 0)) <= 1e-14);
    }
    CHECK(r.backward_error.maxCoeff() <= 4 * std::numeric_limits<double>::epsilon());
  }
  // defective: (z + 1)^2 on every coordinate (each scalar block a Jordan block of the
  // linearisation) -> -1 with multiplicity 2n, accurate only to ~sqrt(eps)
  for (QepMethod m : {QepMethod::Companion, QepMethod::QZ}) {
    const QepResult r = quadratic_eigen(I, 2 * I, I, edge_qep_with(m, true));
    REQUIRE(r.values.size() == 2 * n);
    double err = 0;
    for (int j = 0; j < 2 * n; ++j) {
      CHECK(std::isfinite(r.values[j].real()));
      err = std::max(err, std::abs(r.values[j] - EdgeCd(-1, 0)));
    }
    CHECK(err <= 1e-7);
    CHECK(r.backward_error.maxCoeff() <= 1e-14);
    // first-order perturbation theory: error <~ condition * backward error is false for a
    // defective root, but the reported condition number is large, flagging it
    for (int j = 0; j < 2 * n; ++j) CHECK(r.condition[j] >= 1e5);
  }
}

TEST_CASE("hexapod edge: massless legs A_i = 0 (allowed, A_i >= 0): M_s stays positive "
          "definite (A_i^0 > 0), the companion path is taken and agrees with QZ") {
  std::mt19937 g(9101);
  walker_test::RandomModelSpec spec;
  spec.a_star_scale = 0;
  walker_test::ModelData d = walker_test::random_model_data(g, spec);
  for (auto& leg : d.legs) leg.A.setZero();
  const walker::hexapod::SmallMotionModel model = d.build();
  for (double k : {0.0, 5.0, 80.0}) {
    INFO("k = " << k);
    const auto s = model.matrices(k, walker::hexapod::Form::Symmetric);
    const QepResult a = quadratic_eigen(s.M, s.D, s.K);
    const QepResult b = quadratic_eigen(s.M, s.D, s.K, edge_qep_with(QepMethod::QZ));
    CHECK(a.method_used == QepMethod::Companion);
    REQUIRE(a.values.size() == 2 * (6 + 3 * 6));
    CHECK(a.values.allFinite());
    CHECK(b.values.allFinite());
    CHECK(walker_test::match_max_relative_error(a.values,
                                                std::vector<EdgeCd>(b.values.data(),
                                                                    b.values.data() + b.values.size())) <= 1e-9);
    const auto cr = walker::hexapod::characteristic_roots(model, k);
    CHECK(cr.stable == (cr.stability_degree > 0));
  }
}

TEST_CASE("hexapod edge: physical stances near the singular sets: a distance d is rejected iff "
          "d < 1e-6 (l1 + l2) (default), d = 0 is 'singular stance', d < 0 'unreachable', "
          "messages name the leg, the stance and the distance") {
  using namespace walker::hexapod;
  const PhysicalHexapod h = msu_hexapod();
  const PhysicalLeg& leg = h.legs[1];
  const double l0 = leg.l0, l1 = leg.l1, l2 = leg.l2;
  const double tol = StanceOptions{}.min_distance * (l1 + l2);
  auto message = [&](double reach, double depth) -> std::string {
    try {
      (void)leg_stance(leg, reach, depth, KneeBranch::Up, {}, 1);
    } catch (const walker::InvalidArgument& e) {
      return e.what();
    }
    return "";
  };
  // d_out = l1 + l2 - (reach - l0) (l0 horizontal, depth 0): around the tolerance
  REQUIRE(leg.l0_elevation == 0.0);
  const LegStance ok = leg_stance(leg, l0 + l1 + l2 - 1.01 * tol, 0.0, KneeBranch::Up);
  CHECK(std::abs(ok.d_out - 1.01 * tol) <= 1e-15);
  CHECK(ok.Jf_inv.allFinite());
  std::string msg = message(l0 + l1 + l2 - 0.99 * tol, 0.0);
  INFO(msg);
  CHECK(edge_hex_contains(msg, "leg 1"));
  CHECK(edge_hex_contains(msg, "stance (reach = "));
  CHECK(edge_hex_contains(msg, "near-singular"));
  CHECK(edge_hex_contains(msg, "d_out = "));
  CHECK(edge_hex_contains(msg, "below the tolerance"));
  // 1e-9 from each singular set: rejected
  CHECK(edge_hex_contains(message(1e-9, 0.2), "d_axis = 1.0000000000000001e-09"));
  CHECK(edge_hex_contains(message(l0 + l1 + l2 - 1e-9, 0.0), "near-singular"));
  CHECK(edge_hex_contains(message(l0 + std::abs(l1 - l2) + 1e-9, 0.0), "d_in = "));
  // exactly on a singular set: reachable, but singular (before the fix: "unreachable")
  msg = message(0.0, 0.2);
  CHECK(edge_hex_contains(msg, "singular stance"));
  CHECK(edge_hex_contains(msg, "d_axis = 0"));
  CHECK_FALSE(edge_hex_contains(msg, "unreachable"));
  CHECK(edge_hex_contains(message(-1e-9, 0.2), "unreachable"));
  // the tolerance off: 1e-9 from the stretched knee is accepted and J_f^{-1} is finite (its
  // size ~ 1/sqrt(d) reports the conditioning); build_model then runs
  StanceOptions off;
  off.min_distance = 0;
  const LegStance near = leg_stance(leg, l0 + l1 + l2 - 1e-9, 0.0, KneeBranch::Up, off);
  CHECK(near.Jf_inv.allFinite());
  CHECK(near.Jf_inv.norm() > 1e3);
  const BuiltModel bm = build_model(h, l0 + l1 + l2 - 1e-9, 0.0, all_legs(h), off);
  CHECK(bm.d_out <= 1e-9 + 1e-15);
  CHECK(bm.A.allFinite());
}

TEST_CASE("hexapod edge (crossing): at a computed crossing k_c of a hexapod model the stability degree is 0 to "
          "1e-9 (1 + omega), is_stable follows its sign, the sides are stable / unstable, and "
          "stable_intervals excludes k_c (open end)") {
  std::mt19937 g(9201);
  const walker::hexapod::IsotropicModel iso =
      walker_test::random_isotropic_model(g, 3, walker_test::moderate_leg());
  const walker::hexapod::SmallMotionModel model = iso.to_small_motion_model();
  const auto family = walker::locus::gain_family(model);
  REQUIRE(walker::hexapod::is_stable(model, 0.0));
  // the stability boundary below k = 0: the largest crossing in [-3, 0]
  const auto cr = walker::locus::imaginary_axis_crossings(family, -3.0, 0.0);
  REQUIRE_FALSE(cr.empty());
  const walker::locus::Crossing c = cr.back();
  INFO("k_c = " << c.p << ", omega = " << c.omega);
  const double delta = walker::hexapod::stability_degree(model, c.p);
  CHECK(std::abs(delta) <= 1e-9 * (1 + c.omega));
  CHECK(walker::hexapod::is_stable(model, c.p) == (delta > 0));  // the stated rule
  const double h = 1e-6 * std::max(1.0, std::abs(c.p));
  CHECK(walker::hexapod::is_stable(model, c.p + h));
  CHECK_FALSE(walker::hexapod::is_stable(model, c.p - h));
  // stable_intervals: the interval through 0 starts at k_c, open
  const auto iv = walker::locus::stable_intervals(family, -3.0, 0.0, cr);
  REQUIRE_FALSE(iv.empty());
  CHECK(iv.back().lower == c.p);
  CHECK_FALSE(iv.back().lower_closed);
  CHECK_FALSE(walker::locus::is_stable_at(family, c.p - h));
}

TEST_CASE("hexapod edge (crossing): the isotropic model at k = -1 - gamma/c = -1.25 exactly (the pair (5.1) "
          "has a root exactly at 0): is_hurwitz false, poly stability_degree exactly 0, "
          "IsotropicModel::is_stable false, the QEP's stability degree 0 to rounding") {
  walker::hexapod::IsotropicLeg leg = walker_test::moderate_leg();
  leg.c = 4e3;
  leg.gamma = 1e3;  // gamma / c = 1/4: k* = -1.25 is a double and (1 + k*) c + gamma == 0
  const double ks = -1.25;
  const walker::poly::Polynomial<double> pair = walker::hexapod::redistribution_quadratic(leg, ks);
  REQUIRE(pair.coefficients()[0] == 0.0);
  const walker::poly::RouthCount rc = walker::poly::routh_count(pair);
  CHECK(rc.imaginary == 1);
  CHECK(rc.left == 1);
  CHECK_FALSE(walker::poly::is_hurwitz(pair));
  const double sd = walker::poly::stability_degree(pair);
  CHECK(sd == 0.0);
  CHECK_FALSE(std::signbit(sd));
  std::mt19937 g(9202);
  const walker::hexapod::IsotropicModel iso = walker_test::random_isotropic_model(g, 6, leg);
  CHECK_FALSE(iso.is_stable(ks));
  const double isd = iso.stability_degree(ks);
  CHECK(isd <= 0.0);
  CHECK_FALSE((std::signbit(isd) && isd == 0.0));  // never -0.0
  const walker::hexapod::SmallMotionModel model = iso.to_small_motion_model();
  CHECK(walker::hexapod::stability_degree(model, ks) <= 1e-9);
}

TEST_CASE("hexapod edge: a finite gain so large that K0 + k K1 overflows (k = DBL_MAX) raises an "
          "error naming k in fast_reduced, slow_reduced and QuadraticEigenSolver::compute_affine") {
  // regression (the hypothesis fuzz profile): these returned NaN roots or named the
  // inner QEP's 'M' instead of the caller's k
  std::mt19937 g(91);
  const walker::hexapod::SmallMotionModel model = walker_test::random_model(g);
  const double k = std::numeric_limits<double>::max();
  REQUIRE(model.legs()[0].C.cwiseAbs().maxCoeff() > 1.0);  // so (1 + k) C overflows
  REQUIRE(model.A_F().cwiseAbs().maxCoeff() > 1.0);        // so k A_F overflows
  CHECK_THROWS_WITH(walker::hexapod::fast_reduced(model, k), Catch::Contains("fast_reduced: argument 'k'"));
  CHECK_THROWS_WITH(walker::hexapod::slow_reduced(model, k), Catch::Contains("slow_reduced: argument 'k'"));
  walker::linalg::QuadraticEigenSolver s;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(2, 2);
  s.set_mass_damping(I, I);
  CHECK_THROWS_WITH(s.compute_affine(I, 1e10 * I, 1e300), Catch::Contains("compute_affine: argument 'k'"));
  CHECK(s.compute_affine(I, I, 3.0).values.size() == 4);  // the solver is still usable
  // P finite but det P_s beyond the range: NumericalError, not det_Ps = inf
  CHECK_THROWS_AS(walker::hexapod::slow_reduced(model, 1e300), walker::NumericalError);
  // and a gain that stays finite is unaffected
  CHECK_NOTHROW(walker::hexapod::slow_reduced(model, 1e6));
}

TEST_CASE("hexapod edge: imaginary_axis_crossings over a p range beyond +-1e150 raises naming pmin "
          "or pmax, and over [0, 1e20] the one crossing D(p) = 0 of 1.5 z^2 + (1 - 2p) z + 1 is "
          "refined (closed form p = 0.5, omega = sqrt(1/1.5))") {
  // regressions (the hypothesis fuzz profile): pmax = 1e300 added a spurious crossing
  // at p = 7.6e284 with dre_dp = NaN (the slopes (L1) overflow); pmax = 1e20 reported the
  // crossing unrefined at p = 0.25 (the p tolerance's floor was 1e-3 of the span). Over
  // [0, 1e100] a spurious real crossing near 6e29 remains: the heavily damped QEP's small root
  // (tau ~ 1e29, the open QEP limitation in test_properties_linalg_ode.py) changes sign.
  const Eigen::MatrixXd one = Eigen::MatrixXd::Constant(1, 1, 1.0), zero = Eigen::MatrixXd::Zero(1, 1);
  walker::locus::AffineQep q{1.5 * one, zero, one, -2.0 * one, one, zero};
  CHECK_THROWS_WITH(walker::locus::imaginary_axis_crossings(q, 0.0, 1e300), Catch::Contains("argument 'pmax'"));
  CHECK_THROWS_WITH(walker::locus::imaginary_axis_crossings(q, -1e151, 0.0), Catch::Contains("argument 'pmin'"));
  const auto c = walker::locus::imaginary_axis_crossings(q, 0.0, 1e20);
  REQUIRE(c.size() == 1);
  CHECK(c[0].p == Approx(0.5).epsilon(1e-10));           // D(p) = 1 - 2p = 0
  CHECK(c[0].omega == Approx(std::sqrt(1 / 1.5)).epsilon(1e-10));  // z = +-i sqrt(K/M)
}
