// Bad input across walker::poly: the right exception type, a message naming the argument.
#include "test_util.hpp"

#include "catch.hpp"

using namespace walker_test;
using namespace walker::poly;

TEST_CASE("errors: Polynomial rejects empty, NaN, Inf and degree > kMaxDegree") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  REQUIRE_THROWS_AS(Poly(Eigen::VectorXd(0)), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(Poly(Eigen::VectorXd(0)), Catch::Contains("'ascending'") && Catch::Contains("empty"));
  Eigen::VectorXd c(3);
  c << 1, nan, 2;
  REQUIRE_THROWS_AS(Poly(c), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(Poly(c), Catch::Contains("'ascending'") && Catch::Contains("coefficient 1") &&
                                   Catch::Contains("not finite"));
  c << 1, 2, inf;
  REQUIRE_THROWS_WITH(Poly::from_descending(c),
                      Catch::Contains("'descending'") && Catch::Contains("coefficient 2"));
  REQUIRE_THROWS_AS(Poly(Eigen::VectorXd::Ones(kMaxDegree + 2)), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(Poly(Eigen::VectorXd::Ones(kMaxDegree + 2)), Catch::Contains("kMaxDegree"));
  REQUIRE_NOTHROW(Poly(Eigen::VectorXd::Ones(kMaxDegree + 1)));
  const Poly big(Eigen::VectorXd::Ones(6000));
  REQUIRE_THROWS_AS(big * big, walker::InvalidArgument);
  REQUIRE_THROWS_AS(desc({1e300, 1}) * desc({1e300}), walker::NumericalError);
}

TEST_CASE("errors: roots of zero / constant / zero-leading polynomials") {
  REQUIRE_THROWS_AS(roots(desc({0, 0, 0})), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(roots(desc({0, 0, 0})), Catch::Contains("roots: argument 'p'") &&
                                                   Catch::Contains("zero polynomial"));
  REQUIRE_THROWS_WITH(roots(desc({5})), Catch::Contains("'p'") && Catch::Contains("no roots"));
  REQUIRE_THROWS_AS(roots(desc({0, 1, 2})), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(roots(desc({0, 1, 2})),
                      Catch::Contains("roots: argument 'p': leading coefficient is zero "
                                      "(pass strip_leading_zeros to drop it)"));
  RootOptions o;
  o.strip_leading_zeros = true;
  REQUIRE_THROWS_WITH(roots(desc({0, 0, 2}), o), Catch::Contains("after stripping"));
  o.max_iterations = 0;
  REQUIRE_THROWS_WITH(roots(desc({1, 2}), o), Catch::Contains("max_iterations"));
}

TEST_CASE("errors: RootSolver::solve dimension and value checks") {
  RootSolver<double> s(3);
  Eigen::VectorXd c(4);
  c << 1, 2, 3, 4;
  Eigen::VectorXcd out(2);
  Eigen::VectorXd b(3);
  REQUIRE_THROWS_AS(s.solve(c, out, b), walker::DimensionError);
  REQUIRE_THROWS_WITH(s.solve(c, out, b), Catch::Contains("'out'"));
  Eigen::VectorXcd out3(3);
  Eigen::VectorXd b2(2);
  REQUIRE_THROWS_WITH(s.solve(c, out3, b2), Catch::Contains("'bound'"));
  c[1] = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(s.solve(c, out3, b), Catch::Contains("'ascending'") && Catch::Contains("not finite"));
  REQUIRE_THROWS_AS(RootSolver<double>(-1), walker::InvalidArgument);
}

TEST_CASE("errors: hurwitz functions and stable_gain_intervals validate their arguments") {
  REQUIRE_THROWS_AS(routh_count(desc({0, 0})), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(is_hurwitz(desc({0})), Catch::Contains("'p'") && Catch::Contains("zero polynomial"));
  REQUIRE_THROWS_WITH(routh_array(desc({0, 0})), Catch::Contains("routh_array"));
  REQUIRE_THROWS_WITH(hurwitz_minors(desc({0, 0})), Catch::Contains("hurwitz_minors"));
  REQUIRE_THROWS_WITH(stability_degree(desc({3})), Catch::Contains("'p'"));
  const Poly p0 = desc({1, 2, 1}), p1 = desc({1});
  REQUIRE_THROWS_AS(stable_gain_intervals(p0, p1, 2, 1), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(stable_gain_intervals(p0, p1, 2, 1), Catch::Contains("'kmin'") && Catch::Contains("kmax"));
  REQUIRE_THROWS_WITH(stable_gain_intervals(p0, p1, std::numeric_limits<double>::quiet_NaN(), 1),
                      Catch::Contains("'kmin'") && Catch::Contains("not finite"));
  REQUIRE_THROWS_WITH(stable_gain_intervals(p0, p1, 0, std::numeric_limits<double>::infinity()),
                      Catch::Contains("'kmax'"));
  REQUIRE_THROWS_WITH(stable_gain_intervals(p0, desc({0, 0}), 0, 1),
                      Catch::Contains("'p1'") && Catch::Contains("zero polynomial"));
}
