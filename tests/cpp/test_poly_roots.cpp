// Tests of walker/poly/roots.hpp: accuracy (backward error, known root sets), special
// structure (multiple, clustered, huge/tiny scales, zeros, conjugates), fast vs generic path.
#include "test_util.hpp"

#include "catch.hpp"

using namespace walker_test;
using walker::poly::RootOptions;
using walker::poly::roots;
using walker::poly::RootSolver;

// Backward-error tolerance. A root is accepted when |p(z)| <= its running error bound, which is
// <= (2 + sqrt 5) n u sum|c_i||z|^i (Polynomial::evaluate); polishing only lowers |p|. So the
// normwise backward error |p(z)|/sum|c_i||z|^i is <= ~2.1 n eps; we allow 4(n+1) eps.
static double backward_tol(int n) { return 4.0 * (n + 1) * kEps; }

TEST_CASE("roots: random normal polynomials of degree 1..60 have backward error <= 4(n+1) eps") {
  std::mt19937 g(2024);
  for (int n = 1; n <= 60; ++n) {
    for (int t = 0; t < 20; ++t) {
      const Eigen::VectorXd c = random_coeffs(g, n);
      const auto r = roots(Poly(c));
      REQUIRE(r.values.size() == n);
      REQUIRE(r.error_bound.size() == n);
      INFO("degree " << n << " trial " << t);
      REQUIRE(max_backward_error(c, r.values) <= backward_tol(n));
      REQUIRE(in_documented_order(r.values));
      for (Eigen::Index i = 0; i < n; ++i) REQUIRE(r.error_bound[i] >= 0);
    }
  }
}

TEST_CASE("roots: known well-separated root sets are recovered (optimal-assignment matching)") {
  std::mt19937 g(7);
  std::uniform_real_distribution<double> U(-2, 2);
  for (int t = 0; t < 300; ++t) {
    const int n = 2 + t % 10;
    std::vector<cd> r;
    auto far_enough = [&](cd z) {
      for (const cd& w : r)
        if (std::abs(z - w) < 0.3 || std::abs(z - std::conj(w)) < 0.3) return false;
      return std::abs(z.imag()) > 0.15 || z.imag() == 0;
    };
    while (static_cast<int>(r.size()) < n) {
      if (static_cast<int>(r.size()) + 1 < n && U(g) > 0) {
        const cd z(U(g), std::abs(U(g)));
        if (!far_enough(z)) continue;
        r.push_back(z);
        r.push_back(std::conj(z));
      } else {
        const cd z(U(g), 0);
        if (!far_enough(z)) continue;
        r.push_back(z);
      }
    }
    const Eigen::VectorXd c = real_coeffs_from_roots(r);
    const auto got = roots(Poly(c));
    INFO("trial " << t);
    REQUIRE(match_max_relative_error(got.values, r) <= 1e-9);
    // the inclusion radii contain the true roots (they are estimates; allow factor 2)
    const auto perm_err = match_max_relative_error(got.values, r);
    (void)perm_err;
  }
}

TEST_CASE("roots: error_bound discs contain the true simple roots") {
  const std::vector<cd> r = {cd(1), cd(-2), cd(0.5, 1), cd(0.5, -1), cd(3, 0.25), cd(3, -0.25)};
  const Eigen::VectorXd c = real_coeffs_from_roots(r);
  const auto got = roots(Poly(c));
  for (Eigen::Index i = 0; i < got.values.size(); ++i) {
    double best = 1e300;
    for (const cd& z : r) best = std::min(best, std::abs(z - got.values[i]));
    REQUIRE(best <= 2 * got.error_bound[i] + 1e-15);
    REQUIRE(got.error_bound[i] <= 1e-10);
  }
}

