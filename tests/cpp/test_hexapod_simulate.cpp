// Tests of walker/hexapod/simulate.hpp: transients of the small-motion model (1.6) and of the
// forced slow model (§4.2) against the energy identity, the characteristic roots, the matrix
// exponential of an independently assembled first-order matrix, the Tikhonov limit, the
// frequency response (§5.6, (3.8)), closed forms of the forcing profiles, and every error path.
#include "alloc_counter.hpp"
#include "catch.hpp"
#include "hexapod_model_util.hpp"

#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/fast_slow.hpp>
#include <walker/hexapod/frequency_response.hpp>
#include <walker/hexapod/isotropic_model.hpp>
#include <walker/hexapod/simulate.hpp>
#include <walker/hexapod/small_motion_model.hpp>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <sstream>
#include <vector>

using namespace walker_test;
using walker::hexapod::characteristic_roots;
using walker::hexapod::Forcing;
using walker::hexapod::Form;
using walker::hexapod::InitialState;
using walker::hexapod::SimulationOptions;
using walker::hexapod::SmallMotionModel;
using walker::hexapod::Transient;
using walker::ode::Method;

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using cd = std::complex<double>;
constexpr double kPi = 3.141592653589793238462643383279502884;

/// random_model_data() with the sensor and motor damping of every leg scaled by `damp`
/// (larger stability degree δ: shorter transients).
SmallMotionModel damped_model(unsigned seed, int N, double damp) {
  std::mt19937 g(seed);
  RandomModelSpec spec;
  spec.legs = N;
  ModelData d = random_model_data(g, spec);
  for (auto& leg : d.legs) {
    leg.B *= damp;
    leg.B0 *= damp;
  }
  return d.build();
}

/// The stiff family (2.1): C = λ²C¹, B = λB¹ with the same C¹, B¹ (same seed) for every λ;
/// B¹ scaled by `sensor_damping` (well-damped fast leg modes for values >~ 10).
SmallMotionModel stiff_model(unsigned seed, int N, double lambda, double sensor_damping = 1) {
  std::mt19937 g(seed);
  RandomModelSpec spec;
  spec.legs = N;
  spec.stiff = lambda;
  ModelData d = random_model_data(g, spec);
  for (auto& leg : d.legs) leg.B *= sensor_damping;
  return d.build();
}

/// Smallest damping ratio −Re w/|w| of the fast roots (2.4) (λ-independent).
double fast_damping_ratio(const SmallMotionModel& model, double k) {
  const auto fr = walker::hexapod::fast_reduced(model, k);
  double zeta = 1;
  for (Eigen::Index i = 0; i < fr.roots.size(); ++i)
    zeta = std::min(zeta, -fr.roots[i].real() / std::abs(fr.roots[i]));
  return zeta;
}

/// [[0, E], [−M⁻¹K, −M⁻¹D]] from the PAPER form (full-pivoting LU): an assembly independent of
/// first_order_system() (which uses the symmetric form).
Eigen::MatrixXd paper_first_order(const SmallMotionModel& model, double k) {
  const auto s = model.matrices(k, Form::Paper);
  const Eigen::Index n = s.M.rows();
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(s.M);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -lu.solve(s.K);
  A.bottomRightCorner(n, n) = -lu.solve(s.D);
  return A;
}

/// The rows of a Transient as first-order states x = (q, y, q', y').
Eigen::MatrixXd states(const Transient& tr) {
  Eigen::MatrixXd X(tr.t.size(), 2 * (6 + tr.y.cols()));
  X << tr.q, tr.y, tr.qdot, tr.ydot;
  return X;
}

Eigen::VectorXd state_vector(const InitialState& x0) {
  const Eigen::Index m = x0.y.size();
  Eigen::VectorXd x(2 * (6 + m));
  x << x0.q, x0.y, x0.qdot, x0.ydot;
  return x;
}

Eigen::VectorXd concat(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Eigen::VectorXd c(a.size() + b.size());
  c << a, b;
  return c;
}

Eigen::VectorXd random_vector(std::mt19937& g, Eigen::Index n, double scale) {
  std::normal_distribution<double> N;
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = scale * N(g);
  return v;
}

/// Least-squares fit X(t, c) ≈ C_c cos ωt + S_c sin ωt over rows [j0, end); returns the complex
/// amplitudes C − iS (so that X = Re[(C − iS) e^{iωt}]).
Eigen::VectorXcd fit_harmonic(const Eigen::VectorXd& t, const Eigen::MatrixXd& X, Eigen::Index j0,
                              double w) {
  const Eigen::Index m = t.size() - j0;
  Eigen::MatrixXd basis(m, 2);
  for (Eigen::Index j = 0; j < m; ++j) {
    basis(j, 0) = std::cos(w * t[j0 + j]);
    basis(j, 1) = std::sin(w * t[j0 + j]);
  }
  const Eigen::MatrixXd cs = basis.colPivHouseholderQr().solve(X.bottomRows(m));  // 2 × cols
  Eigen::VectorXcd a(X.cols());
  for (Eigen::Index c = 0; c < X.cols(); ++c) a[c] = cd(cs(0, c), -cs(1, c));
  return a;
}

/// Least-squares slope of y against x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

