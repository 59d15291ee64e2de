// Tests of walker/hexapod/isotropic_model.hpp (hexapod.md §5): the isotropic-leg model's root
// decomposition against the full quadratic eigenvalue problem, the printed a2 misprint, the
// stability claims of §5.3/§5.4, the normal modes, and the paper's section-4 numbers.
#include "hexapod_model_util.hpp"
#include "test_util.hpp"

#include "catch.hpp"

#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/isotropic_model.hpp>

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace walker_test;
using walker::hexapod::IsotropicLeg;
using walker::hexapod::IsotropicModel;

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

/// The paper's section-4 leg (hexapod.md §8) with γ as corrected (§11.14) or as printed.
IsotropicLeg section4_leg(double gamma = 1.5e5) {
  IsotropicLeg leg;
  leg.m = 16.0 / 6.0;  // legs 16 kg over six legs
  leg.m0 = 1e3;
  leg.c = 5e4;
  leg.beta = 50;
  leg.beta0 = 3e4;
  leg.gamma = gamma;
  return leg;
}

/// Six feet of a hexapod-like stance (body frame, metres).
std::vector<Eigen::Vector3d> hexapod_feet() {
  std::vector<Eigen::Vector3d> f;
  for (double x : {0.35, 0.0, -0.35})
    for (double y : {0.3, -0.3}) f.emplace_back(x, y, -0.15);
  return f;
}

/// L = Σ L_i'L_i from the feet (independently of the model).
Eigen::Matrix<double, 6, 6> foot_inertia(const std::vector<Eigen::Vector3d>& feet) {
  Eigen::Matrix<double, 6, 6> L = Eigen::Matrix<double, 6, 6>::Zero();
  for (const auto& r : feet) {
    Eigen::Matrix<double, 3, 6> Li;
    Li.leftCols<3>().setIdentity();
    Li.rightCols<3>() << 0, r.z(), -r.y(), -r.z(), 0, r.x(), r.y(), -r.x(), 0;
    L += Li.transpose() * Li;
  }
  return L;
}

/// Union of the roots of the given polynomials and `copies` copies of the pair's roots.
std::vector<cd> union_roots(const std::vector<Poly>& ps, const Poly& pair, long copies) {
  std::vector<cd> u;
  for (const auto& p : ps) {
    const auto r = walker::poly::roots(p).values;
    for (Eigen::Index i = 0; i < r.size(); ++i) u.push_back(r[i]);
  }
  const auto r2 = walker::poly::roots(pair).values;
  for (long c = 0; c < copies; ++c) u.push_back(r2[0]), u.push_back(r2[1]);
  return u;
}

/// Max over the optimal matching of |computed − expected| / |expected| (expected ≠ 0): the
/// shared matcher, applied after scaling both sets so that min |expected| = 1.
double match_relative(const Eigen::VectorXcd& computed, const std::vector<cd>& expected) {
  double mn = std::abs(expected[0]);
  for (const auto& e : expected) mn = std::min(mn, std::abs(e));
  std::vector<cd> scaled(expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) scaled[i] = expected[i] / mn;
  return match_max_relative_error(computed / mn, scaled);
}

/// The pair of a quartic's roots with the smallest modulus ("slow"), natural frequency in Hz.
double slowest_natural_hz(const Poly& p) {
  const auto r = walker::poly::roots(p).values;
  double w = std::abs(r[0]);
  for (Eigen::Index i = 1; i < r.size(); ++i) w = std::min(w, std::abs(r[i]));
  return w / kTwoPi;
}

/// walker::poly's order, allowing repeated conjugate pairs (a, ā, a, ā: every pair adjacent,
/// positive imaginary part first; the shared in_documented_order() rejects repeated pairs).
bool in_pair_order(const Eigen::VectorXcd& r) {
  std::vector<cd> lead;  // real roots and the +imag member of each pair
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    if (r[i].imag() < 0) return false;
    if (r[i].imag() > 0) {
      if (i + 1 >= r.size() || r[i + 1] != std::conj(r[i])) return false;
      lead.push_back(r[i++]);
    } else {
      lead.push_back(r[i]);
    }
  }
  for (std::size_t i = 0; i + 1 < lead.size(); ++i) {
    if (lead[i].real() < lead[i + 1].real()) return false;
    if (lead[i].real() == lead[i + 1].real() && lead[i].imag() > lead[i + 1].imag()) return false;
  }
  return true;
}