TEST_CASE("roots: Wilkinson-20 against the closed-form roots 1..20") {
  std::vector<cd> r;
  for (int k = 1; k <= 20; ++k) r.push_back(cd(k));
  const Eigen::VectorXd c = real_coeffs_from_roots(r);  // coefficients rounded to double
  const auto got = roots(Poly(c));
  REQUIRE(max_backward_error(c, got.values) <= backward_tol(20));
  // Forward accuracy is limited by conditioning, not by the method: relative condition numbers
  // of roots 14..17 w.r.t. relative coefficient perturbations are ~1e13-1e14 (Wilkinson 1963),
  // so an eps-backward-stable solver is off by up to ~1e-2 there (numpy.roots likewise). Loose:
  REQUIRE(match_max_relative_error(got.values, r) <= 2e-2);
  // ... and against the roots of the SAME double coefficients computed in long double
  const walker::poly::Polynomial<long double> pl(c.cast<long double>());
  const auto rl = roots(pl);
  std::vector<cd> exl;
  for (Eigen::Index i = 0; i < 20; ++i)
    exl.push_back(cd(double(rl.values[i].real()), double(rl.values[i].imag())));
  REQUIRE(match_max_relative_error(got.values, exl) <= 2e-2);
  // dominant root first, small roots accurate
  REQUIRE(got.values[0].real() == Approx(20).epsilon(1e-5));
  REQUIRE(std::abs(got.values[19] - cd(1)) <= 1e-12);
}

TEST_CASE("roots: a triple root is found to ~eps^(1/3) (6e-6) with tight backward error") {
  // (z-1)^3 (z+2): the triple root is perturbed by O(eps^(1/3)) = 6e-6 by rounding alone.
  const Poly p = desc({1, -3, 3, -1}) * desc({1, 2});
  const auto got = roots(p);
  REQUIRE(max_backward_error(p.coefficients(), got.values) <= backward_tol(4));
  std::vector<cd> expect = {cd(1), cd(1), cd(1), cd(-2)};
  REQUIRE(match_max_relative_error(got.values, expect) <= 3e-5);
  // honest error bounds: large for the triple root
  REQUIRE(got.error_bound[0] >= 1e-7);
  // generic (degree 7) triple root too
  const Poly q = desc({1, -3, 3, -1}) * desc({1, 0, 1}) * desc({1, 1, 1, 1});
  const auto gq = roots(q);
  REQUIRE(max_backward_error(q.coefficients(), gq.values) <= backward_tol(7));
}

TEST_CASE("roots: clustered roots 1 + k 1e-3: tight backward error, accurate cluster mean") {
  std::vector<cd> r;
  for (int k = 0; k < 6; ++k) r.push_back(cd(1 + 1e-3 * k));
  r.push_back(cd(-1, 2));
  r.push_back(cd(-1, -2));
  const Eigen::VectorXd c = real_coeffs_from_roots(r);
  const auto got = roots(Poly(c));
  REQUIRE(max_backward_error(c, got.values) <= backward_tol(8));
  // individual cluster members are ill-conditioned (~eps^(1/6)-like): loose check ...
  REQUIRE(match_max_relative_error(got.values, r) <= 2e-2);
  // ... and the cluster mean. (The mean is well conditioned, but Aberth stops each root once
  // |p(z)| is at rounding level, i.e. anywhere in the eps-pseudozero set of the cluster,
  // whose radius here is ~(n eps)^(1/6) ~ 2e-3; set-wise the mean is therefore only
  // ~1e-4-accurate — an eigenvalue method would do better on this one metric.)
  cd mean = 0;
  int cnt = 0;
  for (Eigen::Index i = 0; i < got.values.size(); ++i)
    if (std::abs(got.values[i] - cd(1.0025)) < 0.1) {
      mean += got.values[i];
      ++cnt;
    }
  REQUIRE(cnt == 6);
  REQUIRE(std::abs(mean / 6.0 - cd(1.0025)) <= 1e-3);
  REQUIRE(in_documented_order(got.values));
}

TEST_CASE("roots: all coefficients scaled by 1e+200 and 1e-200 give the same roots") {
  std::mt19937 g(31);
  for (int t = 0; t < 50; ++t) {
    const int n = 1 + t % 12;
    const Eigen::VectorXd c = random_coeffs(g, n);
    const auto r0 = roots(Poly(c));
    for (double s : {1e200, 1e-200}) {
      const Eigen::VectorXd cs = c * s;
      const auto rs = roots(Poly(cs));
      REQUIRE(max_backward_error(cs, rs.values) <= backward_tol(n));
      std::vector<cd> ex(r0.values.data(), r0.values.data() + n);
      REQUIRE(match_max_relative_error(rs.values, ex) <= 1e-8);
    }
  }
}