TEST_CASE("simulate energy invariant: at k = 0 without forcing E = 1/2 z'M_s z' + 1/2 z K_0 z "
          "never increases, balances the dissipation integral of z'D_s z' and decays by > 1e8 "
          "(random admissible models, N = 3 and 6)",
          "[hexapod][simulate]") {
  std::mt19937 g(2024);
  for (int N : {3, 6})
    for (int trial = 0; trial < 2; ++trial) {
      RandomModelSpec spec;
      spec.legs = N;
      const SmallMotionModel model = random_model(g, spec);
      const Eigen::Index n = model.dimension(), m = 3 * N;
      const double delta = characteristic_roots(model, 0).stability_degree;
      const double T = 12 / delta;  // E ~ exp(-2 δ t): exp(-24) at the end
      InitialState x0;
      x0.q = random_vector(g, 6, 0.01);
      x0.qdot = random_vector(g, 6, 0.01);
      x0.y = random_vector(g, m, 1e-3);
      x0.ydot = Eigen::VectorXd::Zero(m);
      // fine samples on [0, 5] for the balance, then coarse to T
      const Eigen::VectorXd times = concat(Eigen::VectorXd::LinSpaced(5001, 0, 5),
                                           Eigen::VectorXd::LinSpaced(2000, 5 + (T - 5) / 2000, T));
      SimulationOptions o;
      o.rtol = 1e-9;
      o.atol = 1e-14;
      const Transient tr = walker::hexapod::simulate(model, 0, times, x0, {}, o);
      REQUIRE(tr.t.size() == times.size());
      REQUIRE(tr.energy.size() == times.size());
      const Eigen::MatrixXd Ms = model.mass_matrix(Form::Symmetric);
      const Eigen::MatrixXd K0 = model.stiffness(Form::Symmetric).K0;
      const Eigen::MatrixXd Ds = model.damping_matrix(Form::Symmetric);
      const Eigen::VectorXd x = state_vector(x0);
      const double E0 = 0.5 * x.tail(n).dot(Ms * x.tail(n)) + 0.5 * x.head(n).dot(K0 * x.head(n));
      REQUIRE(tr.energy[0] == Approx(E0).epsilon(1e-13));
      double max_increase = -std::numeric_limits<double>::infinity();
      for (Eigen::Index j = 1; j < tr.energy.size(); ++j)
        max_increase = std::max(max_increase, (tr.energy[j] - tr.energy[j - 1]) / E0);
      // E(0) − E(t) = ∫ z'D_s z' dt on [0, 5] (trapezoid, dt = 1e-3)
      const Eigen::MatrixXd X = states(tr);
      double integral = 0, balance = 0, prev = 0;
      for (Eigen::Index j = 0; j <= 5000; ++j) {
        const Eigen::VectorXd v = X.row(j).tail(n).transpose();
        const double p = v.dot(Ds * v);
        if (j > 0) integral += 0.5 * (times[j] - times[j - 1]) * (p + prev);
        prev = p;
        balance = std::max(balance, std::abs(E0 - tr.energy[j] - integral) / E0);
      }
      const double decay = tr.energy[tr.energy.size() - 1] / E0;
      INFO("N = " << N << ", trial " << trial << ": delta = " << delta << " 1/s, T = " << T
                  << " s, max relative energy increase between samples " << max_increase
                  << ", dissipation-balance error " << balance << ", E(T)/E(0) = " << decay
                  << ", steps " << tr.stats.steps);
      CHECK(max_increase <= 1e-8);
      CHECK(balance <= 1e-4);
      CHECK(decay <= 1e-8);
      // F_i = C_i y_i
      for (Eigen::Index i = 0; i < N; ++i)
        CHECK((tr.F.middleCols<3>(3 * i).row(7).transpose() -
               model.legs()[static_cast<std::size_t>(i)].C * tr.y.middleCols<3>(3 * i).row(7).transpose())
                  .norm() <= 1e-12 * tr.F.row(7).norm());
    }
}

TEST_CASE("simulate decay rate of the free response equals the stability degree "
          "delta = -max Re z of characteristic_roots (k = 0 and k = 2, 2% relative)",
          "[hexapod][simulate]") {
  const SmallMotionModel model = damped_model(1, 6, 5);
  for (double k : {0.0, 2.0}) {
    const auto cr = characteristic_roots(model, k);
    REQUIRE(cr.stable);
    const Eigen::VectorXcd& z = cr.qep.values;  // real part descending
    const double delta = cr.stability_degree;
    double delta2 = delta;
    for (Eigen::Index i = 0; i < z.size() && delta2 <= delta * (1 + 1e-6); ++i) delta2 = -z[i].real();
    const double P = std::abs(z[0].imag()) > 0 ? 2 * kPi / std::abs(z[0].imag()) : 1 / delta;
    const double t1 = std::log(1e3) / (delta2 - delta);  // the next mode is 1e-3 down
    const int windows = 3, per = 400;
    const Eigen::VectorXd times =
        concat(Eigen::VectorXd::Zero(1),
               Eigen::VectorXd::LinSpaced(windows * per, t1, t1 + windows * P - P / per));
    InitialState x0;
    x0.q << 0.01, -0.02, 0.01, 0.02, 0.01, -0.01;
    SimulationOptions o;
    o.rtol = 1e-10;
    o.atol = 1e-18;
    const Transient tr = walker::hexapod::simulate(model, k, times, x0, {}, o);
    const Eigen::MatrixXd X = states(tr);
    std::vector<double> tw, logmax;
    for (int w = 0; w < windows; ++w) {
      double mx = 0;
      for (int j = 0; j < per; ++j) mx = std::max(mx, X.row(1 + w * per + j).norm());
      tw.push_back(t1 + w * P);
      logmax.push_back(std::log(mx));
    }
    const double fitted = -slope(tw, logmax);
    INFO("k = " << k << ": delta = " << delta << ", next " << delta2 << ", period " << P
                << " s, window start " << t1 << " s, fitted decay rate " << fitted
                << " (relative error " << (fitted - delta) / delta << "), steps "
                << tr.stats.steps);
    CHECK(std::abs(fitted - delta) <= 0.02 * delta);
  }
}

