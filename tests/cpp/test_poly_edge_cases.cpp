// Numerical edge cases of walker::poly with their stated behaviour: roots exactly on
// the imaginary axis (routh_count / is_hurwitz / stability_degree), repeated roots (roots()
// and its error bounds against the exact roots of the closed forms).
#include "test_util.hpp"

#include "catch.hpp"

#include <cmath>
#include <complex>
#include <vector>

using namespace walker_test;
using namespace walker::poly;

namespace {

// distance from z to the nearest of the exact roots
double edge_poly_distance(cd z, const std::vector<cd>& exact) {
  double best = std::numeric_limits<double>::infinity();
  for (const cd& r : exact) best = std::min(best, std::abs(z - r));
  return best;
}

// the stated contract of error_bound: finite and >= the true error, for every root
void edge_poly_check_bounds(const Poly& p, const std::vector<cd>& exact, double max_bound) {
  const Roots<double> r = roots(p);
  INFO("p (descending) = " << p.descending().transpose());
  REQUIRE(r.values.size() == static_cast<Eigen::Index>(exact.size()));
  for (Eigen::Index i = 0; i < r.values.size(); ++i) {
    INFO("root " << i << " = " << r.values[i] << ", error_bound " << r.error_bound[i]);
    CHECK(std::isfinite(r.error_bound[i]));
    CHECK(edge_poly_distance(r.values[i], exact) <= r.error_bound[i]);
    CHECK(r.error_bound[i] <= max_bound);
  }
}

}  // namespace

TEST_CASE("poly edge: a root pair exactly at +-i omega (closed form) is on the axis: routh "
          "counts 2 imaginary, is_hurwitz false, stability_degree exactly +0") {
  for (double w : {1.0, 0.5, 3.0, 1e3}) {
    // (z^2 + w^2)(z + 1)(z + 2): roots +-i w (exactly on the axis), -1, -2
    const Poly p = desc({1, 0, w * w}) * desc({1, 3, 2});
    INFO("omega = " << w);
    const RouthCount rc = routh_count(p);
    CHECK(rc.left == 2);
    CHECK(rc.imaginary == 2);
    CHECK(rc.right == 0);
    CHECK(rc.degenerate);
    CHECK_FALSE(is_hurwitz(p));
    const double sd = stability_degree(p);
    CHECK(sd == 0.0);
    CHECK_FALSE(std::signbit(sd));  // +0, not -0
  }
}

TEST_CASE("poly edge: a double pair at +-i, (z^2+1)^2, gives stability_degree exactly 0 "
          "although the computed real parts are +-7e-9 (eps^(1/2)), with honest error bounds") {
  const Poly p = desc({1, 0, 1}) * desc({1, 0, 1});
  const RouthCount rc = routh_count(p);
  CHECK(rc.imaginary == 4);
  CHECK(rc.right == 0);
  CHECK_FALSE(is_hurwitz(p));
  CHECK(stability_degree(p) == 0.0);  // before the fix: -7.45e-9 (from the computed roots)
  const std::vector<cd> exact{cd(0, 1), cd(0, 1), cd(0, -1), cd(0, -1)};
  edge_poly_check_bounds(p, exact, 1e-6);
  // the computed roots themselves are off by ~sqrt(eps): roots() does not pretend otherwise
  const Roots<double> r = roots(p);
  for (Eigen::Index i = 0; i < 4; ++i) CHECK(std::abs(std::abs(r.values[i].imag()) - 1.0) <= 1e-7);
}

TEST_CASE("poly edge: roots at 0 (exact trailing zeros and a triple pair on the axis) give "
          "stability_degree exactly 0 and error_bound 0 for the zero roots") {
  // z (z + 1)(z + 2): one root exactly 0
  const Poly p = desc({1, 3, 2, 0});
  CHECK(routh_count(p).imaginary == 1);
  CHECK_FALSE(is_hurwitz(p));
  CHECK(stability_degree(p) == 0.0);
  // z^2 (z^2 + 4)^2: double zero root and a double pair at +-2i
  const Poly q = desc({1, 0, 0}) * desc({1, 0, 4}) * desc({1, 0, 4});
  const RouthCount rc = routh_count(q);
  CHECK(rc.imaginary == 6);
  CHECK(rc.left == 0);
  CHECK(rc.right == 0);
  CHECK(stability_degree(q) == 0.0);
  const Roots<double> r = roots(q);
  int zeros = 0;
  for (Eigen::Index i = 0; i < r.values.size(); ++i)
    if (r.values[i] == cd(0, 0)) {
      ++zeros;
      CHECK(r.error_bound[i] == 0.0);
    }
  CHECK(zeros == 2);
  edge_poly_check_bounds(q, {cd(0), cd(0), cd(0, 2), cd(0, 2), cd(0, -2), cd(0, -2)}, 1e-6);
  // pure z^2: both roots exactly 0
  CHECK(stability_degree(desc({1, 0, 0})) == 0.0);
}

