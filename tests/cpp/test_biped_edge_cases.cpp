// Numerical edge cases of the reduced biped model (4.7) with their stated behaviour:
// θ driven to ±π/2 (the Euler-angle singularity). integrate_reduced / find_periodic_gait
// either return finite, accurate angles (the axis form is regular) or raise NumericalError
// naming θ and τ — never NaN.
#include "catch.hpp"

#include <walker/biped.hpp>

#include <Eigen/Core>

#include <cmath>
#include <string>

using namespace walker::biped;

namespace {

constexpr double kEdgeHalfPi = 1.5707963267948966192313216916398;

// n1 = 0, l_z = 0, ψ0 = 0: ψ ≡ 0 and θ(τ) = θ0 + n0 ∫0^τ l_y with l_y = l_y⁰ + 1/3 − τ + τ²/2
// on [0, 2] (4.5): θ(τ) = θ0 + n0 ((l_y⁰ + 1/3) τ − τ²/2 + τ³/6) (closed form of (4.7)).
double edge_biped_theta(double theta0, double n0, double ly0, double tau) {
  return theta0 + n0 * ((ly0 + 1.0 / 3.0) * tau - tau * tau / 2 + tau * tau * tau / 6);
}

bool edge_biped_contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// the turning point of θ for l_y⁰ = 0: l_y(τ1) = 0, τ1 = 1 − 1/√3
const double kEdgeTau1 = 1.0 - 1.0 / std::sqrt(3.0);

}  // namespace

TEST_CASE("biped edge: an axis that comes within 1e-9 of the pole (theta_max = pi/2 - 1e-9) and "
          "turns back is integrated, theta finite and equal to the closed form to 1e-12") {
  const double n0 = 1.0, gap = 1e-9;
  const double theta0 = kEdgeHalfPi - gap - (edge_biped_theta(0, n0, 0.0, kEdgeTau1));
  ReducedParams p;
  p.n0 = n0;
  p.n1 = 0;
  p.K0 = 1.3;
  Eigen::VectorXd taus(5);
  taus << 0.1, 0.3, kEdgeTau1, 0.6, 2.0;
  const ReducedTrajectory tr = integrate_reduced(p, theta0, 0.0, 0.25, taus);
  REQUIRE(tr.angles.allFinite());
  for (Eigen::Index j = 0; j < taus.size(); ++j) {
    INFO("tau = " << taus[j]);
    CHECK(std::abs(tr.angles(j, 0) - edge_biped_theta(theta0, n0, 0.0, taus[j])) <= 1e-12);
    CHECK(std::abs(tr.angles(j, 1)) <= 1e-15);  // ψ ≡ 0
  }
  CHECK(tr.angles(2, 0) < kEdgeHalfPi);
  CHECK(std::abs(tr.angles(2, 0) - (kEdgeHalfPi - gap)) <= 1e-12);
}

TEST_CASE("biped edge: an axis driven through the pole (theta_max = pi/2 + 1e-3) raises "
          "NumericalError naming theta and tau, not NaN") {
  const double n0 = 1.0;
  const double theta0 = kEdgeHalfPi + 1e-3 - edge_biped_theta(0, n0, 0.0, kEdgeTau1);
  ReducedParams p;
  p.n0 = n0;
  p.K0 = 1.0;
  // the closed form crosses π/2 before τ1
  REQUIRE(edge_biped_theta(theta0, n0, 0.0, kEdgeTau1) > kEdgeHalfPi);
  try {
    (void)integrate_reduced(p, theta0, 0.0, 0.0, Eigen::VectorXd::LinSpaced(21, 0.0, 2.0));
    FAIL("expected NumericalError");
  } catch (const walker::NumericalError& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(edge_biped_contains(msg, "θ reached ±π/2"));
    CHECK(edge_biped_contains(msg, "τ = "));
    CHECK(edge_biped_contains(msg, "(θ = "));
  }
  // the right-hand side itself at θ = π/2 − 1e-15 (cos θ < 1e-14)
  try {
    (void)reduced_rhs(0.5, Eigen::Vector3d(kEdgeHalfPi - 1e-15, 0.0, 0.0), p);
    FAIL("expected NumericalError");
  } catch (const walker::NumericalError& e) {
    CHECK(edge_biped_contains(e.what(), "τ = 0.5"));
    CHECK(edge_biped_contains(e.what(), "θ = 1.57079632679489"));
  }
  // phi_rate exactly at the pole e = (1, 0, 0)
  try {
    (void)phi_rate(0.25, Eigen::Vector3d(1.0, 0.0, 0.0), p);
    FAIL("expected NumericalError");
  } catch (const walker::NumericalError& e) {
    CHECK(edge_biped_contains(e.what(), "τ = 0.25"));
    CHECK(edge_biped_contains(e.what(), "θ = 1.5707963267948966"));
  }
  // a start at the pole is bad input, named
  CHECK_THROWS_AS(integrate_reduced(p, kEdgeHalfPi, 0.0, 0.0, Eigen::VectorXd::Ones(1)),
                  walker::InvalidArgument);
  CHECK_THROWS_WITH(integrate_reduced(p, -kEdgeHalfPi, 0.0, 0.0, Eigen::VectorXd::Ones(1)),
                    Catch::Contains("'theta0'"));
}