TEST_CASE("simulate free response equals expm of the first-order matrix assembled "
          "independently from the paper form (1e-7 relative), also Adams and difference-quotient "
          "Jacobians, and simulate_slow equals expm of the slow matrix of (2.10)",
          "[hexapod][simulate]") {
  std::mt19937 g(77);
  for (int N : {3, 6})
    for (double k : {0.0, 3.0}) {
      RandomModelSpec spec;
      spec.legs = N;
      const SmallMotionModel model = random_model(g, spec);
      const Eigen::Index n = model.dimension(), m = 3 * N;
      const Eigen::MatrixXd A = paper_first_order(model, k);
      const auto fo = walker::hexapod::first_order_system(model, k);
      CHECK(rel_diff(fo.A, A) <= 1e-11);
      {  // input: paper form (0, f) against symmetric form (−Σ L_i'f_i, f)
        const auto sp = model.matrices(k, Form::Paper);
        Eigen::MatrixXd Pp = Eigen::MatrixXd::Zero(n, m);
        Pp.bottomRows(m).setIdentity();
        Eigen::MatrixXd B = Eigen::MatrixXd::Zero(2 * n, m);
        B.bottomRows(n) = sp.M.fullPivLu().solve(Pp);
        CHECK(rel_diff(fo.B, B) <= 1e-11);
      }
      InitialState x0;
      x0.q = random_vector(g, 6, 0.01);
      x0.qdot = random_vector(g, 6, 0.01);
      x0.y = random_vector(g, m, 1e-3);
      x0.ydot = random_vector(g, m, 1e-3);
      const Eigen::VectorXd xs = state_vector(x0);
      Eigen::VectorXd times(5);
      times << 0, 0.3, 1, 2.5, 6;
      for (int variant = 0; variant < 3; ++variant) {
        SimulationOptions o;
        o.rtol = 1e-10;
        o.atol = 1e-14;
        if (variant == 1) o.analytic_jacobian = false;
        if (variant == 2) o.method = Method::Adams;
        const Transient tr = walker::hexapod::simulate(model, k, times, x0, {}, o);
        const Eigen::MatrixXd X = states(tr);
        double err = 0, scale = 0;
        for (Eigen::Index j = 0; j < times.size(); ++j) {
          const Eigen::VectorXd exact = (A * times[j]).exp() * xs;
          err = std::max(err, (X.row(j).transpose() - exact).norm());
          scale = std::max(scale, exact.norm());
        }
        INFO("N = " << N << ", k = " << k << ", variant " << variant
                    << " (0 BDF analytic J, 1 BDF difference quotients, 2 Adams): relative error "
                    << err / scale << ", steps " << tr.stats.steps << ", jac evals "
                    << tr.stats.jac_evals);
        CHECK(err <= 1e-7 * scale);
        if (variant == 0) CHECK(tr.stats.jac_evals >= 1);
      }
      // the forced slow model (2.10) as x = (q, q'), assembled from slow_reduced()
      const auto sr = walker::hexapod::slow_reduced(model, k);
      Eigen::MatrixXd As = Eigen::MatrixXd::Zero(12, 12);
      As.topRightCorner(6, 6).setIdentity();
      As.bottomLeftCorner(6, 6) = -sr.P.fullPivLu().solve(sr.Gq);
      As.bottomRightCorner(6, 6) = -sr.P.fullPivLu().solve(sr.Bq);
      SimulationOptions o;
      o.rtol = 1e-10;
      o.atol = 1e-14;
      const auto sl = walker::hexapod::simulate_slow(model, k, times, x0.q, x0.qdot, {}, o);
      Eigen::VectorXd x12(12);
      x12 << x0.q, x0.qdot;
      double err = 0, scale = 0;
      for (Eigen::Index j = 0; j < times.size(); ++j) {
        const Eigen::VectorXd exact = (As * times[j]).exp() * x12;
        Eigen::VectorXd got(12);
        got << sl.q.row(j).transpose(), sl.qdot.row(j).transpose();
        err = std::max(err, (got - exact).norm());
        scale = std::max(scale, exact.norm());
      }
      INFO("slow model, N = " << N << ", k = " << k << ": relative error " << err / scale);
      CHECK(err <= 1e-7 * scale);
    }
}

TEST_CASE("simulate stiff family: with C = lambda^2 C1, B = lambda B1 and well-damped fast "
          "modes BDF with the analytic Jacobian takes a step count that does not grow with "
          "lambda = 10 .. 1e4 and Adams needs far more steps at lambda = 1e3",
          "[hexapod][simulate]") {
  const double k = 0;
  // B¹ scaled until every fast root lies in the stability wedge of BDF-5, A(α) = 51.84°
  // (damping ratio >= cos α = 0.618)
  double bd = 0, zeta = 0;
  for (double b : {10.0, 20.0, 30.0, 50.0, 100.0, 200.0}) {
    bd = b;
    zeta = fast_damping_ratio(stiff_model(1, 6, 1, bd), k);
    if (zeta >= 0.62) break;
  }
  INFO("sensor damping scale " << bd << ", smallest damping ratio of the fast roots " << zeta);
  REQUIRE(zeta >= 0.62);
  // slow periods from (2.10), independent of λ
  const auto slow = walker::hexapod::slow_reduced(stiff_model(1, 6, 1), k);
  double wmin = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < slow.roots.size(); ++i)
    if (std::abs(slow.roots[i].imag()) > 0) wmin = std::min(wmin, std::abs(slow.roots[i].imag()));
  const double T = 4 * 2 * kPi / wmin;  // four periods of the slowest slow mode
  const Eigen::VectorXd times = Eigen::VectorXd::LinSpaced(201, 0, T);
  InitialState x0;
  x0.q << 0.01, -0.02, 0.01, 0.02, 0.01, -0.01;
  std::vector<long> steps;
  const std::vector<double> lambdas{10, 100, 1e3, 1e4};
  for (double lambda : lambdas) {
    const Transient tr = walker::hexapod::simulate(stiff_model(1, 6, lambda, bd), k, times, x0);
    steps.push_back(tr.stats.steps);
    CHECK(tr.stats.jac_evals >= 1);
    CHECK(tr.stats.jac_evals <= tr.stats.steps / 10);
  }
  // Adams against BDF at λ = 1e3 on one slow period (rtol 1e-6: accuracy asks for few steps)
  const Eigen::VectorXd times2 = Eigen::VectorXd::LinSpaced(11, 0, 10);
  SimulationOptions o;
  o.rtol = 1e-6;
  const SmallMotionModel m3 = stiff_model(1, 6, 1e3, bd);
  const long bdf = walker::hexapod::simulate(m3, k, times2, x0, {}, o).stats.steps;
  o.method = Method::Adams;
  const long adams = walker::hexapod::simulate(m3, k, times2, x0, {}, o).stats.steps;
  INFO("T = " << T << " s; BDF steps at lambda = 10, 100, 1e3, 1e4: " << steps[0] << ", "
              << steps[1] << ", " << steps[2] << ", " << steps[3] << "; lambda = 1e3 over 10 s "
              "at rtol 1e-6: BDF " << bdf << ", Adams " << adams);
  CHECK(steps[3] <= 2 * steps[1]);
  CHECK(steps[2] <= 2 * steps[1]);
  CHECK(adams >= 5 * bdf);
}