TEST_CASE("poly edge: an axis pair plus a right-half-plane root is not 'on the axis': "
          "stability_degree is -Re of the RHP root (closed form)") {
  // (z^2 + 1)(z - 0.5): right = 1, imaginary = 2 -> delta = -0.5
  const Poly p = desc({1, 0, 1}) * desc({1, -0.5});
  const RouthCount rc = routh_count(p);
  CHECK(rc.right == 1);
  CHECK(rc.imaginary == 2);
  CHECK(std::abs(stability_degree(p) + 0.5) <= 1e-15);
  // and the opposite side: (z^2 + 1) shifted left by 1e-6 is Hurwitz, delta = 1e-6
  const double s = 1e-6;  // (z + s)^2 + 1
  const Poly h = desc({1, 2 * s, s * s + 1});
  CHECK(is_hurwitz(h));
  CHECK(std::abs(stability_degree(h) - s) <= 1e-15);
}

TEST_CASE("poly edge: (z+1)^4 has finite error bounds containing the true error ("
          "formerly radii 27 and inf), stability_degree ~1") {
  const Poly p = desc({1, 4, 6, 4, 1});
  edge_poly_check_bounds(p, {cd(-1), cd(-1), cd(-1), cd(-1)}, 1e-2);
  CHECK(routh_count(p).left == 4);
  CHECK(is_hurwitz(p));
  // delta within the (eps^(1/4)) accuracy of a quadruple root
  CHECK(std::abs(stability_degree(p) - 1.0) <= 1e-3);
}

TEST_CASE("poly edge: repeated roots of several multiplicities and scales: every error_bound "
          "is finite and contains the distance to the exact root") {
  // (z - 1)^5
  edge_poly_check_bounds(desc({1, -5, 10, -10, 5, -1}), std::vector<cd>(5, cd(1)), 1e-1);
  // (z + 2)^3 (z - 3): triple root and a simple one
  edge_poly_check_bounds(desc({1, 6, 12, 8}) * desc({1, -3}), {cd(-2), cd(-2), cd(-2), cd(3)},
                         1e-3);
  // (z^2 + 2z + 5)^2: double complex pair -1 +- 2i
  edge_poly_check_bounds(desc({1, 2, 5}) * desc({1, 2, 5}),
                         {cd(-1, 2), cd(-1, 2), cd(-1, -2), cd(-1, -2)}, 1e-6);
  // scaled: (z + 1e3)^4 and (z + 1e-3)^3 (the bound is relative to the root's size)
  edge_poly_check_bounds(desc({1, 4e3, 6e6, 4e9, 1e12}), std::vector<cd>(4, cd(-1e3)), 10.0);
  edge_poly_check_bounds(desc({1, 3e-3, 3e-6, 1e-9}), std::vector<cd>(3, cd(-1e-3)), 1e-7);
  // generic degree (Newton-polygon start): (z + 1)^6 (z - 2)
  Poly q = desc({1, -2});
  for (int i = 0; i < 6; ++i) q = q * desc({1, 1});
  std::vector<cd> ex(6, cd(-1));
  ex.push_back(cd(2));
  edge_poly_check_bounds(q, ex, 1e-1);
}

TEST_CASE("poly edge: a subnormal constant term, z^3 + z + c with c = 2.2e-313, 1e-310, 5e-324: "
          "roots converge to +-i and -c (closed form -c (1 - c^2 + ...)), every error_bound "
          "contains its root and is not 0 for the subnormal one") {
  // regression (hypothesis): "Aberth iteration did not converge in 200 iterations".
  // p'/p overflowed next to the subnormal root, and the relative step test could not hold on
  // the subnormal grid.
  for (double c : {2.2250738585e-313, 1e-310, 5e-324}) {
    const Poly p = Poly::from_descending((Eigen::VectorXd(4) << 1.0, 0.0, 1.0, c).finished());
    edge_poly_check_bounds(p, {cd(0, 1), cd(0, -1), cd(-c, 0)}, 1e-14);
    const Roots<double> r = roots(p);
    for (Eigen::Index i = 0; i < 3; ++i)
      if (r.values[i].imag() == 0) {
        CHECK(r.values[i].real() == -c);
        CHECK(r.error_bound[i] > 0);
      }
  }
}

TEST_CASE("poly edge: routh_count with a tiny coefficient next to O(1) ones (1e-100, subnormal) "
          "equals the count of roots far from the axis (numpy's roots as reference)") {
  // regression (hypothesis): the Sturm chain's 1e100-sized quotients left entries
  // within their double-double bounds, which were read as zeros: (2, 2, 1) and (1, 2, 2).
  struct Case { std::vector<double> desc; int left, imaginary, right; };
  const std::vector<Case> cases = {
      {{1.0, 1.1125369292536007e-308, 0.0, 0.0, 0.0, -10.0}, 2, 0, 3},  // z^5 = 10: 1 + 2 right
      {{1.0, 1e-100, 0.0, 1.0, -10.0, 1.0}, 1, 0, 4},  // -1.877, 0.054 +- 1.778i, 1.668, 0.101
      {{1.0, 1e-100, 1.0}, 2, 0, 0},                   // -5e-101 +- i: the chain decides it
      {{1.0, 0.0, 1.0}, 0, 2, 0},                      // +-i exactly
  };
  for (const Case& k : cases) {
    const Poly p = Poly::from_descending(Eigen::Map<const Eigen::VectorXd>(
        k.desc.data(), static_cast<Eigen::Index>(k.desc.size())));
    const RouthCount c = routh_count(p);
    INFO("p (descending) = " << p.descending().transpose());
    CHECK(c.left == k.left);
    CHECK(c.imaginary == k.imaginary);
    CHECK(c.right == k.right);
  }
}
