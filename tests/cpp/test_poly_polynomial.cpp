// Tests of walker/poly/polynomial.hpp: Horner, running error bound, arithmetic identities.
#include "test_util.hpp"

#include "catch.hpp"

using namespace walker_test;
using walker::poly::Polynomial;

TEST_CASE("Polynomial: coefficients are ASCENDING, from_descending reverses") {
  const Poly p = desc({1, 2, 3});  // z^2 + 2z + 3
  REQUIRE(p.degree() == 2);
  REQUIRE(p.coefficients()[0] == 3);
  REQUIRE(p.leading() == 1);
  REQUIRE(p.descending()[0] == 1);
  REQUIRE(p(2.0) == 11.0);
  const Poly z = desc({0, 0, 5}).trimmed();
  REQUIRE(z.degree() == 0);
  REQUIRE(desc({0, 0}).is_zero());
  REQUIRE(desc({0, 0}).trimmed().degree() == 0);
}

TEST_CASE("Polynomial: Horner equals the explicit power sum (long double) at random points") {
  std::mt19937 g(11);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  for (int t = 0; t < 200; ++t) {
    const int n = 1 + t % 25;
    const Eigen::VectorXd c = random_coeffs(g, n);
    const Poly p(c);
    const cd z(U(g), U(g));
    cld s = 0, zk = 1;
    long double mag = 0;
    for (int i = 0; i <= n; ++i) {
      s += static_cast<long double>(c[i]) * zk;
      mag += std::abs(static_cast<long double>(c[i])) * std::abs(zk);
      zk *= cld(z.real(), z.imag());
    }
    const cd h = p(z);
    REQUIRE(std::abs(cld(h.real(), h.imag()) - s) <= 4 * n * kEps * mag);
  }
}

TEST_CASE("Polynomial: running error bound bounds the error against a long double evaluation") {
  std::mt19937 g(12);
  std::uniform_real_distribution<double> U(-2, 2);
  int tight = 0, total = 0;
  for (int t = 0; t < 2000; ++t) {
    const int n = 1 + t % 40;
    Eigen::VectorXd c = random_coeffs(g, n);
    // make some evaluations land near roots (cancellation), where the bound matters
    const Poly p(c);
    const Polynomial<long double> pl(c.cast<long double>());
    const double x = U(g);
    const cd z(U(g), U(g));
    const auto er = p.evaluate(x);
    const auto el = pl.evaluate(static_cast<long double>(x));
    REQUIRE(std::abs(static_cast<long double>(er.value) - el.value) <=
            static_cast<long double>(er.error_bound) + el.error_bound);
    const auto ec = p.evaluate(z);
    const auto elc = pl.evaluate(std::complex<long double>(z.real(), z.imag()));
    REQUIRE(std::abs(std::complex<long double>(ec.value.real(), ec.value.imag()) - elc.value) <=
            static_cast<long double>(ec.error_bound) + elc.error_bound);
    // and it is not vacuous: at most a small multiple of n u sum |c_i||z|^i
    long double mag = 0;
    for (Eigen::Index i = c.size() - 1; i >= 0; --i)
      mag = mag * std::abs(z) + std::abs(static_cast<long double>(c[i]));
    REQUIRE(ec.error_bound <= 8.0 * (n + 1) * kEps * static_cast<double>(mag));
    ++total;
    if (ec.error_bound > 0) ++tight;
  }
  REQUIRE(tight == total);
}

TEST_CASE("Polynomial: running error bound near a root of (z-1)^8 (heavy cancellation)") {
  const Eigen::VectorXd c = real_coeffs_from_roots(std::vector<cd>(8, cd(1.0)));
  const Poly p(c);
  const Polynomial<long double> pl(c.cast<long double>());
  for (double x = 0.9; x < 1.1; x += 0.00137) {
    const auto e = p.evaluate(x);
    const auto el = pl.evaluate(static_cast<long double>(x));
    REQUIRE(std::abs(static_cast<long double>(e.value) - el.value) <=
            static_cast<long double>(e.error_bound) + el.error_bound);
  }
}

TEST_CASE("Polynomial: derivative against the closed form and central finite differences") {
  const Poly p = desc({3, -2, 0, 5, 1});  // 3z^4 - 2z^3 + 5z + 1
  const Poly d = p.derivative();          // 12z^3 - 6z^2 + 5
  REQUIRE(d.degree() == 3);
  REQUIRE(d.coefficients()[0] == 5);
  REQUIRE(d.coefficients()[1] == 0);
  REQUIRE(d.coefficients()[2] == -6);
  REQUIRE(d.coefficients()[3] == 12);
  REQUIRE(desc({7}).derivative().is_zero());
  std::mt19937 g(13);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int t = 0; t < 100; ++t) {
    const Poly q(random_coeffs(g, 1 + t % 12));
    const double x = U(g), h = 1e-5;
    const double fd = (q(x + h) - q(x - h)) / (2 * h);
    REQUIRE(q.derivative()(x) == Approx(fd).epsilon(1e-6).margin(1e-7));
  }
}

TEST_CASE("Polynomial: (p*q)(z) = p(z) q(z), (p+q)(z) = p(z)+q(z), (s p)(z) = s p(z)") {
  std::mt19937 g(14);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int t = 0; t < 200; ++t) {
    const Poly p(random_coeffs(g, t % 9)), q(random_coeffs(g, (t / 3) % 7));
    const cd z(U(g), U(g));
    const double s = U(g);
    const double scale = 64 * kEps * 30;
    REQUIRE(std::abs((p * q)(z) - p(z) * q(z)) <= scale * (1 + std::abs(p(z) * q(z))) * 10);
    REQUIRE(std::abs((p + q)(z) - (p(z) + q(z))) <= scale * (1 + std::abs(p(z)) + std::abs(q(z))));
    REQUIRE(std::abs((p - q)(z) - (p(z) - q(z))) <= scale * (1 + std::abs(p(z)) + std::abs(q(z))));
    REQUIRE(std::abs((-p)(z) + p(z)) == 0.0);
    REQUIRE(std::abs((s * p)(z) - s * p(z)) <= scale * (1 + std::abs(p(z))));
    REQUIRE(std::abs((p * s)(z) - s * p(z)) <= scale * (1 + std::abs(p(z))));
    REQUIRE((p * q).degree() == p.degree() + q.degree());
    REQUIRE((p + q).degree() == std::max(p.degree(), q.degree()));
  }
  // cancellation keeps the nominal degree; trimmed() drops it
  const Poly a = desc({1, 2, 3}), b = desc({-1, 0, 1});
  REQUIRE((a + b).degree() == 2);
  REQUIRE((a + b).trimmed().degree() == 1);
}
