// Tests of walker/ode/integrator.hpp: CVODE (BDF and Adams) against closed forms, event
// location with restarts, the graze / double-crossing monitor, breakpoints, statistics and
// every error path.
#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "catch.hpp"
#include "walker/ode/integrator.hpp"

using walker::ode::Event;
using walker::ode::EventAction;
using walker::ode::Integrator;
using walker::ode::IntegratorOptions;
using walker::ode::Method;
using Vec = Eigen::VectorXd;
using CRef = const Eigen::Ref<const Eigen::VectorXd>&;

namespace {

Integrator linear_integrator(const Eigen::MatrixXd& A, IntegratorOptions o, bool jacobian) {
  Integrator I(A.rows(), [A](double, CRef y, Eigen::Ref<Vec> dy) { dy.noalias() = A * y; },
               std::move(o));
  if (jacobian)
    I.set_jacobian([A](double, CRef, Eigen::Ref<Eigen::MatrixXd> J) { J = A; });
  return I;
}

/// h'' = -g as y = (h, v).
Integrator falling_ball(double g, IntegratorOptions o = {}) {
  Integrator I(2, [g](double, CRef y, Eigen::Ref<Vec> dy) { dy << y[1], -g; }, std::move(o));
  I.set_jacobian([](double, CRef, Eigen::Ref<Eigen::MatrixXd> J) { J << 0, 1, 0, 0; });
  return I;
}

/// y' = 0 (CVODE takes very long steps), events g_i(t) from the callback.
Integrator still(int m, walker::ode::EventFunction g, IntegratorOptions o = {}) {
  Integrator I(1, [](double, CRef, Eigen::Ref<Vec> dy) { dy.setZero(); }, std::move(o));
  I.set_events(m, std::move(g));
  return I;
}

}  // namespace

TEST_CASE("integrator: linear systems against the matrix exponential (closed form), BDF and "
          "Adams, analytic and difference-quotient Jacobians", "[ode][integrator]") {
  std::mt19937 gen(7);
  std::normal_distribution<double> N;
  for (int n : {2, 5, 12}) {
    Eigen::MatrixXd X(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) X(i, j) = N(gen);
    // eigenvalues with real parts in [-6, -0.5]: a decaying, mildly stiff system
    const Eigen::MatrixXd A = X - X.transpose() - (X * X.transpose() / n + 0.5 * Eigen::MatrixXd::Identity(n, n));
    Vec y0(n);
    for (int i = 0; i < n; ++i) y0[i] = N(gen);
    const Vec times = Vec::LinSpaced(11, 0.0, 2.0);
    for (Method m : {Method::BDF, Method::Adams})
      for (bool jac : {true, false}) {
        IntegratorOptions o;
        o.method = m;
        o.rtol = 1e-10;
        o.atol = 1e-12;
        const auto s = linear_integrator(A, o, jac).solve(0.0, y0, times);
        REQUIRE(s.y.rows() == times.size());
        double err = 0;
        for (Eigen::Index j = 0; j < times.size(); ++j) {
          const Vec exact = (A * times[j]).exp() * y0;
          err = std::max(err, (s.y.row(j).transpose() - exact).lpNorm<Eigen::Infinity>() /
                                  std::max(1.0, exact.lpNorm<Eigen::Infinity>()));
        }
        INFO("n = " << n << ", method " << (m == Method::BDF ? "BDF" : "Adams") << ", jac "
                    << jac);
        CHECK(err < 1e-7);
        CHECK(s.stats.steps > 0);
        CHECK(s.stats.rhs_evals >= s.stats.steps);
        if (jac && m == Method::BDF) CHECK(s.stats.jac_evals >= 1);
        CHECK(s.stats.last_order >= 1);
        CHECK(s.t_final == 2.0);
        CHECK((s.y_final - s.y.row(10).transpose()).norm() == 0.0);
        CHECK(s.num_event_functions == 0);  // no set_events()
      }
  }
}

