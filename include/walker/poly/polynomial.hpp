// walker/poly/polynomial.hpp — a real polynomial value type with error-bounded evaluation.
//
// COEFFICIENT ORDER: ASCENDING.  Polynomial(c) is  c[0] + c[1] z + ... + c[d] z^d.
// (numpy.polyval / numpy.roots / MATLAB use DESCENDING order; use from_descending() and
//  descending() at that boundary.)
//
// A Polynomial never holds NaN/Inf, is never empty and has nominal degree <= kMaxDegree.
// The nominal degree is size-1 even if the leading coefficient is zero (sums can cancel);
// trimmed() drops leading zeros. The zero polynomial is a valid value; root finders reject it.
#pragma once

#include <walker/error.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <type_traits>

namespace walker::poly {

/// Largest nominal degree a Polynomial may have.
inline constexpr Eigen::Index kMaxDegree = 10000;

/// A value together with a rigorous bound on its rounding error: |value - exact| <= error_bound
/// (exact = the polynomial evaluated in exact arithmetic at the given floating-point argument;
/// underflow is not accounted for).
template <class T, class Scalar>
struct Evaluation {
  T value;
  Scalar error_bound;
};

namespace detail {
template <class T>
struct is_complex : std::false_type {};
template <class S>
struct is_complex<std::complex<S>> : std::true_type {};

/// |z|_1 = |Re z| + |Im z| >= |z| (cheap upper bound of the modulus).
template <class S>
inline S abs1(const std::complex<S>& z) {
  return std::abs(z.real()) + std::abs(z.imag());
}
template <class S>
inline S abs1(S x) {
  return std::abs(x);
}
}  // namespace detail

/// Real polynomial with coefficients stored in ASCENDING order of powers.
template <class Scalar = double>
class Polynomial {
  static_assert(std::is_floating_point<Scalar>::value, "Polynomial<Scalar>: Scalar must be real");

 public:
  using Coefficients = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using Complex = std::complex<Scalar>;
  /// Largest allowed nominal degree (same as walker::poly::kMaxDegree).
  static constexpr Eigen::Index kMaxDegree = poly::kMaxDegree;

  /// From ASCENDING coefficients c[0] + c[1] z + ...; throws InvalidArgument if empty,
  /// non-finite, or of degree > kMaxDegree.
  explicit Polynomial(const Eigen::Ref<const Coefficients>& ascending) : c_(ascending) {
    validate("Polynomial", "ascending");
  }

  /// From DESCENDING coefficients (numpy order): d[0] z^n + ... + d[n].
  static Polynomial from_descending(const Eigen::Ref<const Coefficients>& descending) {
    Polynomial p;
    p.c_ = descending;  // validate in the caller's (descending) index order, then reverse
    p.validate("Polynomial::from_descending", "descending");
    p.c_.reverseInPlace();
    return p;
  }

  /// Nominal degree (size - 1), counting leading zeros.
  Eigen::Index degree() const { return c_.size() - 1; }
  /// Coefficient of z^degree() (may be zero).
  Scalar leading() const { return c_[c_.size() - 1]; }
  /// Coefficients, ASCENDING.
  const Coefficients& coefficients() const { return c_; }
  /// Coefficients, DESCENDING (numpy order).
  Coefficients descending() const { return c_.reverse(); }
  /// Copy without leading zero coefficients (keeps at least the constant term).
  Polynomial trimmed() const {
    Eigen::Index n = c_.size();
    while (n > 1 && c_[n - 1] == Scalar(0)) --n;
    Polynomial p;
    p.c_ = c_.head(n);
    return p;
  }
  /// True when every coefficient is zero.
  bool is_zero() const { return (c_.array() == Scalar(0)).all(); }

  /// Horner evaluation at z (T = Scalar or std::complex<Scalar>).
  template <class T>
  T operator()(const T& z) const {
    static_assert(std::is_same<T, Scalar>::value || std::is_same<T, Complex>::value,
                  "Polynomial::operator(): argument must be Scalar or std::complex<Scalar>");
    T y = T(c_[c_.size() - 1]);
    for (Eigen::Index i = c_.size() - 2; i >= 0; --i) y = y * z + c_[i];
    return y;
  }

