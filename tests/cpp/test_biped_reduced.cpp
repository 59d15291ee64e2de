// Tests of walker/biped (biped.md §8–§11): the comfortable gait's momentum (4.5), the reduced
// equations (4.7) and their Taylor axis integrator against CVODE, the natural periodic
// solution (Newton and the paper's fixed point), its structural facts (§10), the analytic
// approximations (4.10)–(4.13) and their orders, and the printed values of §14.
#include "biped_reference.hpp"

#include "catch.hpp"

#include <walker/biped.hpp>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace walker::biped;
using walker::InvalidArgument;
using walker::NumericalError;
using walker::SolverError;

namespace {

const double kSqrt3 = std::sqrt(3.0);

Eigen::VectorXd grid(double a, double b, int n) { return Eigen::VectorXd::LinSpaced(n, a, b); }

/// Least-squares slope of log(y) against log(x).
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const auto n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

/// Max over τ ∈ [0, 2] of |θ − θa| and |ψ − ψa| for the exact periodic solution.
template <class Ta, class Pa>
Eigen::Vector2d max_diff(const PeriodicGait& g, Ta theta_a, Pa psi_a) {
  const Eigen::VectorXd t = grid(0, 2, 201);
  const auto s = sample(g, t);
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (Eigen::Index j = 0; j < t.size(); ++j) {
    m[0] = std::max(m[0], std::abs(s.angles(j, 0) - theta_a(t[j])));
    m[1] = std::max(m[1], std::abs(s.angles(j, 1) - psi_a(t[j])));
  }
  return m;
}

}  // namespace

TEST_CASE("biped (4.5): closed-form properties — continuity, period 4, parabola, minimum -1/6, "
          "zeros at +-1/sqrt3, zero mean",
          "[biped][gait]") {
  const double d = 1e-12;
  for (double k : {0.0, 2.0, 4.0, -2.0}) {
    CHECK(std::abs(delta_l(k - d).x - delta_l(k + d).x) < 1e-11);
    CHECK(std::abs(delta_l(k - d).y - delta_l(k + d).y) < 1e-11);
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0, 4);
  for (int i = 0; i < 200; ++i) {
    const double t = U(rng);
    const DeltaL a = delta_l(t), b = delta_l(t + 4), c = delta_l(t - 8);
    CHECK(std::abs(a.x - b.x) < 1e-14);
    CHECK(std::abs(a.y - c.y) < 1e-14);
    CHECK(std::abs(a.y - (-1.0 / 6.0 + 0.5 * a.x * a.x)) < 1e-15);  // the parabola
    CHECK(a.y >= -1.0 / 6.0 - 1e-16);
    // derivative against a central difference (away from the kinks)
    if (std::abs(t - 2) > 1e-3 && t > 1e-3 && t < 4 - 1e-3) {
      const double h = 1e-6;
      CHECK(std::abs(delta_l_derivative(t).x - (delta_l(t + h).x - delta_l(t - h).x) / (2 * h)) <
            1e-8);
      CHECK(std::abs(delta_l_derivative(t).y - (delta_l(t + h).y - delta_l(t - h).y) / (2 * h)) <
            1e-8);
    }
  }
  CHECK(delta_l(1.0).y == Approx(-1.0 / 6.0).epsilon(1e-15));
  CHECK(delta_l(3.0).y == Approx(-1.0 / 6.0).epsilon(1e-15));
  CHECK(delta_l(1.0).x == 0.0);
  for (double t : {1 - 1 / kSqrt3, 1 + 1 / kSqrt3, 3 - 1 / kSqrt3, 3 + 1 / kSqrt3}) {
    CHECK(std::abs(std::abs(delta_l(t).x) - 1 / kSqrt3) < 1e-15);
    CHECK(std::abs(delta_l(t).y) < 1e-15);
  }
  CHECK(delta_l(0).x == -1.0);
  CHECK(delta_l(2).x == 1.0);
  CHECK(delta_l(0).y == Approx(1.0 / 3.0));
  // zero mean: Simpson's rule is exact for the (piecewise) quadratics
  double mx = 0, my = 0;
  for (double a : {0.0, 1.0, 2.0, 3.0}) {
    const DeltaL l0 = delta_l(a + 1e-300 + (a == 0 ? 0 : 0)), lm = delta_l(a + 0.5);
    const DeltaL l1 = delta_l(std::nextafter(a + 1, a));
    mx += (l0.x + 4 * lm.x + l1.x) / 6;
    my += (l0.y + 4 * lm.y + l1.y) / 6;
  }
  CHECK(std::abs(mx) < 1e-14);
  CHECK(std::abs(my) < 1e-14);
}