TEST_CASE("integrator: output comes from the interpolant — the steps do not depend on the "
          "number of output times (invariant)", "[ode][integrator]") {
  Eigen::Matrix2d A;
  A << 0, 1, -9, -0.3;
  IntegratorOptions o;
  o.rtol = 1e-9;
  const auto I = linear_integrator(A, o, true);
  const auto few = I.solve(0.0, Vec::Ones(2), Vec::LinSpaced(2, 0.0, 5.0));
  const auto many = I.solve(0.0, Vec::Ones(2), Vec::LinSpaced(2001, 0.0, 5.0));
  CHECK(few.stats.steps == many.stats.steps);
  CHECK((few.y_final - many.y_final).norm() == 0.0);
}

TEST_CASE("integrator: Robertson's stiff kinetics — BDF at rtol 1e-6 against a rtol 1e-12 "
          "reference, mass conserved (invariant)", "[ode][integrator]") {
  auto rhs = [](double, CRef y, Eigen::Ref<Vec> dy) {
    dy[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
    dy[2] = 3e7 * y[1] * y[1];
    dy[1] = -dy[0] - dy[2];
  };
  auto jac = [](double, CRef y, Eigen::Ref<Eigen::MatrixXd> J) {
    J << -0.04, 1e4 * y[2], 1e4 * y[1], 0.04, -1e4 * y[2] - 6e7 * y[1], -1e4 * y[1], 0,
        6e7 * y[1], 0;
  };
  const Vec times = (Vec(6) << 0.4, 4, 40, 400, 4e3, 4e4).finished();
  const Vec y0 = Vec::Unit(3, 0);
  IntegratorOptions ref_o;
  ref_o.rtol = 1e-12;
  ref_o.atol_vector = (Vec(3) << 1e-20, 1e-24, 1e-18).finished();
  ref_o.max_steps = 1000000;
  Integrator ref(3, rhs, ref_o);
  ref.set_jacobian(jac);
  const auto R = ref.solve(0.0, y0, times);
  IntegratorOptions o;
  o.rtol = 1e-6;
  o.atol_vector = (Vec(3) << 1e-8, 1e-14, 1e-6).finished();  // as SUNDIALS' cvRoberts_dns
  Integrator I(3, rhs, o);
  I.set_jacobian(jac);
  const auto S = I.solve(0.0, y0, times);
  for (Eigen::Index j = 0; j < times.size(); ++j) {
    INFO("t = " << times[j]);
    for (int c = 0; c < 3; ++c)
      CHECK(std::abs(S.y(j, c) - R.y(j, c)) <= 1e-4 * std::abs(R.y(j, c)) + 10 * o.atol_vector[c]);
    CHECK(std::abs(R.y.row(j).sum() - 1.0) < 1e-12);
  }
  // the stiff solver's step count stays modest over 5 decades of time
  CHECK(S.stats.steps < 1000);
  // published values at t = 0.4 (Hairer & Wanner; SUNDIALS cvRoberts_dns output)
  CHECK(R.y(0, 0) == Approx(9.851712e-01).epsilon(2e-6));
  CHECK(R.y(0, 1) == Approx(3.386380e-05).epsilon(1e-4));
}

TEST_CASE("integrator events: a bouncing ball — impact times against the closed form, one "
          "event per impact (no double firing at the restart)", "[ode][integrator][events]") {
  const double g = 9.81, h0 = 1.0, e = 0.8;
  IntegratorOptions o;
  o.rtol = 1e-11;
  o.atol = 1e-13;
  auto I = falling_ball(g, o);
  I.set_events(1, [](double, CRef y, Eigen::Ref<Vec> out) { out[0] = y[0]; }, {-1});
  const auto s = I.solve(0.0, Vec::Unit(2, 0) * h0, Vec::LinSpaced(2, 0.0, 4.0),
                         [e](const Event&, Eigen::Ref<Vec> y) {
                           y[0] = 0.0;
                           y[1] = -e * y[1];
                           return EventAction::Restart;
                         });
  // closed form: t_1 = sqrt(2h0/g), then intervals 2 e^k v_1 / g
  const double v1 = std::sqrt(2 * g * h0);
  std::vector<double> expect{v1 / g};
  for (int k = 1; expect.back() + 2 * std::pow(e, k) * v1 / g < 4.0; ++k)
    expect.push_back(expect.back() + 2 * std::pow(e, k) * v1 / g);
  REQUIRE(s.events.size() == expect.size());
  for (std::size_t i = 0; i < expect.size(); ++i) {
    CHECK(s.events[i].t == Approx(expect[i]).epsilon(1e-8));
    CHECK(s.events[i].functions == std::vector<int>{0});
    CHECK(s.events[i].directions == std::vector<int>{-1});
    CHECK(!s.events[i].by_monitor);
  }
  CHECK(s.stats.restarts == static_cast<long>(expect.size()));
  CHECK(!s.stopped_by_event);
}

TEST_CASE("integrator events: an event exactly at the restart time does not fire again "
          "(handler restarts without moving the state)", "[ode][integrator][events]") {
  // g = y = t - 1 crosses at t = 1; the handler restarts with g still 0 there.
  Integrator I(1, [](double, CRef, Eigen::Ref<Vec> dy) { dy[0] = 1.0; });
  I.set_events(1, [](double, CRef y, Eigen::Ref<Vec> out) { out[0] = y[0]; });
  int calls = 0;
  const auto s = I.solve(0.0, Vec::Constant(1, -1.0), Vec::LinSpaced(3, 0.0, 3.0),
                         [&](const Event&, Eigen::Ref<Vec> y) {
                           ++calls;
                           y[0] = 0.0;  // exactly on the surface
                           return EventAction::Restart;
                         });
  CHECK(calls == 1);
  REQUIRE(s.events.size() == 1);
  CHECK(s.events[0].t == Approx(1.0).epsilon(1e-10));
  CHECK(s.y(2, 0) == Approx(2.0).epsilon(1e-9));
}

TEST_CASE("integrator events: several crossings inside one step are reported in time order",
          "[ode][integrator][events]") {
  const std::vector<double> roots{0.7, 0.2, 0.5, 0.35};
  auto I = still(4, [roots](double t, CRef, Eigen::Ref<Vec> g) {
    for (int i = 0; i < 4; ++i) g[i] = t - roots[static_cast<std::size_t>(i)];
  });
  const auto s = I.solve(0.0, Vec::Zero(1), Vec::LinSpaced(2, 0.0, 1.0));
  REQUIRE(s.events.size() == 4);
  CHECK(s.num_event_functions == 4);  // set_events' m, whichever functions fired
  const std::vector<int> order{1, 3, 2, 0};
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(s.events[k].functions == std::vector<int>{order[k]});
    CHECK(s.events[k].t == Approx(roots[static_cast<std::size_t>(order[k])]).epsilon(1e-12));
    CHECK(s.events[k].directions == std::vector<int>{1});
  }
  CHECK(s.stats.steps < 20);  // a handful of long steps hold all four roots
}