TEST_CASE("biped edge: find_periodic_gait with parameters whose axis meets the pole raises "
          "NumericalError naming theta and tau (Newton and the paper's fixed point)") {
  struct Case {
    double n0, n1, K0, theta0;
    PeriodicMethod method;
  };
  for (const Case& c : {Case{5.0, 5.0, 1.0, 1.0, PeriodicMethod::Newton},
                        Case{3.0, 0.5, 1.0, 1.4, PeriodicMethod::FixedPoint}}) {
    PeriodicOptions o;
    o.method = c.method;
    INFO("n0 = " << c.n0 << ", n1 = " << c.n1 << ", theta0 = " << c.theta0);
    try {
      const PeriodicGait g = find_periodic_gait(c.n0, c.n1, c.K0, c.theta0, o);
      FAIL("expected NumericalError, got l_y0 = " << g.ly0() << ", psi0 = " << g.psi0);
    } catch (const walker::NumericalError& e) {
      const std::string msg = e.what();
      INFO(msg);
      CHECK(edge_biped_contains(msg, "θ reached ±π/2"));
      CHECK(edge_biped_contains(msg, "τ = "));
      CHECK(edge_biped_contains(msg, "(θ = "));
    }
  }
  // the same θ0 = 1.4 with Newton has a regular periodic solution: finite, tiny residual
  const PeriodicGait g = find_periodic_gait(3.0, 0.5, 1.0, 1.4);
  CHECK(std::isfinite(g.ly0()));
  CHECK(std::isfinite(g.psi0));
  CHECK(std::isfinite(g.delta_phi));
  CHECK(g.residual <= 1e-12);
}

TEST_CASE("biped edge: standing_still_momentum (3.1) with a non-finite argument raises naming it, "
          "and an overflowing L(t) raises NumericalError") {
  // regression (the hypothesis fuzz profile): t = NaN returned L = (nan, nan, nan)
  using walker::biped::Body;
  const Body body = Body::symmetric(70, 9.81, 10, 4);
  const Eigen::Vector3d r0(0.1, 0, 1), foot(0, 0, 0), L0(0, 0, 0);
  const double nan = std::nan("");
  CHECK_THROWS_WITH(walker::biped::standing_still_momentum(body, r0, foot, L0, nan),
                    Catch::Contains("argument 't': is not finite"));
  CHECK_THROWS_WITH(walker::biped::standing_still_momentum(body, Eigen::Vector3d(nan, 0, 1), foot, L0, 1.0),
                    Catch::Contains("argument 'r0'"));
  CHECK_THROWS_AS(walker::biped::standing_still_momentum(body, r0, foot, L0, 1e308),
                  walker::NumericalError);
  // closed form: L(1) = (r0 - foot) x P, P = (0, 0, -M g)
  const Eigen::Vector3d L = walker::biped::standing_still_momentum(body, r0, foot, L0, 1.0);
  CHECK(L.isApprox(r0.cross(Eigen::Vector3d(0, 0, -70 * 9.81))));
}

TEST_CASE("biped edge: dimensionless_parameters of finite but huge GaitPhysical values raise "
          "NumericalError instead of returning n0 = inf") {
  // regression (the hypothesis fuzz profile): V = 1.7e308 gave n0 = inf
  walker::biped::GaitPhysical g{700, 1.7e308, 1.2, 0.1, 70, 4};
  CHECK_THROWS_AS(walker::biped::dimensionless_parameters(g), walker::NumericalError);
  g.V = 1.0;
  g.A = 1e-300;
  g.C = 1e300;  // K0 = A / C underflows to 0
  CHECK_THROWS_WITH(walker::biped::dimensionless_parameters(g), Catch::Contains("K0 = 0"));
  g = {700, 1.0, 1.2, 0.1, 70, 4};  // closed form n0 = P V T0^3 / A, T0 = T / 4
  CHECK(walker::biped::dimensionless_parameters(g).n0 == Approx(700 * 0.3 * 0.3 * 0.3 / 70));
}

TEST_CASE("biped edge: floquet_multipliers of a badly scaled monodromy (entries 1e-38 next to -10) "
          "equal the closed form 0, 1.5e +- i sqrt(10e) to O(e) (numpy's balanced eigvals agree)") {
  // regression (the hypothesis fuzz profile): unbalanced, Eigen's EigenSolver returned
  // the real pair +-9.1e-8 for +-3.43e-19 i
  const double e = 1.1754943508222875e-38;
  Eigen::Matrix3d A;
  A << e, e, e, e, e, e, e, -10, e;
  // char. polynomial λ (λ² - 3e λ + e² + 10 e) (trace 3e, principal 2x2 minors 0, 0, e² + 10e,
  // det 0): λ = 0 and 1.5 e ± i sqrt(10 e + e² - 2.25 e²)
  const double c2 = 10 * e;
  const Eigen::Vector3cd z = walker::biped::floquet_multipliers(A);
  int pair = 0;
  for (int i = 0; i < 3; ++i) {
    if (z[i].imag() != 0) {
      ++pair;
      CHECK(std::abs(std::abs(z[i].imag()) - std::sqrt(c2)) <= 1e-12 * std::sqrt(c2));
      CHECK(std::abs(z[i].real()) <= 1e-30);
    } else {
      CHECK(std::abs(z[i]) <= 1e-30);
    }
  }
  CHECK(pair == 2);
}