TEST_CASE("simulate stiff family at k = 2: with lightly damped fast modes BDF limited to "
          "order 2 keeps the step count bounded in lambda where BDF-5 grows like lambda",
          "[hexapod][simulate]") {
  const double k = 2;
  const double zeta = fast_damping_ratio(stiff_model(1, 6, 1), k);
  INFO("smallest damping ratio of the fast roots " << zeta);
  REQUIRE(zeta <= 0.1);
  const Eigen::VectorXd times = Eigen::VectorXd::LinSpaced(11, 0, 2);
  InitialState x0;
  x0.q << 0.01, -0.02, 0.01, 0.02, 0.01, -0.01;
  SimulationOptions o5, o2;
  o5.rtol = o2.rtol = 1e-6;
  o2.max_order = 2;
  SimulationOptions os = o5;
  os.stability_limit_detection = true;
  long s5[2], s2[2], ss = 0;
  double agree = 0;
  int i = 0;
  for (double lambda : {100.0, 1000.0}) {
    const SmallMotionModel model = stiff_model(1, 6, lambda);
    const Transient t5 = walker::hexapod::simulate(model, k, times, x0, {}, o5);
    const Transient t2 = walker::hexapod::simulate(model, k, times, x0, {}, o2);
    s5[i] = t5.stats.steps;
    s2[i] = t2.stats.steps;
    agree = std::max(agree, (t5.q - t2.q).cwiseAbs().maxCoeff() / t5.q.cwiseAbs().maxCoeff());
    if (lambda == 1000.0) {  // the heuristic alternative: the same answer, steps reported
      const Transient tsd = walker::hexapod::simulate(model, k, times, x0, {}, os);
      ss = tsd.stats.steps;
      agree = std::max(agree, (t5.q - tsd.q).cwiseAbs().maxCoeff() / t5.q.cwiseAbs().maxCoeff());
    }
    ++i;
  }
  INFO("steps over 2 s at lambda = 100, 1000: BDF-5 " << s5[0] << ", " << s5[1] << "; BDF-2 "
                                                      << s2[0] << ", " << s2[1]
                                                      << "; BDF-5 with stability limit "
                                                         "detection at 1000: " << ss
                                                      << "; max relative difference of q "
                                                      << agree);
  CHECK(s2[1] <= 1.5 * s2[0]);
  CHECK(s5[1] >= 3 * s5[0]);
  CHECK(agree <= 1e-4);
}

TEST_CASE("simulate Tikhonov limit: after the boundary layer q of the full model approaches "
          "simulate_slow like 1/lambda at k = 2 (fitted log-log slope over lambda = 30 .. 3000 "
          "in [-1.3, -0.7]) and like 1/lambda^2 at k = 0 (step force, zero initial state)",
          "[hexapod][simulate]") {
  // At k = 0 the q-row of the symmetric form involves y only through O(1/λ²) terms (no C, B),
  // so the slow model is accurate to O(1/λ²); at k > 0 the term −k Σ L_i'C_i y_i = −k Σ L_i'F_i
  // carries the O(1) boundary-layer transient of F and its O(1/λ) regular correction.
  const double bd = 10;  // well-damped fast leg modes: BDF-5 stays efficient (see above)
  const std::vector<Forcing> forces{Forcing::step(1, Eigen::Vector3d(1, -2, 3), 0)};
  const Eigen::VectorXd times = Eigen::VectorXd::LinSpaced(401, 0, 10);
  SimulationOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-14;
  for (double k : {2.0, 0.0}) {
    // the slow model does not depend on C, B: the same for every λ
    const auto slow = walker::hexapod::simulate_slow(stiff_model(1, 6, 1, bd), k, times,
                                                     Vec6::Zero(), Vec6::Zero(), forces, o);
    const double qmax = slow.q.cwiseAbs().maxCoeff();
    const auto fr = walker::hexapod::fast_reduced(stiff_model(1, 6, 1, bd), k);  // z_fast ≈ λ w
    double fast_decay = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < fr.roots.size(); ++i)
      fast_decay = std::min(fast_decay, -fr.roots[i].real());
    const double t_bl = 10 / (30 * fast_decay);  // ten fast time constants at λ = 30
    std::vector<double> loglam, logdiff;
    std::ostringstream os;
    for (double lambda : {30.0, 100.0, 300.0, 1000.0, 3000.0}) {
      const Transient tr = walker::hexapod::simulate(stiff_model(1, 6, lambda, bd), k, times, {},
                                                     forces, o);
      double d = 0;
      for (Eigen::Index j = 0; j < times.size(); ++j)
        if (times[j] >= t_bl)
          d = std::max(d, (tr.q.row(j) - slow.q.row(j)).cwiseAbs().maxCoeff());
      loglam.push_back(std::log(lambda));
      logdiff.push_back(std::log(d / qmax));
      os << "lambda " << lambda << ": " << d / qmax << " (" << tr.stats.steps << " steps); ";
    }
    const double s = slope(loglam, logdiff);
    INFO("k = " << k << ", max |q - q_slow| / max |q_slow| for t >= " << t_bl << " s: "
                << os.str() << "fitted slope " << s);
    if (k > 0) {
      CHECK(s >= -1.3);
      CHECK(s <= -0.7);
    } else {
      CHECK(s >= -2.3);
      CHECK(s <= -1.7);
    }
    CHECK(std::exp(logdiff.back()) <= 1e-3);
  }
}

