// walker's compiled instances: dense linear algebra walker::linalg (double).
#define WALKER_INSTANTIATE_linalg_detail_balance 1
#define WALKER_INSTANTIATE_linalg_detail_rcond 1
#define WALKER_INSTANTIATE_linalg_assignment 1
#define WALKER_INSTANTIATE_linalg_symmetric 1
#define WALKER_INSTANTIATE_linalg_quadratic_eigen 1
#include <walker/linalg/detail/balance.hpp>
#include <walker/linalg/detail/rcond.hpp>
#include <walker/linalg/assignment.hpp>
#include <walker/linalg/symmetric.hpp>
#include <walker/linalg/quadratic_eigen.hpp>
