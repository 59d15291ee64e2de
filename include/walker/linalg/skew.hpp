// walker/linalg/skew.hpp — the cross-product matrix [a]×, [a]× b = a × b (the −[r]× block of a
// foot's L_i = [E, −[r_i]×] in (1.1) of the hexapod paper, the body's [ρ]× of the biped).
#pragma once

#include <Eigen/Core>

namespace walker::linalg {

/// [a]× = [[0, −a_z, a_y], [a_z, 0, −a_x], [−a_y, a_x, 0]] for a 3-vector a.
template <class Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 3> skew(const Eigen::MatrixBase<Derived>& a) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 3)
  Eigen::Matrix<typename Derived::Scalar, 3, 3> m;
  m << 0, -a.z(), a.y(),  //
      a.z(), 0, -a.x(),   //
      -a.y(), a.x(), 0;
  return m;
}

}  // namespace walker::linalg