TEST_CASE("simulate harmonic steady state equals frequency_response H(i omega) applied to the "
          "forcing, below, near and above the slow frequency (q and y, 1e-6 relative)",
          "[hexapod][simulate]") {
  const SmallMotionModel model = damped_model(1, 6, 5);
  const int leg = 2;
  const Eigen::Vector3d a(1, 0.5, -0.3), b(0.2, -1, 0.4);
  for (double k : {0.0, 2.0}) {
    const auto cr = characteristic_roots(model, k);
    const double delta = cr.stability_degree, ws = std::abs(cr.qep.values[0]);
    const std::vector<double> omegas = k == 0 ? std::vector<double>{0.3 * ws, ws, 3 * ws}
                                              : std::vector<double>{ws};
    for (double w : omegas) {
      const double Tdec = std::log(1e9) / delta, P = 2 * kPi / w;
      const Eigen::VectorXd times =
          concat(Eigen::VectorXd::Zero(1), Eigen::VectorXd::LinSpaced(401, Tdec, Tdec + 2 * P));
      SimulationOptions o;
      o.rtol = 1e-10;
      o.atol = 1e-14;
      const Transient tr = walker::hexapod::simulate(model, k, times, {},
                                                     {Forcing::harmonic(leg, a, b, w)}, o);
      Eigen::MatrixXd Z(tr.t.size(), model.dimension());
      Z << tr.q, tr.y;
      const Eigen::VectorXcd fit = fit_harmonic(tr.t, Z, 1, w);
      Eigen::VectorXd om(1);
      om << w;
      const Eigen::MatrixXcd H = walker::hexapod::frequency_response(model, k, om).H[0];
      const Eigen::VectorXcd expect = H.middleCols(3 * leg, 3) * (a.cast<cd>() - cd(0, 1) * b.cast<cd>());
      const double eq = (fit.head(6) - expect.head(6)).norm() / expect.head(6).norm();
      const double ey = (fit.tail(fit.size() - 6) - expect.tail(fit.size() - 6)).norm() /
                        expect.tail(fit.size() - 6).norm();
      INFO("k = " << k << ", omega = " << w << " rad/s (slow " << ws << "): |H q-part| "
                  << expect.head(6).norm() << ", rel. error q " << eq << ", y " << ey
                  << "; T = " << times[times.size() - 1] << " s, steps " << tr.stats.steps);
      CHECK(eq <= 1e-6);
      CHECK(ey <= 1e-6);
    }
  }
}

TEST_CASE("simulate isotropic legs: modal forcing f_i = L_i R e_n cos(omega t) gives "
          "xi = R'L q with xi_n equal to mode_response (3.8) and no cross-coupling (1e-6)",
          "[hexapod][simulate]") {
  std::mt19937 g(31);
  const walker::hexapod::IsotropicModel iso = random_isotropic_model(g, 6, moderate_leg());
  const SmallMotionModel model = iso.to_small_motion_model();
  const auto& modes = iso.normal_modes();
  const auto& leg = iso.leg();
  const double k = 10;
  const double delta = characteristic_roots(model, k).stability_degree;
  for (int mode : {0, 5}) {
    const double w = std::sqrt(leg.gamma / ((1 + k) * modes.Mn[mode] + leg.m0));  // (3.5)
    std::vector<Forcing> forces;
    for (Eigen::Index i = 0; i < iso.num_legs(); ++i)
      forces.push_back(Forcing::harmonic(static_cast<int>(i), iso.L(i) * modes.R.col(mode),
                                         Eigen::Vector3d::Zero(), w));
    const double Tdec = std::log(1e9) / delta, P = 2 * kPi / w;
    const Eigen::VectorXd times =
        concat(Eigen::VectorXd::Zero(1), Eigen::VectorXd::LinSpaced(401, Tdec, Tdec + 2 * P));
    SimulationOptions o;
    o.rtol = 1e-10;
    o.atol = 1e-14;
    const Transient tr = walker::hexapod::simulate(model, k, times, {}, forces, o);
    const Eigen::MatrixXd xi = tr.q * (modes.R.transpose() * modes.L).transpose();  // ξ = R'L q
    const Eigen::VectorXcd fit = fit_harmonic(tr.t, xi, 1, w);
    Eigen::VectorXd om(1);
    om << w;
    const cd expect = walker::hexapod::mode_response(iso, k, om)(0, mode);
    double coupling = 0;
    for (int j = 0; j < 6; ++j)
      if (j != mode) coupling = std::max(coupling, std::abs(fit[j]) / std::abs(expect));
    const double err = std::abs(fit[mode] - expect) / std::abs(expect);
    INFO("mode " << mode << ", M_n = " << modes.Mn[mode] << ", omega = " << w << " rad/s: |X| "
                 << std::abs(expect) << ", relative error " << err << ", cross-coupling "
                 << coupling << ", steps " << tr.stats.steps);
    CHECK(err <= 1e-6);
    CHECK(coupling <= 1e-6);
  }
}

TEST_CASE("simulate pulse of impulse J over duration d equals the response to the initial "
          "velocity z'(0+) = M^-1 (0, J) started at the pulse midpoint, with error O(d^2)",
          "[hexapod][simulate]") {
  std::mt19937 g(5);
  RandomModelSpec spec;
  spec.legs = 3;
  const SmallMotionModel model = random_model(g, spec);
  const double k = 1, t0 = 0.3;
  const int leg = 0;
  const Eigen::Vector3d J(0.5, -0.2, 0.8);
  const Eigen::Index n = model.dimension(), m = 3 * model.num_legs();
  const auto sp = model.matrices(k, Form::Paper);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  rhs.segment<3>(6 + 3 * leg) = J;
  const Eigen::VectorXd v0 = sp.M.fullPivLu().solve(rhs);  // paper form: M z'(0+) = (0, J)
  const Eigen::VectorXd tout = Eigen::VectorXd::LinSpaced(50, 0.35, 3);
  SimulationOptions o;
  o.rtol = 1e-11;
  o.atol = 1e-15;
  double err[2];
  int i = 0;
  for (double d : {1e-2, 1e-3}) {
    const Transient p = walker::hexapod::simulate(model, k, concat(Eigen::VectorXd::Zero(1), tout),
                                                  {}, {Forcing::pulse(leg, J, t0, d)}, o);
    InitialState x0;
    x0.qdot = v0.head<6>();
    x0.y = Eigen::VectorXd::Zero(m);
    x0.ydot = v0.tail(m);
    const Transient r = walker::hexapod::simulate(
        model, k, concat(Eigen::VectorXd::Constant(1, t0 + d / 2), tout), x0, {}, o);
    const Eigen::MatrixXd Xp = states(p).bottomRows(tout.size()), Xr = states(r).bottomRows(tout.size());
    err[i++] = (Xp - Xr).cwiseAbs().maxCoeff() / Xr.cwiseAbs().maxCoeff();
  }
  INFO("relative difference at d = 1e-2: " << err[0] << ", d = 1e-3: " << err[1] << " (ratio "
                                           << err[0] / err[1] << ")");
  CHECK(err[1] <= 1e-5);
  CHECK(err[0] / err[1] >= 50);
  CHECK(err[0] / err[1] <= 200);
}

