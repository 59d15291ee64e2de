// walker's compiled instances (double): dense linear algebra walker::linalg and the polynomial
// toolkit walker::poly.
// One translation unit: these headers share Eigen's kernels, which one file compiles
// once. Every key is defined before the first include (the headers are #pragma once: a
// header included before its key is set would instantiate nothing).
#define WALKER_INSTANTIATE_linalg_detail_balance 1
#define WALKER_INSTANTIATE_linalg_detail_rcond 1
#define WALKER_INSTANTIATE_linalg_assignment 1
#define WALKER_INSTANTIATE_linalg_symmetric 1
#define WALKER_INSTANTIATE_linalg_quadratic_eigen 1
#define WALKER_INSTANTIATE_poly_roots 1
#define WALKER_INSTANTIATE_poly_batch 1
#define WALKER_INSTANTIATE_poly_hurwitz 1
#define WALKER_INSTANTIATE_poly_gain_intervals 1
#include <walker/linalg/detail/balance.hpp>
#include <walker/linalg/detail/rcond.hpp>
#include <walker/linalg/assignment.hpp>
#include <walker/linalg/symmetric.hpp>
#include <walker/linalg/quadratic_eigen.hpp>
#include <walker/poly/polynomial.hpp>
#include <walker/poly/detail/double_double.hpp>
#include <walker/poly/roots.hpp>
#include <walker/poly/batch.hpp>
#include <walker/poly/hurwitz.hpp>
#include <walker/poly/gain_intervals.hpp>