TEST_CASE("biped (4.4) and the dimensionless parameters: closed forms", "[biped][gait]") {
  CHECK(feasible_offset(1.2, 0.8) == Approx(-0.24).epsilon(1e-15));
  CHECK(is_feasible(-0.24, 1.2, 0.8));
  CHECK_FALSE(is_feasible(-0.2, 1.2, 0.8));
  GaitPhysical g{700.0, 1.2, 0.8, 0.1, 20.0, 5.0};
  const GaitParameters q = dimensionless_parameters(g);
  CHECK(q.n0 == Approx(700.0 * 1.2 * 0.008 / 20.0).epsilon(1e-14));  // T0 = 0.2
  CHECK(q.n1 == Approx(700.0 * 0.1 * 0.04 / 20.0).epsilon(1e-14));
  CHECK(q.K0 == Approx(4.0).epsilon(1e-15));
  g.C = 0;
  CHECK_THROWS_AS(dimensionless_parameters(g), InvalidArgument);
  g.C = 5;
  g.T = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(dimensionless_parameters(g), InvalidArgument);
}

TEST_CASE("biped (4.7): Taylor axis integrator against CVODE Adams rtol 1e-13 on the Euler "
          "angles (independent computation), random parameters",
          "[biped][reduced]") {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> Un(0.2, 1.5), Ul(-0.2, 0.2), Ua(-0.3, 0.3), Uk(0.5, 3);
  const Eigen::VectorXd t = grid(0, 4, 17);
  double worst = 0;
  for (int trial = 0; trial < 6; ++trial) {
    ReducedParams p{Un(rng), Un(rng), Uk(rng), Ul(rng), Ul(rng) * 0.5, Ul(rng)};
    const double th0 = Ua(rng), ps0 = Ua(rng), ph0 = Ua(rng);
    const auto fast = integrate_reduced(p, th0, ps0, ph0, t);
    const Eigen::MatrixXd ref =
        walker_test::cvode_reduced(p, Eigen::Vector3d(th0, ps0, ph0), t, 1e-13, 1e-15);
    const double err = (fast.angles - ref).cwiseAbs().maxCoeff();
    INFO("trial " << trial << " n0 = " << p.n0 << " n1 = " << p.n1 << " error " << err);
    CHECK(err < 1e-11);
    worst = std::max(worst, err);
  }
  CHECK(worst < 1e-11);
}