TEST_CASE("simulate step force reaches the static deflection z = K(k)^-1 (0, F) (closed form), "
          "F_i = C_i y_i, and simulate_slow reaches q = -G_q^-1 L_i'F, nothing moves before t0",
          "[hexapod][simulate]") {
  const SmallMotionModel model = damped_model(1, 6, 5);
  const double k = 2, t0 = 1;
  const int leg = 4;
  const Eigen::Vector3d F(2, -1, 3);
  const Eigen::Index n = model.dimension(), m = 3 * model.num_legs();
  const double delta = characteristic_roots(model, k).stability_degree;
  const double T = t0 + std::log(1e12) / delta;
  Eigen::VectorXd times(4);
  times << 0, 0.5, std::nextafter(t0, 0.0), T;
  SimulationOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-14;
  const std::vector<Forcing> forces{Forcing::step(leg, F, t0)};
  const Transient tr = walker::hexapod::simulate(model, k, times, {}, forces, o);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  rhs.segment<3>(6 + 3 * leg) = F;
  const Eigen::VectorXd zs = model.matrices(k, Form::Paper).K.fullPivLu().solve(rhs);
  Eigen::VectorXd z(n);
  z << tr.q.row(3).transpose(), tr.y.row(3).transpose();
  const double err = (z - zs).norm() / zs.norm();
  Eigen::VectorXd Fs(m);
  for (Eigen::Index i = 0; i < model.num_legs(); ++i)
    Fs.segment<3>(3 * i) = model.legs()[static_cast<std::size_t>(i)].C * zs.segment<3>(6 + 3 * i);
  const double errF = (tr.F.row(3).transpose() - Fs).norm() / Fs.norm();
  INFO("T = " << T << " s: relative error of the static deflection " << err << ", of F " << errF
              << ", |q'| " << tr.qdot.row(3).norm() << ", steps " << tr.stats.steps
              << ", restarts " << tr.stats.restarts);
  CHECK(err <= 1e-8);
  CHECK(errF <= 1e-8);
  CHECK(tr.stats.restarts == 1);
  for (int j = 0; j < 3; ++j) {  // before the step: exactly at rest
    CHECK(tr.q.row(j).cwiseAbs().maxCoeff() == 0);
    CHECK(tr.y.row(j).cwiseAbs().maxCoeff() == 0);
  }
  // the slow model (2.10): G_q q = −Σ L_i'f_i at rest
  const auto sr = walker::hexapod::slow_reduced(model, k);
  double slow_delta = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < sr.roots.size(); ++i) slow_delta = std::min(slow_delta, -sr.roots[i].real());
  Eigen::VectorXd ts(2);
  ts << 0, t0 + std::log(1e12) / slow_delta;
  const auto sl = walker::hexapod::simulate_slow(model, k, ts, Vec6::Zero(), Vec6::Zero(), forces, o);
  const Vec6 qs = -model.G_q().fullPivLu().solve(model.L(leg).transpose() * F);
  const double errs = (sl.q.row(1).transpose() - qs).norm() / qs.norm();
  INFO("slow model: relative error of the static deflection " << errs);
  CHECK(errs <= 1e-8);
}

TEST_CASE("simulate sampled forcing equal to a harmonic reproduces the harmonic response to "
          "interpolation accuracy O((omega h)^2)",
          "[hexapod][simulate]") {
  std::mt19937 g(8);
  RandomModelSpec spec;
  spec.legs = 3;
  const SmallMotionModel model = random_model(g, spec);
  const double k = 0, w = 2, T = 10;
  const int leg = 1;
  const Eigen::Vector3d a(1, 0, 0.5), b(0, 0.3, 0);
  const Eigen::VectorXd times = Eigen::VectorXd::LinSpaced(201, 0, T);
  SimulationOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-14;
  const Forcing harm = Forcing::harmonic(leg, a, b, w);
  const Transient ref = walker::hexapod::simulate(model, k, times, {}, {harm}, o);
  const Eigen::MatrixXd Xr = states(ref);
  double err[2];
  int i = 0;
  long restarts = 0;
  for (double h : {0.04, 0.02}) {
    const auto ns = static_cast<Eigen::Index>(std::ceil(T / h)) + 2;
    Eigen::VectorXd ts(ns);
    Eigen::MatrixX3d vs(ns, 3);
    for (Eigen::Index j = 0; j < ns; ++j) {
      ts[j] = static_cast<double>(j) * h;
      vs.row(j) = harm.at(ts[j]).transpose();
    }
    const Transient s = walker::hexapod::simulate(model, k, times, {},
                                                  {Forcing::sampled(leg, ts, vs)}, o);
    restarts = s.stats.restarts;
    err[i++] = (states(s) - Xr).cwiseAbs().maxCoeff() / Xr.cwiseAbs().maxCoeff();
  }
  const double bound0 = std::pow(w * 0.04, 2);
  INFO("relative difference at h = 0.04: " << err[0] << " (bound (omega h)^2 = " << bound0
                                           << "), h = 0.02: " << err[1] << ", ratio "
                                           << err[0] / err[1] << "; restarts " << restarts);
  CHECK(err[0] <= bound0);
  CHECK(err[0] / err[1] >= 3);
  CHECK(err[0] / err[1] <= 5);
  CHECK(restarts >= 499);  // every sample inside (0, T) is a breakpoint
}