TEST_CASE("integrator events: a double crossing inside one step is invisible to CVODE's sign "
          "test and found by the sample monitor, a graze shows in the minimum-value monitor",
          "[ode][integrator][events]") {
  // g0 = (t-1)^2 - 1e-4 (roots 0.99, 1.01), g1 = (t-2)^2 (touches 0 at t = 2)
  auto g = [](double t, CRef, Eigen::Ref<Vec> out) {
    out[0] = (t - 1) * (t - 1) - 1e-4;
    out[1] = (t - 2) * (t - 2);
  };
  const Vec times = Vec::LinSpaced(2, 0.0, 3.0);
  IntegratorOptions plain;
  plain.max_step = 0;  // y' = 0: CVODE takes steps far longer than the pair's 0.02 s
  const auto blind = still(2, g, plain).solve(0.0, Vec::Zero(1), times);
  CHECK(blind.events.empty());  // the documented limitation of a sign test
  CHECK(blind.num_event_functions == 2);
  IntegratorOptions mon;
  mon.event_samples = 400;
  const auto s = still(2, g, mon).solve(0.0, Vec::Zero(1), times);
  REQUIRE(s.events.size() == 2);
  CHECK(s.events[0].t == Approx(0.99).epsilon(1e-12));
  CHECK(s.events[0].directions == std::vector<int>{-1});
  CHECK(s.events[1].t == Approx(1.01).epsilon(1e-12));
  CHECK(s.events[1].directions == std::vector<int>{1});
  CHECK(s.events[0].by_monitor);
  REQUIRE(s.event_min_abs.size() == 2);
  CHECK(s.event_min_abs[1] < 1e-4);  // the graze at t = 2
  CHECK(s.event_min_time[1] == Approx(2.0).margin(1e-2));
}