double round_to(double x, double unit) { return std::round(x / unit) * unit; }

}  // namespace

TEST_CASE("isotropic: full-model QEP roots equal the six quartics (3.6) and the 3N-6 "
          "redistribution pairs (independent computation), the printed a2 does not") {
  std::mt19937 g(20240611);
  for (int N : {3, 6}) {
    for (int trial = 0; trial < 3; ++trial) {
      const IsotropicModel model = random_isotropic_model(g, N, moderate_leg());
      const auto full_model = model.to_small_motion_model();
      REQUIRE(full_model.dimension() == 6 + 3 * N);
      for (double k : {0.0, 80.0, 160.0, 320.0, 1e3}) {
        const Eigen::VectorXcd full =
            walker::hexapod::characteristic_roots(full_model, k).qep.values;
        REQUIRE(full.size() == 6 * N + 12);
        const Eigen::VectorXcd iso = model.roots(k);
        REQUIRE(iso.size() == 6 * N + 12);
        REQUIRE(in_pair_order(iso));
        // roots() is the union of quartics() and redistribution_quadratic()
        const auto expected = union_roots(model.quartics(k), model.redistribution_quadratic(k),
                                          3 * N - 6);
        REQUIRE(match_relative(iso, expected) <= 1e-13);
        const double err = match_relative(full, expected);
        INFO("N = " << N << ", trial " << trial << ", k = " << k << ": relative error " << err);
        REQUIRE(err <= 1e-10);
        // the a2 printed in the paper (without ββ0) gives different roots
        const auto printed = union_roots(model.printed_quartics(k),
                                         model.redistribution_quadratic(k), 3 * N - 6);
        const double perr = match_relative(full, printed);
        INFO("printed a2: relative root error " << perr);
        // measured: 6.7e-4 (k = 1e3) .. 2.9e-2 (k = 0) on these samples — the misprint matters
        // most at small k, before k c M_n dominates a2; the full model matches to ~1e-13
        REQUIRE(perr >= 3e-4);
      }
    }
  }
}

TEST_CASE("isotropic: roots() (Bairstow fast path / RootSolver fallback) agrees with "
          "walker::poly::roots of quartics() on random legs over 12 decades (independent "
          "computation)") {
  std::mt19937 g(8080);
  std::uniform_real_distribution<double> U(0, 1);
  auto logu = [&](double lo, double hi) {
    return std::exp(std::log(lo) + U(g) * (std::log(hi) - std::log(lo)));
  };
  double worst = 0;
  for (int trial = 0; trial < 200; ++trial) {
    IsotropicLeg leg;
    leg.m = trial % 10 == 0 ? 0.0 : logu(1e-2, 1e2);
    leg.m0 = logu(1e-1, 1e4);
    leg.c = logu(1e1, 1e9);
    leg.beta = logu(1e-2, 1e5);
    leg.beta0 = logu(1e-2, 1e5);
    leg.gamma = logu(1e1, 1e9);
    const int N = 3 + trial % 4;
    const IsotropicModel model = random_isotropic_model(g, N, leg);
    const double k = trial % 5 == 0 ? 0.0 : logu(1e-2, 1e6);
    const Eigen::VectorXcd r = model.roots(k);
    REQUIRE(in_pair_order(r));
    const double err = match_relative(
        r, union_roots(model.quartics(k), model.redistribution_quadratic(k), 3 * N - 6));
    worst = std::max(worst, err);
    INFO("trial " << trial << ": relative deviation " << err);
    REQUIRE(err <= 1e-11);
  }
  INFO("worst " << worst);
  // a case the fast path declines (m = 0, strongly over-damped): the fallback gives poly's roots
  IsotropicLeg leg;
  leg.m = 0;
  leg.m0 = 2.0008551708543445;
  leg.c = 7302.120575819562;
  leg.beta = 0.11842553932874995;
  leg.beta0 = 55844.444011525557;
  leg.gamma = 226835882.89103439;
  const double Mn = 0.21298904874201946, k = 0;
  const auto a = walker::hexapod::detail::quartic_coefficients(leg, Mn, k);
  std::complex<double> r4[4];
  const double mr = (1 + k) * Mn + leg.m0;
  REQUIRE_FALSE(walker::hexapod::detail::isotropic_quartic_roots_fast(a, leg.beta0 / mr,
                                                                      leg.gamma / mr, r4));
  const IsotropicModel model(Mn * foot_inertia(hexapod_feet()), hexapod_feet(), leg);
  const double err = match_relative(
      model.roots(k), union_roots(model.quartics(k), model.redistribution_quadratic(k), 12));
  REQUIRE(err <= 1e-13);
}

