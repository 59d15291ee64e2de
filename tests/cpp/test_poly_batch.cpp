// Tests of walker/poly/batch.hpp: bit-identical across thread counts, equal to roots(),
// errors name the offending row / k, and RootSolver::solve does not allocate.
#include "alloc_counter.hpp"
#include "test_util.hpp"

#include "catch.hpp"

#include <cstdlib>

using namespace walker_test;
using namespace walker::poly;

static RowMatrixXd random_rows(std::mt19937& g, int rows, int n) {
  RowMatrixXd m(rows, n + 1);
  for (int i = 0; i < rows; ++i) m.row(i) = random_coeffs(g, n).transpose();
  return m;
}

TEST_CASE("batch: roots_batch is bit-identical for threads = 1, 2, 3, 0", "[poly][threads]") {
  std::mt19937 g(1);
  for (int n : {1, 2, 4, 7, 20}) {
    const RowMatrixXd m = random_rows(g, 301, n);
    const RowMatrixXcd a = roots_batch(m, 1), b = roots_batch(m, 2), c = roots_batch(m, 3),
                       d = roots_batch(m, 0);
    REQUIRE(a.rows() == 301);
    REQUIRE(a.cols() == n);
    REQUIRE((a.array() == b.array()).all());
    REQUIRE((a.array() == c.array()).all());
    REQUIRE((a.array() == d.array()).all());
  }
}

TEST_CASE("batch: roots_batch rows (DESCENDING) equal roots() of each polynomial") {
  std::mt19937 g(2);
  const RowMatrixXd m = random_rows(g, 200, 6);
  const RowMatrixXcd r = roots_batch(m, 2);
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    const Eigen::VectorXd row = m.row(i).transpose();
    const auto ri = roots(Poly::from_descending(row));
    REQUIRE((r.row(i).transpose().array() == ri.values.array()).all());
    REQUIRE(in_documented_order(r.row(i).transpose()));
  }
  REQUIRE(roots_batch(RowMatrixXd(0, 5)).rows() == 0);
}

TEST_CASE("batch: an error in a worker thread is rethrown naming the first bad row", "[poly][threads]") {
  std::mt19937 g(3);
  RowMatrixXd m = random_rows(g, 100, 4);
  m(70, 0) = 0.0;  // leading coefficient zero (second thread's chunk)
  m(90, 2) = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_AS(roots_batch(m, 2), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(roots_batch(m, 2), Catch::Contains("row 70") &&
                                             Catch::Contains("descending_coeffs") &&
                                             Catch::Contains("leading coefficient is zero"));
  m(10, 3) = std::numeric_limits<double>::infinity();  // now the first bad row is 10
  REQUIRE_THROWS_WITH(roots_batch(m, 2), Catch::Contains("row 10") && Catch::Contains("not finite"));
  REQUIRE_THROWS_WITH(roots_batch(m, 1), Catch::Contains("row 10"));
  REQUIRE_THROWS_AS(roots_batch(m, -1), walker::InvalidArgument);
  REQUIRE_THROWS_AS(roots_batch(RowMatrixXd(3, 1)), walker::DimensionError);
}

TEST_CASE("batch: roots_sweep equals roots(p0 + k p1) and names the k of a degree drop", "[poly][threads]") {
  const Poly p0 = desc({1, 2, 1, 0}), p1 = desc({1});
  Eigen::VectorXd ks = Eigen::VectorXd::LinSpaced(50, -3, 3);
  const RowMatrixXcd s1 = roots_sweep(p0, p1, ks, 1), s2 = roots_sweep(p0, p1, ks, 2);
  REQUIRE((s1.array() == s2.array()).all());
  for (Eigen::Index j = 0; j < ks.size(); ++j) {
    const auto r = roots(p0 + ks[j] * p1);
    REQUIRE((s1.row(j).transpose().array() == r.values.array()).all());
  }
  // (1 - k) z^2 + z + 1: the leading coefficient vanishes at k = 1
  Eigen::VectorXd k2(3);
  k2 << 0, 1, 2;
  REQUIRE_THROWS_AS(roots_sweep(desc({1, 1, 1}), desc({-1, 0, 0}), k2), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(roots_sweep(desc({1, 1, 1}), desc({-1, 0, 0}), k2),
                      Catch::Contains("ks") && Catch::Contains("entry 1") &&
                          Catch::Contains("k = 1"));
  k2[1] = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(roots_sweep(p0, p1, k2), Catch::Contains("'ks'"));
}

TEST_CASE("batch: RootSolver::solve performs no heap allocation once constructed") {
  if (!kCanCountAllocations) {
    WARN("allocation counting unavailable (sanitizer or non-glibc build): not checked");
    return;
  }
  std::mt19937 g(4);
  for (int n : {2, 4, 12, 48}) {
    RootSolver<double> s(n);
    Eigen::VectorXcd out(n);
    Eigen::VectorXd b(n);
    std::vector<Eigen::VectorXd> cs;
    for (int t = 0; t < 50; ++t) cs.push_back(random_coeffs(g, n));
    s.solve(cs[0], out, b);  // warm-up
    const long allocs = count_allocations([&] {
      for (const auto& c : cs) s.solve(c, out, b);
    });
    INFO("degree " << n);
    REQUIRE(allocs == 0);
  }
  // the counter itself works: roots() builds a solver and its result (allocates)
  Eigen::Index nroots = 0;
  const long allocs = count_allocations([&] { nroots = roots(desc({1, 2, 3, 4})).values.size(); });
  REQUIRE(nroots == 3);
  REQUIRE(allocs > 0);
}
