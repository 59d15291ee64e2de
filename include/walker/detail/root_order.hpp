// walker/detail/root_order.hpp — the one order in which walker returns roots (polynomial roots,
// QEP eigenvalues, dominant roots, the isotropic model's roots): real part DESCENDING (the
// dominant root first), ties by |imag| ASCENDING, then imag DESCENDING (a conjugate pair with
// its +imag member first).
#pragma once

#include <cmath>
#include <complex>

namespace walker::detail {

/// True if the root (re_a, im_a) comes before (re_b, im_b) in walker's root order.
template <class Scalar>
bool root_order_less(const Scalar& re_a, const Scalar& im_a, const Scalar& re_b,
                     const Scalar& im_b) {
  using std::abs;
  if (re_a != re_b) return re_a > re_b;
  const Scalar ia = abs(im_a), ib = abs(im_b);
  if (ia != ib) return ia < ib;
  return im_a > im_b;
}

template <class Scalar>
bool root_order_less(const std::complex<Scalar>& a, const std::complex<Scalar>& b) {
  return root_order_less(a.real(), a.imag(), b.real(), b.imag());
}

}  // namespace walker::detail