TEST_CASE("isotropic: the quartics are (3.6) with a2 = γ(Mn+m) + c(Mn+m0) + k c Mn + ββ0 "
          "(closed form), the printed one lacks ββ0") {
  const IsotropicLeg leg = moderate_leg();
  std::mt19937 g(7);
  const IsotropicModel model = random_isotropic_model(g, 4, leg);
  const double k = 123.0;
  const auto q = model.quartics(k);
  const auto pq = model.printed_quartics(k);
  REQUIRE(q.size() == 6);
  for (int n = 0; n < 6; ++n) {
    const double Mn = model.normal_modes().Mn[n];
    Eigen::Matrix<double, 5, 1> a;
    a << leg.c * leg.gamma, leg.c * leg.beta0 + leg.gamma * leg.beta,
        leg.gamma * (Mn + leg.m) + leg.c * (Mn + leg.m0) + k * leg.c * Mn + leg.beta * leg.beta0,
        leg.beta * (Mn + leg.m0) + leg.beta0 * (Mn + leg.m), Mn * (leg.m + leg.m0) + leg.m * leg.m0;
    REQUIRE((q[n].coefficients() - a).norm() <= 1e-15 * a.norm());
    REQUIRE(std::abs(pq[n].coefficients()[2] - (a[2] - leg.beta * leg.beta0)) <= 1e-15 * a[2]);
    // the (3.6) polynomial is the 2x2 determinant (3.4) at a sample z
    const cd z(-0.7, 3.1), z2 = z * z;
    const cd det = Mn * z2 * ((leg.m + leg.m0) * z2 + (leg.beta + leg.beta0) * z +
                              (1 + k) * leg.c + leg.gamma) +
                   (leg.m * z2 + leg.beta * z + leg.c) * (leg.m0 * z2 + leg.beta0 * z + leg.gamma);
    REQUIRE(std::abs(q[n](z) - det) <= 1e-13 * std::abs(det));
  }
}

TEST_CASE("isotropic invariant: stable for all k >= 0 (Hurwitz on a k grid to 1e6, "
          "stable_gain_intervals over [0, 1e8] is one closed interval)") {
  std::mt19937 g(99);
  const std::vector<IsotropicLeg> legs = {moderate_leg(), section4_leg()};
  for (const auto& leg : legs) {
    for (int N : {3, 6}) {
      const IsotropicModel model = random_isotropic_model(g, N, leg);
      for (double k = 0; k <= 1e6; k = (k == 0 ? 1e-3 : k * 3.7)) {
        INFO("k = " << k);
        const auto h = model.mode_hurwitz(k);
        for (int n = 0; n < 6; ++n) REQUIRE(h[static_cast<std::size_t>(n)]);
        REQUIRE(model.is_stable(k));
        REQUIRE(model.stability_degree(k) > 0);
      }
      for (const auto& aq : model.quartics_affine()) {
        const auto s = walker::poly::stable_gain_intervals(aq.p0, aq.p1, 0, 1e8);
        REQUIRE(s.intervals.size() == 1);
        REQUIRE(s.intervals[0].lower == 0);
        REQUIRE(s.intervals[0].upper == 1e8);
        REQUIRE(s.intervals[0].lower_closed);
        REQUIRE(s.intervals[0].upper_closed);
      }
    }
  }
  // the test can fail: a negative gain below −1 − γ/c destabilises the redistribution pair
  const IsotropicModel model = random_isotropic_model(g, 3, moderate_leg());
  REQUIRE_FALSE(model.is_stable(-2.0));
}

TEST_CASE("isotropic: exact stability degree approaches (3.7) like 1/k (successive relative "
          "errors shrink by 0.1)") {
  std::mt19937 g(31337);
  for (int N : {3, 6}) {
    const IsotropicModel model = random_isotropic_model(g, N, section4_leg());
    std::vector<double> err;
    for (double k : {1e3, 1e4, 1e5}) {
      const double exact = model.stability_degree(k);
      const double asym = model.stability_degree_asymptote(k);
      // exact δ from the roots equals the min over modes of −max Re of the slow quartic roots
      err.push_back(std::abs(asym - exact) / exact);
      INFO("N = " << N << ", k = " << k << ": exact " << exact << ", (3.7) " << asym);
      REQUIRE(exact > 0);
    }
    INFO("relative errors " << err[0] << ", " << err[1] << ", " << err[2]);
    REQUIRE(err[1] / err[0] == Approx(0.1).margin(0.03));
    REQUIRE(err[2] / err[1] == Approx(0.1).margin(0.03));
  }
}