TEST_CASE("biped axis form: |e| = 1 and the fundamental matrix is a rotation (invariants), "
          "forward-backward round trip",
          "[biped][reduced]") {
  const ReducedParams p{1.3, 0.9, 2.0, 0.1, -0.02, 0.05};
  const Eigen::Vector3d e0 = axis_from_angles(0.2, -0.1);
  const Eigen::Vector3d e = propagate_axis(p, 0.0, 40.0, e0);
  CHECK(std::abs(e.norm() - 1) < 1e-13);
  const Eigen::Matrix3d F = axis_fundamental_matrix(p, 0.3, 7.7);
  CHECK((F.transpose() * F - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-14);
  CHECK(std::abs(F.determinant() - 1) < 1e-14);
  const Eigen::Vector3d back = propagate_axis(p, 40.0, 0.0, e);
  CHECK((back - e0).cwiseAbs().maxCoeff() < 1e-13);
  // the axis form and the Euler form agree on the derivative (first two lines of (4.7))
  const double th = 0.3, ps = -0.4, tau = 0.7;
  const Eigen::Vector3d de = axis_omega(tau, p).cross(axis_from_angles(th, ps));
  const Eigen::Vector3d r = reduced_rhs(tau, Eigen::Vector3d(th, ps, 0), p);
  const double h = 1e-7;
  const Eigen::Vector3d fd = (axis_from_angles(th + h * r[0], ps + h * r[1]) -
                              axis_from_angles(th - h * r[0], ps - h * r[1])) / (2 * h);
  CHECK((de - fd).cwiseAbs().maxCoeff() < 1e-8);
  const AxisAngles a = angles_from_axis(axis_from_angles(th, ps));
  CHECK(std::abs(a.theta - th) < 1e-15);
  CHECK(std::abs(a.psi - ps) < 1e-15);
}

TEST_CASE("biped periodic n0 = n1 = 1 K0 = 2: first approximation closed form (4.10), Fig. 4 "
          "statements and printed delta phi -0.136 (section 14)",
          "[biped][periodic]") {
  const Eigen::VectorXd t = grid(0, 2, 2001);
  double m_psi1 = 0, m_th1 = 0;
  for (Eigen::Index j = 0; j < t.size(); ++j) {
    m_psi1 = std::max(m_psi1, std::abs(psi_first(t[j], 1.0)));
    m_th1 = std::max(m_th1, std::abs(theta_first(t[j], 1.0)));
  }
  CHECK(m_psi1 == Approx(0.5).epsilon(1e-15));
  CHECK(std::abs(theta_first(1 - 1 / kSqrt3, 1.0)) == Approx(1 / (9 * kSqrt3)).epsilon(1e-14));
  CHECK(m_th1 == Approx(1 / (9 * kSqrt3)).epsilon(1e-6));
  CHECK(std::abs(psi_second_correction(1.0, 1.0, 1.0)) == Approx(1.0 / 1728).epsilon(1e-14));

  const PeriodicGait g = find_periodic_gait(1.0, 1.0, 2.0);
  CHECK(g.residual < 1e-13);
  CHECK(g.iterations <= 6);
  CHECK(std::abs(g.psi0) < 1e-14);
  const Eigen::Vector2d d1 = max_diff(
      g, [](double x) { return theta_first(x, 1.0); }, [](double x) { return psi_first(x, 1.0); });
  const Eigen::Vector2d d2 = max_diff(
      g, [](double x) { return theta_second(x, 1.0, 1.0); },
      [](double x) { return psi_second(x, 1.0, 1.0); });
  INFO("max|theta - theta1| / max|theta1| = " << d1[0] / m_th1 << ", max|psi - psi1| / 0.5 = "
                                              << d1[1] / 0.5 << ", second: " << d2.transpose()
                                              << ", delta phi = " << g.delta_phi);
  CHECK(d1[0] / m_th1 > 0.03);  // "a few per cent" (~6 %)
  CHECK(d1[0] / m_th1 < 0.09);
  CHECK(d1[1] / 0.5 > 0.0005);  // ~0.1 %
  CHECK(d1[1] / 0.5 < 0.003);
  CHECK(d2[0] < d1[0] / 3);  // the second approximation is closer
  CHECK(d2[1] < d1[1] / 3);
  CHECK(delta_phi_approx(1, 1, 2) == Approx(-2.0 / 15).epsilon(1e-15));
  CHECK(std::abs(g.delta_phi + 0.136) < 0.002);  // printed -0.136 (Fig. 5)
  CHECK(std::abs(phi_approx(2.0, 1, 1, 2) - delta_phi_approx(1, 1, 2)) < 1e-15);
}

TEST_CASE("biped l_y0 as n0 -> 0: fitted coefficients of n1^2 and n1^4 match -2/315 and "
          "-46/155925 (section 10 series)",
          "[biped][periodic]") {
  std::vector<double> n1s{0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35};
  Eigen::MatrixXd A(7, 4);
  Eigen::VectorXd b(7);
  for (int i = 0; i < 7; ++i) {
    const double n1 = n1s[static_cast<std::size_t>(i)], q = n1 * n1;
    const double ly = find_periodic_gait(0.0, n1, 2.0).ly0();
    A.row(i) << 1, q, q * q, q * q * q;
    b[i] = ly / q;
  }
  const Eigen::Vector4d c = A.colPivHouseholderQr().solve(b);
  INFO("fit: " << c.transpose());
  CHECK(c[0] == Approx(-2.0 / 315).epsilon(1e-9));
  CHECK(c[1] == Approx(-46.0 / 155925).epsilon(1e-6));
  CHECK(c[2] == Approx(-2966.0 / 212837625).epsilon(1e-3));  // next term of the series
  // Newton at small n0 tends to the n0 = 0 limit (difference O(n0²): 2.4e-12 at n0 = 1e-3)
  const double lim = find_periodic_gait(0.0, 0.5, 2.0).ly0();
  const double small = find_periodic_gait(1e-3, 0.5, 2.0).ly0();
  CHECK(std::abs(small - lim) < 1e-11);
  // the paper's formulas: −(2/315) n1² misses −46/155925 n1⁴ ≈ 1.8e-5; the resummed form
  // overshoots that term (2/4725 instead of 46/155925)
  CHECK(std::abs(lim - ly0_first(0.5)) < 2e-5);
  CHECK(std::abs(lim - ly0_first_resummed(0.5)) < 1e-5);
}

TEST_CASE("biped natural solution structural facts (section 10): psi0 = 0 for theta0 = 0, l_y0 "
          "independent of theta0, the great-circle relation, Newton = fixed point",
          "[biped][periodic]") {
  const PeriodicGait g0 = find_periodic_gait(1.2, 0.8, 2.0, 0.0);
  CHECK(std::abs(g0.psi0) < 1e-14);
  const ReducedParams p = g0.params;
  const Eigen::Matrix3d S = Eigen::Vector3d(1, -1, 1).asDiagonal();
  const Eigen::Matrix3d M = S * axis_fundamental_matrix(p, 0, 2);
  Eigen::EigenSolver<Eigen::Matrix3d> es(M);
  Eigen::Index im = 0;
  (es.eigenvalues().real().array() + 1).abs().minCoeff(&im);
  const Eigen::Vector3d n = es.eigenvectors().col(im).real();
  CHECK(std::abs(n.z()) < 1e-10);  // horizontal (-1)-eigenvector
  for (double th0 : {0.1, 0.3, -0.25}) {
    const PeriodicGait g = find_periodic_gait(1.2, 0.8, 2.0, th0);
    CHECK(std::abs(g.ly0() - g0.ly0()) < 1e-13);
    CHECK(std::abs(std::sin(g.psi0) - n.x() / n.y() * std::tan(th0)) < 1e-11);
    PeriodicOptions fp;
    fp.method = PeriodicMethod::FixedPoint;
    fp.max_iterations = 200;
    const PeriodicGait h = find_periodic_gait(1.2, 0.8, 2.0, th0, fp);
    INFO("fixed point iterations " << h.iterations);
    CHECK(std::abs(h.ly0() - g.ly0()) < 1e-12);
    CHECK(std::abs(h.psi0 - g.psi0) < 1e-12);
    CHECK(h.residual < 1e-12);
    CHECK(std::abs(h.delta_phi - g.delta_phi) < 1e-11);
  }
}

TEST_CASE("biped monodromy: Phi(4) = (S Phi(2))^2 equals direct propagation and is the identity "
          "at the natural l_y0, Floquet multipliers all 1 (section 10)",
          "[biped][periodic]") {
  const PeriodicGait g = find_periodic_gait(1.0, 1.0, 2.0);
  const Eigen::Matrix3d M = monodromy_matrix(g.params);
  CHECK((M - axis_fundamental_matrix(g.params, 0, 4)).cwiseAbs().maxCoeff() < 1e-14);
  CHECK((M - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12);
  for (const auto& z : floquet_multipliers(M)) CHECK(std::abs(z - 1.0) < 1e-12);
  // every start is 4-periodic at that l_y0
  const auto s = integrate_reduced(g.params, 0.3, -0.2, 0.0, grid(0, 4, 2));
  CHECK(std::abs(s.angles(1, 0) - 0.3) < 1e-12);
  CHECK(std::abs(s.angles(1, 1) + 0.2) < 1e-12);
  // off the natural l_y0: a rotation by a non-zero angle, multipliers on the unit circle
  ReducedParams q = g.params;
  q.ly0 += 0.05;
  const Eigen::Vector3cd z = floquet_multipliers(monodromy_matrix(q));
  double far = 0;
  for (const auto& w : z) {
    CHECK(std::abs(std::abs(w) - 1) < 1e-12);
    far = std::max(far, std::abs(w - 1.0));
  }
  CHECK(far > 1e-3);
}

TEST_CASE("biped approximation orders: (4.11) error ~ s^5, (4.10) ~ s^3, delta phi ~ s^4 for "
          "(n0, n1) = s (1, 1) (fitted)",
          "[biped][approximations]") {
  std::vector<double> s{0.05, 0.1, 0.2, 0.4}, e1, e2, ep;
  for (double k : s) {
    const PeriodicGait g = find_periodic_gait(k, k, 2.0);
    const Eigen::Vector2d d1 = max_diff(
        g, [k](double x) { return theta_first(x, k); }, [k](double x) { return psi_first(x, k); });
    const Eigen::Vector2d d2 = max_diff(
        g, [k](double x) { return theta_second(x, k, k); },
        [k](double x) { return psi_second(x, k, k); });
    e1.push_back(d1.maxCoeff());
    e2.push_back(d2.maxCoeff());
    ep.push_back(std::abs(g.delta_phi - delta_phi_approx(k, k, 2.0)));
  }
  const double o1 = loglog_slope(s, e1), o2 = loglog_slope(s, e2), op = loglog_slope(s, ep);
  INFO("orders: first " << o1 << ", second " << o2 << ", delta phi " << op);
  CHECK(o1 > 2.5);
  CHECK(o1 < 3.5);
  CHECK(o2 > 4.5);
  CHECK(o2 < 5.5);
  CHECK(op > 3.5);
  CHECK(op < 4.5);
}

TEST_CASE("biped phi: symmetry phi(t) + phi(2 - t) = phi(0) + phi(2) (invariant), (4.13) on "
          "[2, 4], phi(4) = phi0 for the natural solution",
          "[biped][periodic]") {
  PeriodicGait g = find_periodic_gait(1.0, 1.0, 2.0);
  g.phi0 = 0.4;
  const Eigen::VectorXd t = grid(0, 4, 41);
  const auto s = sample(g, t);
  const double p0 = s.angles(0, 2), p2 = s.angles(20, 2);
  CHECK(std::abs(p2 - p0 - g.delta_phi) < 1e-13);
  for (int j = 0; j <= 20; ++j) {
    CHECK(std::abs(s.angles(j, 2) + s.angles(20 - j, 2) - p0 - p2) < 1e-12);
    CHECK(std::abs(s.angles(20 + j, 2) - (p2 + p0 - s.angles(j, 2))) < 1e-12);  // (4.13)
    CHECK(std::abs(s.angles(20 + j, 0) - s.angles(j, 0)) < 1e-12);  // θ(τ + 2) = θ(τ)
    CHECK(std::abs(s.angles(20 + j, 1) + s.angles(j, 1)) < 1e-12);  // ψ(τ + 2) = −ψ(τ)
  }
  CHECK(std::abs(s.angles(40, 2) - 0.4) < 1e-12);
  // (4.12)/(4.13) continuation is consistent: φ(4) = φ0 exactly
  CHECK(std::abs(phi_approx(4.0 - 1e-15, 1, 1, 2, 0.4) - 0.4) < 1e-13);
}

TEST_CASE("biped exactly integrable cases (section 9): stepping in place n0 = 0 and plane pitch "
          "n1 = 0 psi = 0 against closed forms",
          "[biped][reduced]") {
  const Eigen::VectorXd t = grid(0, 2, 21);
  {
    const ReducedParams p{0.0, 1.3, 2.5, 0.0, 0.01, 0.0};
    const double th0 = 0.3, ps0 = 0.2;
    const auto s = integrate_reduced(p, th0, ps0, 0.0, t);
    for (Eigen::Index j = 0; j < t.size(); ++j) {
      const double x = t[j];
      CHECK(std::abs(s.angles(j, 0) - th0) < 1e-15);
      CHECK(std::abs(s.angles(j, 1) - (ps0 + 0.5 * 1.3 * x * (x - 2))) < 2e-15);
      CHECK(std::abs(s.angles(j, 2) - 1.3 * 1.5 * std::sin(th0) * (0.5 * x * x - x)) < 1e-14);
    }
  }
  {
    const ReducedParams p{0.9, 0.0, 2.0, 0.0, 0.05, 0.0};
    const auto s = integrate_reduced(p, 0.1, 0.0, 0.0, t);
    for (Eigen::Index j = 0; j < t.size(); ++j) {
      const double x = t[j];
      const double th = 0.1 + 0.9 * (0.05 * x + x / 3 + x * x * x / 6 - x * x / 2);
      CHECK(std::abs(s.angles(j, 0) - th) < 1e-15);
      CHECK(s.angles(j, 1) == 0.0);
    }
  }
}

TEST_CASE("biped bad input: non-finite parameters, K0 <= 0, theta reaching pi/2 (NumericalError "
          "naming tau), Newton failure reporting its residual",
          "[biped][errors]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(find_periodic_gait(nan, 1, 2), InvalidArgument);
  CHECK_THROWS_AS(find_periodic_gait(1, std::numeric_limits<double>::infinity(), 2),
                  InvalidArgument);
  CHECK_THROWS_AS(find_periodic_gait(1, 1, 0), InvalidArgument);
  CHECK_THROWS_AS(find_periodic_gait(1, 1, -2), InvalidArgument);
  CHECK_THROWS_AS(find_periodic_gait(1, 1, 2, 2.0), InvalidArgument);
  CHECK_THROWS_AS(integrate_reduced(ReducedParams{1, 1, 2, 0, nan, 0}, 0, 0, 0, grid(0, 1, 2)),
                  InvalidArgument);
  CHECK_THROWS_AS(delta_l(nan), InvalidArgument);
  CHECK_THROWS_AS(phi_approx(1.0, 1, 1, 0), InvalidArgument);

  const ReducedParams p{1, 1, 2, 0, 0, 0};
  CHECK_THROWS_WITH(reduced_rhs(0.75, Eigen::Vector3d(1.5707963267948966, 0, 0), p),
                    Catch::Contains("θ reached ±π/2 at τ = 0.75"));
  CHECK_THROWS_AS(reduced_rhs(0.75, Eigen::Vector3d(-2.0, 0, 0), p), NumericalError);
  // the pitch runs through the pole: θ = n0 (l_y0 τ + ...) reaches π/2 near τ ≈ 0.07
  const ReducedParams steep{20.0, 0.0, 2.0, 0.0, 1.0, 0.0};
  CHECK_THROWS_WITH(integrate_reduced(steep, 0, 0, 0, grid(0, 1, 3)),
                    Catch::Contains("θ reached ±π/2 near τ = 0.0"));
  CHECK_THROWS_WITH(walker_test::cvode_reduced(steep, Eigen::Vector3d::Zero(), grid(0, 1, 3),
                                               1e-10, 1e-12),
                    Catch::Contains("θ reached ±π/2 at τ = "));

  PeriodicOptions o;
  o.max_iterations = 1;
  o.ly0_guess = 0.5;
  o.psi0_guess = 0.3;
  try {
    (void)find_periodic_gait(1, 1, 2, 0, o);
    FAIL("no exception");
  } catch (const SolverError& e) {
    const std::string w = e.what();
    CHECK_THAT(w, Catch::Contains("did not converge in 1 iterations"));
    CHECK_THAT(w, Catch::Contains("residual"));
  }
  PeriodicOptions bad;
  bad.tolerance = 0;
  CHECK_THROWS_AS(find_periodic_gait(1, 1, 2, 0, bad), InvalidArgument);
}