TEST_CASE("integrator events: Stop ends the run at the event, outputs after it are dropped",
          "[ode][integrator][events]") {
  auto I = falling_ball(9.81);
  I.set_events(1, [](double, CRef y, Eigen::Ref<Vec> out) { out[0] = y[0]; }, {-1});
  const auto s = I.solve(0.0, Vec::Unit(2, 0), Vec::LinSpaced(11, 0.0, 1.0),
                         [](const Event&, Eigen::Ref<Vec>) { return EventAction::Stop; });
  const double t1 = std::sqrt(2 / 9.81);
  CHECK(s.stopped_by_event);
  CHECK(s.t_final == Approx(t1).epsilon(1e-7));
  CHECK(s.t.size() == 5);  // 0, 0.1, ..., 0.4 < t1 = 0.4515
  CHECK(std::abs(s.y_final[0]) < 1e-7);
  CHECK(s.y_final[1] == Approx(-9.81 * t1).epsilon(1e-7));
}

TEST_CASE("integrator: breakpoints — a step force at t = 1 integrates to the closed form, with "
          "one restart at the discontinuity", "[ode][integrator]") {
  // y' = -y + H(t - 1): y(t) = 1 - exp(-(t - 1)) for t >= 1, y(0) = 0
  Integrator I(1, [](double t, CRef y, Eigen::Ref<Vec> dy) { dy[0] = -y[0] + (t >= 1.0 ? 1.0 : 0.0); });
  IntegratorOptions o;
  const Vec times = Vec::LinSpaced(5, 0.0, 3.0);
  const auto s = I.solve(0.0, Vec::Zero(1), times, {}, {1.0});
  for (Eigen::Index j = 0; j < times.size(); ++j) {
    const double t = times[j];
    CHECK(s.y(j, 0) == Approx(t >= 1 ? 1 - std::exp(-(t - 1)) : 0.0).margin(1e-7));
  }
  CHECK(s.stats.restarts == 1);
}