TEST_CASE("isotropic invariant: normal modes R'LR = E, R'AR = diag(Mn), Mn ascending, "
          "A = 10 L gives Mn = 10 (closed form)") {
  std::mt19937 g(4242);
  for (int N : {3, 4, 6}) {
    const auto feet = random_feet(g, N);
    const IsotropicModel model(random_inertia(g), feet, moderate_leg());
    const auto& nm = model.normal_modes();
    const Eigen::Matrix<double, 6, 6> L = foot_inertia(feet);
    REQUIRE((nm.L - L).norm() <= 1e-14 * L.norm());
    const Eigen::Matrix<double, 6, 6> RLR = nm.R.transpose() * L * nm.R;
    REQUIRE((RLR - Eigen::Matrix<double, 6, 6>::Identity()).norm() <= 1e-12);
    const Eigen::Matrix<double, 6, 6> RAR = nm.R.transpose() * model.A() * nm.R;
    const Eigen::Matrix<double, 6, 6> D = nm.Mn.asDiagonal();
    REQUIRE((RAR - D).norm() <= 1e-12 * nm.Mn.maxCoeff());
    for (int n = 0; n + 1 < 6; ++n) REQUIRE(nm.Mn[n] <= nm.Mn[n + 1]);
    // A r_n = M_n L r_n
    for (int n = 0; n < 6; ++n)
      REQUIRE((model.A() * nm.R.col(n) - nm.Mn[n] * L * nm.R.col(n)).norm() <=
              1e-12 * model.A().norm() * nm.R.col(n).norm());
  }
  const auto feet = hexapod_feet();
  const IsotropicModel ten(10 * foot_inertia(feet), feet, moderate_leg());
  REQUIRE((ten.normal_modes().Mn.array() - 10).abs().maxCoeff() <= 1e-12);
}

TEST_CASE("isotropic: section-4 numbers, the paper's printed values 14 Hz (fast) and 1.2 Hz "
          "(slow) at k = 160, the printed gamma = 1.5e8 does not give 1.2 Hz") {
  const auto feet = hexapod_feet();
  const double M = 10;  // reduced mass with fixed feet, M ~ 10 kg: every mode mass is 10
  const IsotropicModel model(M * foot_inertia(feet), feet, section4_leg());
  const double k = 160;
  // fast: the redistribution pair (5.1)
  const auto fast = walker::poly::roots(model.redistribution_quadratic(k)).values;
  const double fast_hz = std::abs(fast[0]) / kTwoPi;
  INFO("fast (redistribution) natural frequency " << fast_hz << " Hz");
  REQUIRE(std::round(fast_hz) == 14);
  // slow: the quartic's small pair, every mode (all Mn = 10)
  for (const auto& q : model.quartics(k)) {
    const double slow_hz = slowest_natural_hz(q);
    INFO("slow natural frequency " << slow_hz << " Hz");
    REQUIRE(round_to(slow_hz, 0.1) == Approx(1.2).margin(1e-9));
  }
  // the closed-form estimates (§5.5) give the same rounded values
  const auto e = model.section4_estimates(k, M);
  REQUIRE(std::round(e.fast_hz) == 14);
  REQUIRE(round_to(e.slow_hz, 0.1) == Approx(1.2).margin(1e-9));
  REQUIRE(e.xi_paper == Approx(2 * e.zeta_rigid).epsilon(0.1));  // "ξ ~ 1" is twice ζ
  // the printed γ = 1.5e8
  const IsotropicModel printed(M * foot_inertia(feet), feet, section4_leg(1.5e8));
  const double slow_printed = slowest_natural_hz(printed.quartics(k)[0]);
  INFO("slow frequency with gamma = 1.5e8: " << slow_printed << " Hz");
  REQUIRE(std::abs(round_to(slow_printed, 0.1) - 1.2) > 1.0);
  REQUIRE(std::abs(round_to(printed.section4_estimates(k, M).slow_hz, 0.1) - 1.2) > 1.0);
}

