// walker/poly/detail/double_double.hpp — minimal double-double arithmetic (~106-bit
// significand) for the sign decisions of the Routh/Sturm recurrences in hurwitz.hpp.
// Algorithms: Dekker (1971) / Knuth TwoSum / FMA-based TwoProd, as in Hida, Li & Bailey,
// "Library for double-double and quad-double arithmetic" (QD, 2000). Relative error of each
// operation <= ~4u^2, u = 2^-53 (the "sloppy" add is not used: accurate add, QD eq. 2.9).
#pragma once

#include <cmath>
#include <limits>

namespace walker::poly::detail {

struct DoubleDouble {
  double hi = 0, lo = 0;
  DoubleDouble() = default;
  DoubleDouble(double x) : hi(x), lo(0) {}  // NOLINT: implicit from double by design
  DoubleDouble(double h, double l) : hi(h), lo(l) {}
  explicit operator double() const { return hi + lo; }
};

inline DoubleDouble two_sum(double a, double b) {
  const double s = a + b, bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
inline DoubleDouble quick_two_sum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}
inline DoubleDouble two_prod(double a, double b) {
  const double p = a * b;
  return {p, std::fma(a, b, -p)};
}

inline DoubleDouble operator+(const DoubleDouble& a, const DoubleDouble& b) {
  DoubleDouble s = two_sum(a.hi, b.hi), t = two_sum(a.lo, b.lo);
  s.lo += t.hi;
  s = quick_two_sum(s.hi, s.lo);
  s.lo += t.lo;
  return quick_two_sum(s.hi, s.lo);
}
inline DoubleDouble operator-(const DoubleDouble& a) { return {-a.hi, -a.lo}; }
inline DoubleDouble operator-(const DoubleDouble& a, const DoubleDouble& b) { return a + (-b); }
inline DoubleDouble operator*(const DoubleDouble& a, const DoubleDouble& b) {
  DoubleDouble p = two_prod(a.hi, b.hi);
  p.lo += a.hi * b.lo + a.lo * b.hi;
  return quick_two_sum(p.hi, p.lo);
}
inline DoubleDouble operator/(const DoubleDouble& a, const DoubleDouble& b) {
  // long division, QD's accurate dd / dd
  const double q1 = a.hi / b.hi;
  DoubleDouble r = a - DoubleDouble(q1) * b;
  const double q2 = r.hi / b.hi;
  r = r - DoubleDouble(q2) * b;
  const double q3 = r.hi / b.hi;
  DoubleDouble q = quick_two_sum(q1, q2);
  return q + DoubleDouble(q3);
}
inline DoubleDouble& operator+=(DoubleDouble& a, const DoubleDouble& b) { return a = a + b; }
inline DoubleDouble& operator-=(DoubleDouble& a, const DoubleDouble& b) { return a = a - b; }
inline DoubleDouble& operator*=(DoubleDouble& a, const DoubleDouble& b) { return a = a * b; }

inline bool operator<(const DoubleDouble& a, const DoubleDouble& b) {
  return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo);
}
inline bool operator>(const DoubleDouble& a, const DoubleDouble& b) { return b < a; }
inline bool operator<=(const DoubleDouble& a, const DoubleDouble& b) { return !(b < a); }
inline bool operator>=(const DoubleDouble& a, const DoubleDouble& b) { return !(a < b); }
inline bool operator==(const DoubleDouble& a, const DoubleDouble& b) {
  return a.hi == b.hi && a.lo == b.lo;
}
inline bool operator!=(const DoubleDouble& a, const DoubleDouble& b) { return !(a == b); }

inline DoubleDouble abs(const DoubleDouble& a) { return a.hi < 0 ? -a : a; }
inline int sign(const DoubleDouble& a) { return a.hi > 0 ? 1 : (a.hi < 0 ? -1 : 0); }

/// Unit roundoff of an arithmetic type for the error bounds of the Routh/Sturm recurrences.
template <class T>
struct unit_roundoff {
  static constexpr double value = std::numeric_limits<T>::epsilon() / 2;
};
template <>
struct unit_roundoff<DoubleDouble> {
  static constexpr double value = 4.0 * 1.232595164407831e-32;  // 4 u^2, u = 2^-53
};

}  // namespace walker::poly::detail
