// CVODE linkage smoke test: a 2-state linear ODE against its closed form.
#include <Eigen/Core>
#include <cmath>

#include "catch.hpp"
#include "walker/ode/linear.hpp"

TEST_CASE("solve_linear: damped oscillator against the closed-form solution") {
  // x'' + 2 zeta w x' + w^2 x = 0, x(0) = 1, x'(0) = 0, underdamped.
  const double w = 3.0, zeta = 0.1;
  Eigen::Matrix2d A;
  A << 0, 1, -w * w, -2 * zeta * w;
  const Eigen::Vector2d y0(1.0, 0.0);
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(41, 0.0, 4.0);
  walker::ode::LinearOdeOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  const auto traj = walker::ode::solve_linear(A, y0, t, opt);
  const double wd = w * std::sqrt(1 - zeta * zeta);
  double max_err = 0;
  for (Eigen::Index j = 0; j < t.size(); ++j) {
    const double s = t(j);
    const double x = std::exp(-zeta * w * s) * (std::cos(wd * s) + zeta * w / wd * std::sin(wd * s));
    max_err = std::max(max_err, std::abs(traj.y(j, 0) - x));
  }
  CHECK(max_err < 1e-7);
  CHECK(traj.steps > 10);
  CHECK(traj.jac_evals >= 1);
}

TEST_CASE("solve_linear: exponential decay against exp(-t) at the final time") {
  Eigen::Matrix2d A;
  A << -1, 0, 0, -50;  // mildly stiff
  const auto traj = walker::ode::solve_linear(A, Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 2));
  CHECK(traj.y(1, 0) == Approx(std::exp(-2.0)).epsilon(1e-6));
  CHECK(std::abs(traj.y(1, 1)) < 1e-8);
}

TEST_CASE("solve_linear: bad input raises InvalidArgument naming the argument") {
  Eigen::Matrix2d A = Eigen::Matrix2d::Identity();
  Eigen::Vector2d y0(1, 0);
  Eigen::Vector3d t(0, 1, 2);
  REQUIRE_THROWS_AS(walker::ode::solve_linear(Eigen::MatrixXd(2, 3), y0, t), walker::DimensionError);
  REQUIRE_THROWS_AS(walker::ode::solve_linear(A, Eigen::Vector3d(1, 2, 3), t), walker::DimensionError);
  Eigen::Vector2d ynan(std::nan(""), 0);
  REQUIRE_THROWS_AS(walker::ode::solve_linear(A, ynan, t), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(walker::ode::solve_linear(A, y0, Eigen::Vector3d(0, 2, 1)),
                      Catch::Contains("'times'") && Catch::Contains("strictly increasing"));
  walker::ode::LinearOdeOptions bad;
  bad.rtol = -1;
  REQUIRE_THROWS_WITH(walker::ode::solve_linear(A, y0, t, bad), Catch::Contains("'rtol'"));
}

TEST_CASE("solve_linear: exhausted step budget becomes a SolverError with CVODE's flag name") {
  Eigen::Matrix2d A;
  A << 0, 1, -1e4, 0;  // fast oscillation: 5 steps cannot reach t = 10
  walker::ode::LinearOdeOptions opt;
  opt.max_steps = 5;
  try {
    walker::ode::solve_linear(A, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 10), opt);
    FAIL("expected SolverError");
  } catch (const walker::SolverError& e) {
    CHECK(e.flag_name() == "CV_TOO_MUCH_WORK");
    CHECK(std::string(e.what()).find("CV_TOO_MUCH_WORK") != std::string::npos);
  }
}