  /// Horner evaluation with a running rounding-error bound:
  /// real z: Higham, "Accuracy and Stability of Numerical Algorithms" (2002), Alg. 5.1;
  /// complex z: the same recursion with the complex-product bound |fl(xy)-xy| <= sqrt(5)u|xy|
  /// (Brent, Percival & Zimmermann 2007) and |.|_1 in place of |.|:
  ///   |e_i| <= |z||e_{i+1}| + c u |z||y_{i+1}| + u |y_i|,  c = 1 (real), sqrt(5) (complex).
  template <class T>
  Evaluation<T, Scalar> evaluate(const T& z) const {
    static_assert(std::is_same<T, Scalar>::value || std::is_same<T, Complex>::value,
                  "Polynomial::evaluate: argument must be Scalar or std::complex<Scalar>");
    constexpr Scalar u = std::numeric_limits<Scalar>::epsilon() / 2;
    const Scalar cmul = detail::is_complex<T>::value ? Scalar(2.2360679774997898) : Scalar(1);
    const Scalar az = std::abs(z);
    T y = T(c_[c_.size() - 1]);
    Scalar mu = 0;  // running bound / u
    for (Eigen::Index i = c_.size() - 2; i >= 0; --i) {
      mu = az * (mu + cmul * detail::abs1(y));
      y = y * z + c_[i];
      mu += detail::abs1(y);
    }
    // Rounding in the bound's own computation: a relative (1 + 4(n+2)u) safety factor.
    const Scalar safety = Scalar(1) + Scalar(4 * (c_.size() + 2)) * u;
    return {y, u * mu * safety};
  }

  /// d/dz; the derivative of a constant is the zero polynomial of degree 0.
  Polynomial derivative() const {
    Polynomial p;
    if (c_.size() == 1) {
      p.c_ = Coefficients::Zero(1);
      return p;
    }
    p.c_.resize(c_.size() - 1);
    for (Eigen::Index i = 1; i < c_.size(); ++i) p.c_[i - 1] = Scalar(i) * c_[i];
    p.check_finite("Polynomial::derivative");
    return p;
  }

  friend Polynomial operator+(const Polynomial& a, const Polynomial& b) {
    Polynomial p;
    p.c_ = Coefficients::Zero(std::max(a.c_.size(), b.c_.size()));
    p.c_.head(a.c_.size()) += a.c_;
    p.c_.head(b.c_.size()) += b.c_;
    p.check_finite("Polynomial::operator+");
    return p;
  }
  friend Polynomial operator-(const Polynomial& a) {
    Polynomial p;
    p.c_ = -a.c_;
    return p;
  }
  friend Polynomial operator-(const Polynomial& a, const Polynomial& b) { return a + (-b); }
  /// Product (convolution); throws if the degree exceeds kMaxDegree or the result overflows.
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b) {
    const Eigen::Index n = a.c_.size() + b.c_.size() - 1;
    require<InvalidArgument>(n - 1 <= kMaxDegree, "Polynomial::operator*: product degree ",
                             n - 1, " exceeds kMaxDegree = ", kMaxDegree);
    Polynomial p;
    p.c_ = Coefficients::Zero(n);
    for (Eigen::Index i = 0; i < a.c_.size(); ++i)
      for (Eigen::Index j = 0; j < b.c_.size(); ++j) p.c_[i + j] += a.c_[i] * b.c_[j];
    p.check_finite("Polynomial::operator*");
    return p;
  }
  friend Polynomial operator*(const Polynomial& a, Scalar s) {
    require_finite(Eigen::Matrix<Scalar, 1, 1>::Constant(s), "Polynomial::operator*", "scalar");
    Polynomial p;
    p.c_ = a.c_ * s;
    p.check_finite("Polynomial::operator*");
    return p;
  }
  friend Polynomial operator*(Scalar s, const Polynomial& a) { return a * s; }

 private:
  Polynomial() = default;

  void validate(const char* where, const char* name) const {
    require<InvalidArgument>(c_.size() > 0, arg_context(where, name),
                             "is empty (a polynomial needs at least one coefficient)");
    require<InvalidArgument>(c_.size() - 1 <= kMaxDegree, arg_context(where, name), "degree ",
                             c_.size() - 1, " exceeds kMaxDegree = ", kMaxDegree);
    for (Eigen::Index i = 0; i < c_.size(); ++i)
      require<InvalidArgument>(std::isfinite(c_[i]), arg_context(where, name), "coefficient ",
                               i, " is not finite (NaN or Inf)");
  }
  void check_finite(const char* where) const {
    for (Eigen::Index i = 0; i < c_.size(); ++i)
      require<NumericalError>(std::isfinite(c_[i]), where, ": result coefficient ", i,
                              " overflowed (not finite)");
  }

  Coefficients c_;
};

}  // namespace walker::poly
