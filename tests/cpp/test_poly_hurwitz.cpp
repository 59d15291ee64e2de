// Tests of walker/poly/hurwitz.hpp: textbook degenerate cases with known counts, agreement
// with roots() on random polynomials (incl. roots within 1e-8 of the axis), Hurwitz minors.
#include "test_util.hpp"

#include "catch.hpp"

using namespace walker_test;
using namespace walker::poly;

static void check_count(const Poly& p, int left, int imag, int right, bool degenerate) {
  const RouthCount c = routh_count(p);
  INFO("p (descending) = " << p.descending().transpose());
  REQUIRE(c.left == left);
  REQUIRE(c.imaginary == imag);
  REQUIRE(c.right == right);
  REQUIRE(c.degenerate == degenerate);
  REQUIRE(count_right_half_plane(p) == right);
  REQUIRE(is_hurwitz(p) == (right == 0 && imag == 0));
}

TEST_CASE("hurwitz: zero first-column entry cases against their known root counts") {
  // Ogata / Nise textbook: z^4+z^3+2z^2+2z+3 (zero in row s^2): 2 RHP roots
  check_count(desc({1, 1, 2, 2, 3}), 2, 0, 2, true);
  // Nise Ex. 6.2: z^5+2z^4+3z^3+6z^2+5z+3 (zero in row s^3): 2 RHP
  check_count(desc({1, 2, 3, 6, 5, 3}), 3, 0, 2, true);
  // z^5+2z^4+2z^3+4z^2+11z+10: 2 RHP (zero first element in row s^3)
  check_count(desc({1, 2, 2, 4, 11, 10}), 3, 0, 2, true);
  // z^3 + 0 z^2 + z ... : zero a_{n-1}: z^3 + 2z + 5 (1 RHP pair? roots ~ -1.33, .66+-1.8i)
  check_count(desc({1, 0, 2, 5}), 1, 0, 2, true);
  // regular case for contrast
  check_count(desc({1, 2, 3}), 2, 0, 0, false);
  check_count(desc({1, -1, 2}), 0, 0, 2, false);
}

TEST_CASE("hurwitz: rows of zeros (roots symmetric about the origin) against known counts") {
  // z^5+z^4+4z^3+4z^2+3z+3 = (z+1)(z^2+1)(z^2+3): 4 imaginary
  check_count(desc({1, 1, 4, 4, 3, 3}), 1, 4, 0, true);
  // (z^2+1)(z+1)
  check_count(desc({1, 1, 1, 1}), 1, 2, 0, true);
  // (z^2+1)^2: 4 imaginary (repeated)
  check_count(desc({1, 0, 2, 0, 1}), 0, 4, 0, true);
  // z(z+1): root at 0
  check_count(desc({1, 1, 0}), 1, 1, 0, true);
  // z^4 - 1 = (z-1)(z+1)(z^2+1)
  check_count(desc({1, 0, 0, 0, -1}), 1, 2, 1, true);
  // (z^2-2z+2)(z^2+2z+2) = z^4+4: roots +-1+-i (symmetric, none imaginary)
  check_count(desc({1, 0, 0, 0, 4}), 2, 0, 2, true);
  // Nise Ex. 6.5: z^5+7z^4+6z^3+42z^2+8z+56: (z+7)(z^4+6z^2+8): 4 imaginary
  check_count(desc({1, 7, 6, 42, 8, 56}), 1, 4, 0, true);
  // (z^2+1)^2 (z^2 - 4) (z + 3): 4 imag, 1 right, 2 left
  check_count(desc({1, 0, 2, 0, 1}) * desc({1, 0, -4}) * desc({1, 3}), 2, 4, 1, true);
  // z^2 and z^3 (all roots at 0), negative leading coefficient normalised
  check_count(desc({1, 0, 0}), 0, 2, 0, true);
  check_count(desc({-1, -3, -2}), 2, 0, 0, false);
  // nonzero constant: no roots, Hurwitz vacuously
  check_count(desc({5}), 0, 0, 0, false);
}

TEST_CASE("hurwitz: routh_array first column sign changes equal the RHP count (regular cases)") {
  std::mt19937 g(41);
  int regular = 0;
  for (int t = 0; t < 500; ++t) {
    const Poly p(random_coeffs(g, 1 + t % 10));
    const RouthCount c = routh_count(p);
    if (c.degenerate) continue;
    ++regular;
    const Eigen::MatrixXd R = routh_array(p);
    int changes = 0;
    for (Eigen::Index i = 0; i + 1 < R.rows(); ++i)
      if ((R(i, 0) > 0) != (R(i + 1, 0) > 0)) ++changes;
    REQUIRE(changes == c.right);
  }
  REQUIRE(regular > 400);
  const Eigen::MatrixXd R = routh_array(desc({1, 2, 3, 4}));
  REQUIRE(R(0, 0) == 1);
  REQUIRE(R(1, 0) == 2);
  REQUIRE(R(2, 0) == 1);  // (2*3 - 1*4)/2
  REQUIRE(R(3, 0) == 4);
}

