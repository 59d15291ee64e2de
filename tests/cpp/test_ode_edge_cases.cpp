// Numerical edge cases of walker::ode with their stated behaviour: CVODE given an
// impossible tolerance (rtol = 1e-300, atol = 0, rtol below machine epsilon) — a clear
// InvalidArgument / SolverError naming the option, never a hang (integrator.hpp header).
#include "catch.hpp"

#include <walker/ode/integrator.hpp>
#include <walker/ode/linear.hpp>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <string>

using walker::ode::Integrator;
using walker::ode::IntegratorOptions;

namespace {

using EdgeVec = Eigen::VectorXd;
using EdgeCRef = Eigen::Ref<const Eigen::VectorXd>;

// y'' = -y, y(0) = 1, y'(0) = 0: y = cos t (closed form)
Integrator edge_ode_oscillator(const IntegratorOptions& o) {
  Integrator I(2, [](double, EdgeCRef y, Eigen::Ref<EdgeVec> dy) { dy << y[1], -y[0]; }, o);
  I.set_jacobian([](double, EdgeCRef, Eigen::Ref<Eigen::MatrixXd> J) { J << 0, 1, -1, 0; });
  return I;
}

bool edge_ode_contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("ode edge: rtol = 1e-300 with atol = 0, atol = 0 alone, rtol = 0, negative or NaN "
          "tolerances raise InvalidArgument naming the option") {
  auto expect = [](IntegratorOptions o, const char* name) {
    try {
      (void)edge_ode_oscillator(o);
      FAIL("expected InvalidArgument for " << name);
    } catch (const walker::InvalidArgument& e) {
      INFO(e.what());
      CHECK(edge_ode_contains(e.what(), std::string("'") + name + "'"));
    }
  };
  IntegratorOptions o;
  o.rtol = 1e-300;
  o.atol = 0;
  expect(o, "atol");
  o = {};
  o.atol = 0;
  expect(o, "atol");
  o = {};
  o.rtol = 0;
  expect(o, "rtol");
  o = {};
  o.rtol = -1e-8;
  expect(o, "rtol");
  o = {};
  o.rtol = std::numeric_limits<double>::quiet_NaN();
  expect(o, "rtol");
  o = {};
  o.atol_vector = EdgeVec::Constant(2, 1e-10);
  o.atol_vector[1] = 0;
  expect(o, "atol_vector");
  // solve_linear has its own check with the same contract
  walker::ode::LinearOdeOptions lo;
  lo.atol = 0;
  try {
    (void)walker::ode::solve_linear(Eigen::Matrix2d::Identity(), EdgeVec::Ones(2),
                                    EdgeVec::LinSpaced(2, 0.0, 1.0), lo);
    FAIL("expected InvalidArgument");
  } catch (const walker::InvalidArgument& e) {
    CHECK(edge_ode_contains(e.what(), "'atol'"));
  }
}

TEST_CASE("ode edge: rtol = 1e-300 and atol = 1e-300 stop at once with SolverError "
          "CV_TOO_MUCH_ACC naming 'rtol' and 'atol' with their values (no hang)") {
  for (double rtol : {1e-300, 1e-30, 1e-17}) {
    IntegratorOptions o;
    o.rtol = rtol;
    o.atol = 1e-300;
    INFO("rtol = " << rtol);
    try {
      (void)edge_ode_oscillator(o).solve(0.0, EdgeVec::Unit(2, 0), EdgeVec::LinSpaced(3, 0.0, 1.0));
      FAIL("expected SolverError");
    } catch (const walker::SolverError& e) {
      const std::string msg = e.what();
      INFO(msg);
      CHECK(e.flag_name() == "CV_TOO_MUCH_ACC");
      CHECK(edge_ode_contains(msg, "'rtol'"));
      CHECK(edge_ode_contains(msg, "'atol' = 1e-300"));
      CHECK(edge_ode_contains(msg, "raise rtol or atol"));
    }
  }
  // per-component tolerances: the message names atol_vector and its smallest entry
  IntegratorOptions o;
  o.rtol = 1e-300;
  o.atol_vector = EdgeVec::Constant(2, 1e-300);
  try {
    (void)edge_ode_oscillator(o).solve(0.0, EdgeVec::Unit(2, 0), EdgeVec::LinSpaced(3, 0.0, 1.0));
    FAIL("expected SolverError");
  } catch (const walker::SolverError& e) {
    CHECK(e.flag_name() == "CV_TOO_MUCH_ACC");
    CHECK(edge_ode_contains(e.what(), "'atol_vector' (min 1e-300)"));
  }
}

TEST_CASE("ode edge: rtol below machine epsilon with a usable atol is accepted and acts as the "
          "absolute test: cos t to ~1e-9 (closed form)") {
  for (double rtol : {1e-300, 1e-20, 0.5 * std::numeric_limits<double>::epsilon()}) {
    IntegratorOptions o;
    o.rtol = rtol;
    o.atol = 1e-11;
    INFO("rtol = " << rtol);
    const auto s = edge_ode_oscillator(o).solve(0.0, EdgeVec::Unit(2, 0), EdgeVec::LinSpaced(11, 0.0, 10.0));
    REQUIRE(s.y.rows() == 11);
    double err = 0;
    for (Eigen::Index j = 0; j < 11; ++j) err = std::max(err, std::abs(s.y(j, 0) - std::cos(s.t[j])));
    CHECK(err <= 1e-8);
    CHECK(s.stats.steps < 100000);  // finished well within max_steps
  }
}
