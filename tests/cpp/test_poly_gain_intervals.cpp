// Tests of walker/poly/gain_intervals.hpp: closed-form families, boundaries verified by the
// dominant root crossing the axis, and agreement with a dense k grid on random families.
#include "test_util.hpp"

#include "catch.hpp"

using namespace walker_test;
using namespace walker::poly;

static bool in_set(const StableGainSet& s, double k) {
  for (const auto& i : s.intervals) {
    const bool lo = i.lower_closed ? k >= i.lower : k > i.lower;
    const bool hi = i.upper_closed ? k <= i.upper : k < i.upper;
    if (lo && hi) return true;
  }
  return false;
}

TEST_CASE("gain intervals: z^3 + 2z^2 + z + k is Hurwitz exactly for 0 < k < 2 (omega = 1)") {
  const auto s = stable_gain_intervals(desc({1, 2, 1, 0}), desc({1}), -10, 10);
  REQUIRE(s.intervals.size() == 1);
  REQUIRE(s.intervals[0].lower == 0);
  REQUIRE(std::abs(s.intervals[0].upper - 2) <= 2e-12);
  REQUIRE_FALSE(s.intervals[0].lower_closed);
  REQUIRE_FALSE(s.intervals[0].upper_closed);
  bool found = false;
  for (const auto& c : s.crossings)
    if (c.kind == 1) {
      REQUIRE(std::abs(c.k - 2) <= 2e-12);
      REQUIRE(std::abs(c.omega - 1) <= 1e-12);
      found = true;
    }
  REQUIRE(found);
}

TEST_CASE("gain intervals: closed ends at kmin/kmax, empty sets, degree drop") {
  // z^2 + z + k: Hurwitz for k > 0; on [1, 3] the whole closed interval
  const auto a = stable_gain_intervals(desc({1, 1, 0}), desc({1}), 1, 3);
  REQUIRE(a.intervals.size() == 1);
  REQUIRE(a.intervals[0].lower == 1);
  REQUIRE(a.intervals[0].upper == 3);
  REQUIRE(a.intervals[0].lower_closed);
  REQUIRE(a.intervals[0].upper_closed);
  // z^2 - z + k: never Hurwitz
  REQUIRE(stable_gain_intervals(desc({1, -1, 0}), desc({1}), -5, 5).intervals.empty());
  // (1-k) z^2 + z + 1 = z^2 + z + 1 + k(-z^2): stable for k < 1; at k = 1 degree drops to
  // z + 1 (Hurwitz), for k > 1 one root in the RHP -> (-inf..1] closed at the drop
  const auto d = stable_gain_intervals(desc({1, 1, 1}), desc({-1, 0, 0}), -2, 2);
  REQUIRE(d.intervals.size() == 1);
  REQUIRE(d.intervals[0].lower == -2);
  REQUIRE(d.intervals[0].upper == 1);
  REQUIRE(d.intervals[0].upper_closed);
  bool drop = false;
  for (const auto& c : d.crossings) drop = drop || (c.kind == 2 && c.k == 1);
  REQUIRE(drop);
  // single point kmin == kmax
  const auto pnt = stable_gain_intervals(desc({1, 2, 1, 0}), desc({1}), 1, 1);
  REQUIRE(pnt.intervals.size() == 1);
  REQUIRE(pnt.intervals[0].lower == 1);
  REQUIRE(pnt.intervals[0].upper == 1);
}

TEST_CASE("gain intervals: two stable windows (z^4 + ... family) verified on a grid") {
  // p0 + k p1 with p1 = z^2+... chosen so stability comes and goes
  const Poly p0 = desc({1, 1, 6, 2, 4}), p1 = desc({0, 1, -3, 1, 0});
  const auto s = stable_gain_intervals(p0, p1, -20, 20);
  for (double k = -20; k <= 20; k += 0.01) {
    const bool expect = is_hurwitz(p0 + k * p1);
    bool near_boundary = false;
    for (const auto& c : s.crossings) near_boundary = near_boundary || std::abs(c.k - k) < 1e-9;
    if (!near_boundary) REQUIRE(in_set(s, k) == expect);
  }
}

TEST_CASE("gain intervals: random affine families (degree 2-6) vs a dense k grid and roots") {
  std::mt19937 g(2718);
  std::uniform_real_distribution<double> U(-1, 1);
  int with_boundary = 0, transversal = 0;
  for (int t = 0; t < 150; ++t) {
    const int n = 2 + t % 5;
    // p0 Hurwitz-ish (positive coefficients) so that intervals are non-trivial
    Eigen::VectorXd c0 = random_coeffs(g, n).cwiseAbs().array() + 0.1;
    const Poly p0(c0);
    const Poly p1(random_coeffs(g, std::max(0, n - 1 - t % 2)));
    const double kmin = -5, kmax = 5;
    const auto s = stable_gain_intervals(p0, p1, kmin, kmax);
    INFO("trial " << t);
    // boundaries: p(.; k) has a root at i*omega there, and the RHP count changes across k
    for (const auto& c : s.crossings) {
      if (c.kind == 2) continue;
      ++with_boundary;
      const Poly q = (p0 + c.k * p1).trimmed();
      const auto r = roots(q);
      double dist = 1e300, minre = 1e300;
      for (Eigen::Index i = 0; i < r.values.size(); ++i) {
        dist = std::min(dist, std::abs(r.values[i] - cd(0, c.omega)));
        minre = std::min(minre, std::abs(r.values[i].real()));
      }
      REQUIRE(dist <= 1e-6 * (1 + c.omega));
      REQUIRE(minre <= 1e-7 * (1 + c.omega));
      const double h = 1e-6 * std::max(1.0, std::abs(c.k));
      if (count_right_half_plane(p0 + (c.k - h) * p1) != count_right_half_plane(p0 + (c.k + h) * p1))
        ++transversal;
    }
    // the set against is_hurwitz on a grid away from boundaries
    for (double k = kmin; k <= kmax; k += 0.05) {
      bool near_boundary = false;
      for (const auto& c : s.crossings)
        near_boundary = near_boundary || std::abs(c.k - k) < 1e-6 * std::max(1.0, std::abs(k));
      if (near_boundary) continue;
      const Poly q = p0 + k * p1;
      if (q.is_zero()) continue;
      const bool grid = is_hurwitz(q);
      REQUIRE(in_set(s, k) == grid);
      // and against roots where their sign is clear
      const auto r = roots(q.trimmed());
      if (std::abs(r.values[0].real()) > 1e-6) REQUIRE(grid == (r.values[0].real() < 0));
    }
    // intervals sorted and disjoint
    for (std::size_t i = 0; i + 1 < s.intervals.size(); ++i)
      REQUIRE(s.intervals[i].upper <= s.intervals[i + 1].lower);
  }
  REQUIRE(with_boundary > 50);
  REQUIRE(transversal >= with_boundary * 9 / 10);  // crossings, not tangencies, generically
}