TEST_CASE("Forcing profiles: closed-form values, right-continuity at the breakpoints, the "
          "breakpoint lists, and an allocation-free right-hand side",
          "[hexapod][simulate]") {
  const Eigen::Vector3d F(1, -2, 3), J(0.3, 0.6, -0.9);
  const Forcing st = Forcing::step(2, F, 1.5);
  CHECK(st.at(std::nextafter(1.5, 0.0)).norm() == 0);
  CHECK(st.at(1.5) == F);
  CHECK(st.at(100) == F);
  CHECK(st.breakpoints() == std::vector<double>{1.5});
  const Forcing pu = Forcing::pulse(0, J, 0.25, 0.5);
  CHECK(pu.at(0.2).norm() == 0);
  CHECK(pu.at(0.25) == J / 0.5);
  CHECK(pu.at(0.74) == J / 0.5);
  CHECK(pu.at(0.75).norm() == 0);
  CHECK(pu.breakpoints() == std::vector<double>{0.25, 0.75});
  const Forcing ha = Forcing::harmonic(1, F, J, 3);
  CHECK((ha.at(0.7) - (std::cos(2.1) * F + std::sin(2.1) * J)).norm() <= 1e-15 * F.norm());
  CHECK(ha.breakpoints().empty());
  Eigen::VectorXd ts(3);
  ts << 0, 1, 3;
  Eigen::MatrixX3d vs(3, 3);
  vs << 1, 2, 3,  //
      3, 2, 1,    //
      -1, 0, 5;
  const Forcing sa = Forcing::sampled(0, ts, vs);
  CHECK(sa.at(-0.1).norm() == 0);
  CHECK(sa.at(0) == Eigen::Vector3d(1, 2, 3));
  CHECK((sa.at(0.25) - Eigen::Vector3d(1.5, 2, 2.5)).norm() <= 1e-15);
  CHECK((sa.at(2) - Eigen::Vector3d(1, 1, 3)).norm() <= 1e-15);
  CHECK(sa.at(3).norm() == 0);  // right-continuous: 0 from times.back() on
  CHECK(sa.breakpoints() == std::vector<double>{0, 1, 3});

  // the right-hand side x' = A x + B f(t) does not allocate
  std::mt19937 g(3);
  const SmallMotionModel model = random_model(g);
  const auto sys = walker::hexapod::first_order_system(model, 1.0);
  const std::vector<Forcing> forces{st, pu, ha, sa};
  const walker::hexapod::detail::LinearForcedRhs rhs{&sys, &forces};
  const Eigen::VectorXd x = random_vector(g, sys.A.rows(), 1.0);
  Eigen::VectorXd xdot(x.size());
  rhs(0.5, x, xdot);  // warm-up
  Eigen::VectorXd expect = sys.A * x;
  for (const Forcing& f : forces) expect += sys.B.middleCols<3>(3 * f.leg) * f.at(0.5);
  CHECK((xdot - expect).norm() <= 1e-13 * expect.norm());
  double acc = 0;
  const long allocs = count_allocations([&] {
    for (int t = 0; t < 50; ++t) {
      rhs(0.1 * t, x, xdot);
      acc += xdot[0];
    }
  });
  CHECK(std::isfinite(acc));
  if (kCanCountAllocations) CHECK(allocs == 0);
}