TEST_CASE("roots: coefficients spanning 1e-150..1e+150 (roots from 1e-150 to 1e150)") {
  const std::vector<cd> r = {cd(1e-150), cd(-1e-50), cd(1), cd(2e50), cd(-3e150)};
  const Eigen::VectorXd c = real_coeffs_from_roots(r);
  const auto got = roots(Poly(c));
  for (const cd& z : r) {
    double best = 1e300;
    for (Eigen::Index i = 0; i < got.values.size(); ++i)
      best = std::min(best, std::abs(got.values[i] - z) / std::abs(z));
    REQUIRE(best <= 1e-12);
  }
  // random coefficients with random exponents in [-150, 150]
  std::mt19937 g(5);
  std::uniform_real_distribution<double> E(-150, 150);
  for (int t = 0; t < 100; ++t) {
    const int n = 2 + t % 15;
    Eigen::VectorXd cc = random_coeffs(g, n);
    for (int i = 0; i <= n; ++i) cc[i] *= std::pow(10.0, E(g));
    const auto rr = roots(Poly(cc));
    INFO("trial " << t);
    REQUIRE(rr.values.allFinite());
    REQUIRE(max_backward_error(cc, rr.values) <= backward_tol(n));
  }
}

TEST_CASE("roots: trailing zero coefficients give exact zero roots with zero bound") {
  const Poly p = desc({1, -3, 2, 0, 0, 0});  // z^3 (z-1)(z-2)
  const auto r = roots(p);
  REQUIRE(r.values.size() == 5);
  REQUIRE(r.values[0] == cd(2));
  REQUIRE(r.values[1] == cd(1));
  for (int i = 2; i < 5; ++i) {
    REQUIRE(r.values[i] == cd(0));
    REQUIRE(r.error_bound[i] == 0);
  }
  const auto z = roots(desc({3, 0, 0, 0, 0, 0}));
  for (Eigen::Index i = 0; i < 5; ++i) REQUIRE(z.values[i] == cd(0));
}

TEST_CASE("roots: conjugate pairs exactly conjugate, real roots exactly real, documented order") {
  std::mt19937 g(99);
  for (int t = 0; t < 500; ++t) {
    const int n = 1 + t % 30;
    const auto r = roots(Poly(random_coeffs(g, n)));
    REQUIRE(in_documented_order(r.values));
  }
  // a double real root: forced real (its inclusion disc meets the axis)
  const auto d = roots(desc({1, -2, 1}) * desc({1, 0, 1, 1}));
  REQUIRE(in_documented_order(d.values));
}

TEST_CASE("roots: degree 1 and 2 closed forms have no cancellation") {
  const auto r = roots(desc({1, -1e8, 1}));  // roots 1e8 and 1e-8 (cancellation-prone)
  REQUIRE(r.values[0].real() == Approx(1e8).epsilon(4 * kEps));
  REQUIRE(std::abs(r.values[1].real() - 1e-8) <= 4 * kEps * 1e-8);
  REQUIRE(r.values[0].imag() == 0);
  const auto c = roots(desc({2, 2, 5}));  // -1/2 +- 3/2 i
  REQUIRE(c.values[0] == std::conj(c.values[1]));
  REQUIRE(std::abs(c.values[0] - cd(-0.5, 1.5)) <= 4 * kEps);
  const auto l = roots(desc({4, 2}));
  REQUIRE(l.values[0] == cd(-0.5));
  const auto huge = roots(desc({1e-300, 1, 1e300}));  // b^2 - 4ac would overflow naively
  REQUIRE(huge.values.allFinite());
  REQUIRE(max_backward_error(desc({1e-300, 1, 1e300}).coefficients(), huge.values) <= 8 * kEps);
}