TEST_CASE("integrator errors: NaN right-hand side, too much work, tolerance too small, a "
          "throwing callback, bad options and arguments", "[ode][integrator][errors]") {
  Integrator nan_rhs(2, [](double t, CRef y, Eigen::Ref<Vec> dy) {
    dy = -y;
    if (t > 0.5) dy[1] = std::numeric_limits<double>::quiet_NaN();
  });
  REQUIRE_THROWS_AS(nan_rhs.solve(0.0, Vec::Ones(2), Vec::LinSpaced(2, 0.0, 1.0)),
                    walker::NumericalError);
  REQUIRE_THROWS_WITH(nan_rhs.solve(0.0, Vec::Ones(2), Vec::LinSpaced(2, 0.0, 1.0)),
                      Catch::Contains("right-hand side is not finite") &&
                          Catch::Contains("component 1"));

  Eigen::Matrix2d A;
  A << 0, 1, -100, 0;
  IntegratorOptions few;
  few.max_steps = 5;
  try {
    linear_integrator(A, few, true).solve(0.0, Vec::Ones(2), Vec::LinSpaced(2, 0.0, 10.0));
    FAIL("expected SolverError");
  } catch (const walker::SolverError& e) {
    CHECK(e.flag_name() == "CV_TOO_MUCH_WORK");
    CHECK(e.flag() == CV_TOO_MUCH_WORK);
  }
  IntegratorOptions tiny;
  tiny.rtol = 1e-30;
  tiny.atol = 1e-300;
  try {
    linear_integrator(A, tiny, true).solve(0.0, Vec::Ones(2), Vec::LinSpaced(2, 0.0, 1.0));
    FAIL("expected SolverError");
  } catch (const walker::SolverError& e) {
    CHECK(e.flag_name() == "CV_TOO_MUCH_ACC");
    CHECK(std::string(e.what()).find("CV_TOO_MUCH_ACC") != std::string::npos);
  }
  Integrator throwing(1, [](double t, CRef, Eigen::Ref<Vec> dy) {
    if (t > 0.1) throw std::domain_error("model left its domain");
    dy[0] = 1;
  });
  REQUIRE_THROWS_AS(throwing.solve(0.0, Vec::Zero(1), Vec::LinSpaced(2, 0.0, 1.0)),
                    std::domain_error);

  IntegratorOptions bad;
  bad.rtol = -1;
  REQUIRE_THROWS_WITH(Integrator(1, [](double, CRef, Eigen::Ref<Vec>) {}, bad),
                      Catch::Contains("'rtol'"));
  bad = {};
  bad.atol_vector = Vec::Ones(3);
  REQUIRE_THROWS_AS(Integrator(2, [](double, CRef, Eigen::Ref<Vec>) {}, bad),
                    walker::DimensionError);
  bad = {};
  bad.max_order = 6;
  REQUIRE_THROWS_WITH(Integrator(1, [](double, CRef, Eigen::Ref<Vec>) {}, bad),
                      Catch::Contains("'max_order'"));
  Integrator ok(2, [](double, CRef y, Eigen::Ref<Vec> dy) { dy = -y; });
  REQUIRE_THROWS_AS(ok.solve(0.0, Vec::Ones(3), Vec::Ones(1)), walker::DimensionError);
  REQUIRE_THROWS_WITH(ok.solve(1.0, Vec::Ones(2), Vec::LinSpaced(2, 0.0, 2.0)),
                      Catch::Contains("before t0"));
  REQUIRE_THROWS_WITH(ok.solve(0.0, Vec::Ones(2), (Vec(2) << 1.0, 0.5).finished()),
                      Catch::Contains("non-decreasing"));
  REQUIRE_THROWS_WITH(ok.solve(0.0, Vec::Constant(2, std::nan("")), Vec::Ones(1)),
                      Catch::Contains("'y0'"));
  REQUIRE_THROWS_WITH(ok.set_events(1, [](double, CRef, Eigen::Ref<Vec>) {}, {2}),
                      Catch::Contains("'directions'"));
  // a handler that changes the state must say Restart
  ok.set_events(1, [](double t, CRef, Eigen::Ref<Vec> g) { g[0] = t - 0.5; });
  REQUIRE_THROWS_WITH(ok.solve(0.0, Vec::Ones(2), Vec::LinSpaced(2, 0.0, 1.0),
                               [](const Event&, Eigen::Ref<Vec> y) {
                                 y[0] = 3;
                                 return EventAction::Continue;
                               }),
                      Catch::Contains("return Restart"));
}

TEST_CASE("integrator: separate solves on separate threads give the serial results bit for "
          "bit (one SUNContext per solve)", "[ode][integrator][threads]") {
  Eigen::Matrix3d A;
  A << -1, 2, 0, -2, -1, 0, 0, 0, -30;
  IntegratorOptions o;
  o.rtol = 1e-9;
  const auto I = linear_integrator(A, o, true);
  const Vec times = Vec::LinSpaced(50, 0.0, 5.0);
  const auto serial = I.solve(0.0, Vec::Ones(3), times);
  std::vector<Eigen::MatrixXd> got(4);
  std::vector<std::thread> pool;
  for (int k = 0; k < 4; ++k)
    pool.emplace_back([&, k] { got[static_cast<std::size_t>(k)] = I.solve(0.0, Vec::Ones(3), times).y; });
  for (auto& th : pool) th.join();
  for (const auto& y : got) CHECK((y - serial.y).norm() == 0.0);
}