TEST_CASE("isotropic: rigid-leg quadratics (3.5) approximate the slow quartic roots for stiff "
          "legs (closed form)") {
  std::mt19937 g(5);
  IsotropicLeg leg = moderate_leg();
  leg.c = 1e9;  // c ≫ γ: Tikhonov limit
  leg.beta = 1e3;
  const IsotropicModel model = random_isotropic_model(g, 6, leg);
  const double k = 50;
  const auto q = model.quartics(k);
  const auto r = model.rigid_leg_quadratics(k);
  REQUIRE(r.size() == 6);
  for (int n = 0; n < 6; ++n) {
    const auto rr = walker::poly::roots(r[n]).values;
    const auto qr = walker::poly::roots(q[n]).values;
    std::vector<cd> exp{rr[0], rr[1]};
    // the two smallest-modulus quartic roots
    std::vector<cd> all(qr.data(), qr.data() + 4);
    std::sort(all.begin(), all.end(), [](cd a, cd b) { return std::abs(a) < std::abs(b); });
    Eigen::VectorXcd slow(2);
    slow << all[0], all[1];
    REQUIRE(match_relative(slow, exp) <= 1e-3);
  }
}

TEST_CASE("isotropic errors: collinear feet, too few feet, bad A, invalid leg, bad k") {
  std::mt19937 g(1);
  const auto A = random_inertia(g);
  std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {-3, -3, -3}};
  REQUIRE_THROWS_AS(IsotropicModel(A, line, moderate_leg()), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(IsotropicModel(A, line, moderate_leg()),
                      Catch::Contains("IsotropicModel: argument 'feet'") &&
                          Catch::Contains("collinear"));
  std::vector<Eigen::Vector3d> same(4, Eigen::Vector3d(0.1, 0.2, 0.3));
  REQUIRE_THROWS_WITH(IsotropicModel(A, same, moderate_leg()), Catch::Contains("collinear"));
  std::vector<Eigen::Vector3d> two = {{0, 0, 0}, {1, 0, 0}};
  REQUIRE_THROWS_AS(IsotropicModel(A, two, moderate_leg()), walker::DimensionError);
  REQUIRE_THROWS_WITH(IsotropicModel(A, two, moderate_leg()),
                      Catch::Contains("'feet'") && Catch::Contains("at least 3"));
  auto feet = random_feet(g, 3);
  feet[1].y() = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(IsotropicModel(A, feet, moderate_leg()),
                      Catch::Contains("'feet'") && Catch::Contains("foot 1") &&
                          Catch::Contains("not finite"));
  feet = random_feet(g, 3);
  REQUIRE_NOTHROW(IsotropicModel(A, feet, moderate_leg()));
  Eigen::Matrix<double, 6, 6> Ab = A;
  Ab(0, 1) += 1e-3;
  REQUIRE_THROWS_WITH(IsotropicModel(Ab, feet, moderate_leg()),
                      Catch::Contains("'A'") && Catch::Contains("not symmetric"));
  Ab = A;
  Ab(5, 5) = -1;
  REQUIRE_THROWS_WITH(IsotropicModel(Ab, feet, moderate_leg()),
                      Catch::Contains("'A'") && Catch::Contains("positive definite"));
  IsotropicLeg bad = moderate_leg();
  bad.c = 0;
  REQUIRE_THROWS_AS(IsotropicModel(A, feet, bad), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(IsotropicModel(A, feet, bad),
                      Catch::Contains("argument 'c'") && Catch::Contains("positive"));
  bad = moderate_leg();
  bad.m = -1;
  REQUIRE_THROWS_WITH(IsotropicModel(A, feet, bad), Catch::Contains("argument 'm'"));
  bad = moderate_leg();
  bad.m = 0;  // A_i = 0 is allowed (PSD)
  REQUIRE_NOTHROW(IsotropicModel(A, feet, bad));
  const IsotropicModel model(A, feet, moderate_leg());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(model.roots(nan), Catch::Contains("IsotropicModel::roots: argument 'k'"));
  REQUIRE_THROWS_WITH(model.quartics(nan), Catch::Contains("argument 'k'"));
  REQUIRE_THROWS_WITH(model.stability_degree_asymptote(0), Catch::Contains("argument 'k'"));
  // regression (hypothesis fuzz profile): k = 5e-324 returned +inf
  REQUIRE_THROWS_AS(model.stability_degree_asymptote(5e-324), walker::NumericalError);
  REQUIRE_THROWS_AS(model.L(3), walker::InvalidArgument);
  Eigen::VectorXcd wrong(5);
  REQUIRE_THROWS_AS(model.roots(1.0, wrong), walker::DimensionError);
}
