// walker/linalg.hpp — dense linear algebra for walker's models (umbrella header).
//
//   walker/linalg/quadratic_eigen.hpp   quadratic eigenvalue problem (z²M + zD + K)x = 0:
//                                       QepMethod, QepOptions, QepResult, quadratic_eigen(),
//                                       QuadraticEigenSolver (reusable workspace for sweeps)
//   walker/linalg/symmetric.hpp         sym/asym parts, symmetry and definiteness checks,
//                                       extreme eigenvalues, sigma_max
//   walker/linalg/assignment.hpp        Hungarian assignment, multiset matching of root sets
#pragma once

#include <walker/linalg/assignment.hpp>
#include <walker/linalg/quadratic_eigen.hpp>
#include <walker/linalg/symmetric.hpp>