TEST_CASE("simulate errors: wrong sizes of x0, bad leg index, NaN in forcing or initial state, "
          "non-finite k, non-increasing times, bad options, too few max_steps",
          "[hexapod][simulate]") {
  using walker::DimensionError;
  using walker::InvalidArgument;
  using walker::SolverError;
  using walker::hexapod::simulate;
  using walker::hexapod::simulate_slow;
  std::mt19937 g(4);
  const SmallMotionModel model = random_model(g);  // N = 6
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd times = Eigen::VectorXd::LinSpaced(5, 0, 1);

  InitialState x0;
  x0.y = Eigen::VectorXd::Zero(17);
  REQUIRE_THROWS_AS(simulate(model, 0, times, x0), DimensionError);
  REQUIRE_THROWS_WITH(simulate(model, 0, times, x0),
                      Catch::Contains("simulate: argument 'x0.y'") && Catch::Contains("size 17") &&
                          Catch::Contains("18"));
  x0.y.resize(0);
  x0.ydot = Eigen::VectorXd::Zero(3);
  REQUIRE_THROWS_AS(simulate(model, 0, times, x0), DimensionError);
  REQUIRE_THROWS_WITH(simulate(model, 0, times, x0), Catch::Contains("argument 'x0.ydot'"));
  x0.ydot.resize(0);
  x0.q[3] = nan;
  REQUIRE_THROWS_AS(simulate(model, 0, times, x0), InvalidArgument);
  REQUIRE_THROWS_WITH(simulate(model, 0, times, x0),
                      Catch::Contains("argument 'x0.q'") && Catch::Contains("not finite"));
  x0.q[3] = 0;
  x0.y = Eigen::VectorXd::Zero(18);
  x0.y[5] = std::numeric_limits<double>::infinity();
  REQUIRE_THROWS_WITH(simulate(model, 0, times, x0), Catch::Contains("argument 'x0.y'"));
  x0.y.resize(0);

  // leg index
  REQUIRE_THROWS_AS(simulate(model, 0, times, {}, {Forcing::step(6, Eigen::Vector3d::Ones())}),
                    InvalidArgument);
  REQUIRE_THROWS_WITH(simulate(model, 0, times, {},
                               {Forcing::step(0, Eigen::Vector3d::Ones()),
                                Forcing::step(7, Eigen::Vector3d::Ones())}),
                      Catch::Contains("simulate: argument 'forces'") &&
                          Catch::Contains("entry 1") && Catch::Contains("leg index 7") &&
                          Catch::Contains("[0, 6)"));
  REQUIRE_THROWS_WITH(Forcing::step(-1, Eigen::Vector3d::Ones()),
                      Catch::Contains("Forcing::step: argument 'leg'"));
  // NaN / bad parameters in forcing
  REQUIRE_THROWS_AS(Forcing::harmonic(0, Eigen::Vector3d(1, nan, 0), Eigen::Vector3d::Zero(), 1),
                    InvalidArgument);
  REQUIRE_THROWS_WITH(Forcing::harmonic(0, Eigen::Vector3d(1, nan, 0), Eigen::Vector3d::Zero(), 1),
                      Catch::Contains("Forcing::harmonic: argument 'cos_amplitude'") &&
                          Catch::Contains("entry 1"));
  REQUIRE_THROWS_WITH(Forcing::harmonic(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), -1),
                      Catch::Contains("argument 'omega'"));
  REQUIRE_THROWS_WITH(Forcing::step(0, Eigen::Vector3d(nan, 0, 0)),
                      Catch::Contains("Forcing::step: argument 'F'"));
  REQUIRE_THROWS_WITH(Forcing::pulse(0, Eigen::Vector3d::Ones(), 0, 0),
                      Catch::Contains("Forcing::pulse: argument 'duration'"));
  REQUIRE_THROWS_WITH(Forcing::pulse(0, Eigen::Vector3d::Ones(), nan, 1),
                      Catch::Contains("Forcing::pulse: argument 't0'"));
  {
    Eigen::VectorXd ts(3);
    ts << 0, 1, 1;
    REQUIRE_THROWS_WITH(Forcing::sampled(0, ts, Eigen::MatrixX3d::Zero(3, 3)),
                        Catch::Contains("Forcing::sampled: argument 'times'") &&
                            Catch::Contains("strictly increasing"));
    ts << 0, 1, 2;
    REQUIRE_THROWS_AS(Forcing::sampled(0, ts, Eigen::MatrixX3d::Zero(2, 3)), DimensionError);
    REQUIRE_THROWS_WITH(Forcing::sampled(0, ts, Eigen::MatrixX3d::Zero(2, 3)),
                        Catch::Contains("argument 'values'"));
    Eigen::MatrixX3d vs = Eigen::MatrixX3d::Zero(3, 3);
    vs(2, 1) = nan;
    REQUIRE_THROWS_WITH(Forcing::sampled(0, ts, vs),
                        Catch::Contains("argument 'values'") && Catch::Contains("(2, 1)"));
  }
  {  // fields changed after construction are caught by simulate()
    Forcing f = Forcing::harmonic(1, Eigen::Vector3d::Ones(), Eigen::Vector3d::Zero(), 2);
    f.omega = nan;
    REQUIRE_THROWS_AS(simulate(model, 0, times, {}, {f}), InvalidArgument);
    REQUIRE_THROWS_WITH(simulate(model, 0, times, {}, {f}),
                        Catch::Contains("simulate: argument 'forces'") &&
                            Catch::Contains("entry 0 (harmonic)") &&
                            Catch::Contains("field 'omega'"));
    Forcing p = Forcing::pulse(1, Eigen::Vector3d::Ones(), 0.1, 0.1);
    p.amplitude[2] = nan;
    REQUIRE_THROWS_WITH(simulate_slow(model, 0, times, Vec6::Zero(), Vec6::Zero(), {p}),
                        Catch::Contains("simulate_slow: argument 'forces'") &&
                            Catch::Contains("field 'impulse'"));
  }
  // k, times
  REQUIRE_THROWS_AS(simulate(model, nan, times), InvalidArgument);
  REQUIRE_THROWS_WITH(simulate(model, std::numeric_limits<double>::infinity(), times),
                      Catch::Contains("simulate: argument 'k'"));
  REQUIRE_THROWS_WITH(simulate_slow(model, nan, times), Catch::Contains("simulate_slow: argument 'k'"));
  Eigen::VectorXd bad(3);
  bad << 0, 2, 1;
  REQUIRE_THROWS_AS(simulate(model, 0, bad), InvalidArgument);
  REQUIRE_THROWS_WITH(simulate(model, 0, bad),
                      Catch::Contains("simulate: argument 'times'") &&
                          Catch::Contains("non-decreasing"));
  REQUIRE_THROWS_WITH(simulate_slow(model, 0, bad), Catch::Contains("simulate_slow: argument 'times'"));
  bad << 0, nan, 1;
  REQUIRE_THROWS_WITH(simulate(model, 0, bad),
                      Catch::Contains("argument 'times'") && Catch::Contains("not finite"));
  REQUIRE_THROWS_AS(simulate(model, 0, Eigen::VectorXd()), DimensionError);
  REQUIRE_THROWS_WITH(simulate_slow(model, 0, times, Vec6::Constant(nan)),
                      Catch::Contains("simulate_slow: argument 'q0'"));
  // options
  SimulationOptions o;
  o.rtol = 0;
  REQUIRE_THROWS_WITH(simulate(model, 0, times, {}, {}, o), Catch::Contains("argument 'options.rtol'"));
  o = {};
  o.atol = -1;
  REQUIRE_THROWS_WITH(simulate(model, 0, times, {}, {}, o), Catch::Contains("argument 'options.atol'"));
  o = {};
  o.max_order = 6;
  REQUIRE_THROWS_WITH(simulate(model, 0, times, {}, {}, o), Catch::Contains("argument 'options.max_order'"));
  o = {};
  o.max_steps = 0;
  REQUIRE_THROWS_WITH(simulate(model, 0, times, {}, {}, o), Catch::Contains("argument 'options.max_steps'"));
  // too few steps: CVODE's work limit
  o = {};
  o.max_steps = 5;
  InitialState moving;
  moving.q[0] = 0.01;
  REQUIRE_THROWS_AS(simulate(model, 0, times, moving, {}, o), SolverError);
  REQUIRE_THROWS_WITH(simulate(model, 0, times, moving, {}, o),
                      Catch::Contains("max_steps") && Catch::Contains("CV_TOO_MUCH_WORK"));
  REQUIRE_THROWS_AS(simulate_slow(model, 0, times, moving.q, Vec6::Zero(), {}, o), SolverError);
  // a single output time is the initial state
  const Transient one = simulate(model, 0, Eigen::VectorXd::Constant(1, 2.0), moving);
  REQUIRE(one.t.size() == 1);
  CHECK(one.q.row(0).transpose() == moving.q);
  CHECK(one.stats.steps == 0);
}