TEST_CASE("hurwitz: is_hurwitz agrees with the sign of max Re(roots) on 10^4 random polynomials") {
  std::mt19937 g(77);
  std::uniform_real_distribution<double> U(-1, 1), E(-8, -0.5);
  int near_axis = 0;
  for (int t = 0; t < 10000; ++t) {
    const int n = 1 + t % 12;
    Eigen::VectorXd c;
    double designed_max = -1e300;
    if (t % 2 == 0) {
      c = random_coeffs(g, n);
    } else {
      // designed roots, one real part within 1e-8..0.3 of the axis (either side)
      std::vector<cd> r;
      while (static_cast<int>(r.size()) < n) {
        double re = U(g) * 2;
        if (r.empty()) re = (U(g) > 0 ? 1 : -1) * std::pow(10.0, E(g));
        if (static_cast<int>(r.size()) + 1 < n && U(g) > 0) {
          const double im = 0.2 + std::abs(U(g)) * 2;
          r.push_back(cd(re, im));
          r.push_back(cd(re, -im));
        } else {
          r.push_back(cd(re, 0));
        }
        designed_max = std::max(designed_max, re);
      }
      c = real_coeffs_from_roots(r);
      if (std::abs(designed_max) < 1e-6) ++near_axis;
    }
    const Poly p(c);
    const auto rt = roots(p);
    const double maxre = rt.values[0].real();
    const RouthCount rc = routh_count(p);
    INFO("trial " << t << " coeffs " << c.transpose() << " max Re " << maxre);
    REQUIRE(rc.left + rc.imaginary + rc.right == n);
    if (std::abs(maxre) > 4 * rt.error_bound[0]) {  // the roots' sign is certain
      REQUIRE(is_hurwitz(p) == (maxre < 0));
      int right = 0;
      for (Eigen::Index i = 0; i < n; ++i)
        if (rt.values[i].real() > 4 * rt.error_bound[i]) ++right;
      // right-half-plane count agrees where every root's sign is certain
      bool all_certain = true;
      for (Eigen::Index i = 0; i < n; ++i)
        if (std::abs(rt.values[i].real()) <= 4 * rt.error_bound[i]) all_certain = false;
      if (all_certain) REQUIRE(rc.right == right);
    }
    if (designed_max > -1e300 && std::abs(designed_max) >= 1e-8)  // vs the designed roots
      REQUIRE(is_hurwitz(p) == (designed_max < 0));
  }
  REQUIRE(near_axis > 200);
}

TEST_CASE("hurwitz: hurwitz_minors all positive iff Hurwitz (random Hurwitz and non-Hurwitz)") {
  std::mt19937 g(5);
  std::uniform_real_distribution<double> U(0.1, 2);
  int hurwitz = 0, not_hurwitz = 0;
  for (int t = 0; t < 2000; ++t) {
    const int n = 1 + t % 8;
    std::vector<cd> r;
    const bool stable = t % 2 == 0;
    while (static_cast<int>(r.size()) < n) {
      const double re = -U(g);
      if (static_cast<int>(r.size()) + 1 < n && U(g) > 1) {
        r.push_back(cd(re, U(g)));
        r.push_back(cd(re, -r.back().imag()));
      } else {
        r.push_back(cd(re, 0));
      }
    }
    if (!stable) {  // move one real root or conjugate pair into the right half-plane
      const cd z0 = r[0];
      for (auto& z : r)
        if (z == z0 || z == std::conj(z0)) z = cd(-z.real(), z.imag());
    }
    std::vector<cd> rr = r;
    const Poly p(real_coeffs_from_roots(rr));
    const Eigen::VectorXd m = hurwitz_minors(p);
    const bool all_pos = (m.array() > 0).all();
    REQUIRE(all_pos == is_hurwitz(p));
    (is_hurwitz(p) ? hurwitz : not_hurwitz)++;
  }
  REQUIRE(hurwitz > 500);
  REQUIRE(not_hurwitz > 500);
  // closed form: z^3 + 2z^2 + 3z + 4: Delta = 2, 2*3 - 4 = 2, 4*2 = 8
  const Eigen::VectorXd m = hurwitz_minors(desc({1, 2, 3, 4}));
  REQUIRE(m[0] == Approx(2));
  REQUIRE(m[1] == Approx(2));
  REQUIRE(m[2] == Approx(8));
}

TEST_CASE("hurwitz: stability_degree = -max Re(roots)") {
  REQUIRE(stability_degree(desc({1, 3, 2})) == Approx(1));      // roots -1, -2
  REQUIRE(stability_degree(desc({1, 2, 5})) == Approx(1));      // -1 +- 2i
  REQUIRE(stability_degree(desc({1, -1})) == Approx(-1));       // root +1
}

TEST_CASE("hurwitz: near-degenerate sign decisions are resolved in double-double") {
  // (z^2 + 1 + d)(z + 1) with tiny d: an exact-looking row of zeros that is not exact
  for (double d : {1e-12, -1e-12, 1e-15}) {
    const Poly p = desc({1, 0, 1 + d}) * desc({1, 1});
    const RouthCount c = routh_count(p);
    REQUIRE(c.left + c.imaginary + c.right == 3);
    REQUIRE(c.right == 0);
  }
  // a root pair at +-1e-9 + i: tiny but certain RHP pair
  const Poly q(real_coeffs_from_roots({cd(1e-9, 1), cd(1e-9, -1), cd(-1)}));
  REQUIRE(routh_count(q).right == 2);
  const Poly s(real_coeffs_from_roots({cd(-1e-9, 1), cd(-1e-9, -1), cd(-1)}));
  REQUIRE(is_hurwitz(s));
}