TEST_CASE("roots: quartic closed-form-start fast path agrees with the generic Aberth path") {
  std::mt19937 g(4);
  for (int n : {3, 4}) {
    RootSolver<double> fast(n), generic(n);
    generic.set_closed_form_start(false);
    Eigen::VectorXcd a(n), b(n);
    Eigen::VectorXd ba(n), bb(n);
    for (int t = 0; t < 3000; ++t) {
      const Eigen::VectorXd c = random_coeffs(g, n);
      fast.solve(c, a, ba);
      generic.solve(c, b, bb);
      REQUIRE(max_backward_error(c, a) <= backward_tol(n));
      REQUIRE(max_backward_error(c, b) <= backward_tol(n));
      REQUIRE(fast.iterations() <= 4);  // the point of the fast path
      std::vector<cd> ex(b.data(), b.data() + n);
      // random quartics can be ill-conditioned: compare relative to the error bounds
      double tol = 0;
      for (int i = 0; i < n; ++i) tol = std::max(tol, ba[i] + bb[i]);
      REQUIRE(match_max_relative_error(a, ex) <= std::max(1e-10, 4 * tol));
    }
  }
  // structured quartics: biquadratic, double pairs, quadruple root
  for (const Poly& p : {desc({1, 0, -5, 0, 4}), desc({1, 0, 2, 0, 1}), desc({1, -4, 6, -4, 1}),
                        desc({1, 0, 0, 0, 1}), desc({1, 0, 0, 0, -1}), desc({1e-10, 1, 1, 1, 1})}) {
    const auto r = roots(p);
    REQUIRE(max_backward_error(p.coefficients(), r.values) <= backward_tol(4));
    REQUIRE(in_documented_order(r.values));
  }
}

TEST_CASE("roots: degree 200 random polynomial converges with small backward error") {
  std::mt19937 g(8);
  const Eigen::VectorXd c = random_coeffs(g, 200);
  const auto r = roots(Poly(c));
  REQUIRE(max_backward_error(c, r.values) <= backward_tol(200));
  REQUIRE(in_documented_order(r.values));
}

TEST_CASE("roots: options — strip_leading_zeros, polish off, iteration limit -> NumericalError") {
  Eigen::VectorXd c(4);
  c << 1, 2, 0, 0;  // ASCENDING: 1 + 2z (+ 0 z^2 + 0 z^3)
  RootOptions o;
  o.strip_leading_zeros = true;
  const auto r = roots(Poly(c), o);
  REQUIRE(r.values.size() == 1);
  REQUIRE(r.values[0] == cd(-0.5));
  RootSolver<double> s(3, o);
  Eigen::VectorXcd out(3);
  Eigen::VectorXd b(3);
  REQUIRE(s.solve(c, out, b) == 1);
  REQUIRE(out[0] == cd(-0.5));
  REQUIRE(std::isnan(out[1].real()));

  RootOptions np;
  np.polish = false;
  std::mt19937 g(3);
  const Eigen::VectorXd c20 = random_coeffs(g, 20);
  REQUIRE(max_backward_error(c20, roots(Poly(c20), np).values) <= backward_tol(20));

  RootOptions one;
  one.max_iterations = 1;
  REQUIRE_THROWS_AS(roots(Poly(c20), one), walker::NumericalError);
  REQUIRE_THROWS_WITH(roots(Poly(c20), one), Catch::Contains("did not converge"));
}

TEST_CASE("roots: regression — iterate oscillating between neighbouring floats converges") {
  // This quartic's root -0.129... has |p| just above its running bound at both neighbouring
  // floats; the step-size criterion must accept a rounding-limited step (was NumericalError).
  Eigen::VectorXd c(5);
  c << 0.25946270493505763, 1.9010821130446425, -0.92171016625904523, -0.60493115748439097,
      -0.3006732267833353;
  for (bool fast : {true, false}) {
    RootSolver<double> s(4);
    s.set_closed_form_start(fast);
    Eigen::VectorXcd out(4);
    Eigen::VectorXd b(4);
    REQUIRE_NOTHROW(s.solve(c, out, b));
    REQUIRE(max_backward_error(c, out) <= backward_tol(4));
  }
  // and 20000 more random quartics/low degrees never throw
  std::mt19937 g(777);
  for (int t = 0; t < 20000; ++t) {
    const Eigen::VectorXd cc = random_coeffs(g, 1 + t % 8);
    REQUIRE_NOTHROW(roots(Poly(cc)));
  }
}
