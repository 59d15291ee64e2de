// walker's compiled instances (double): dense linear algebra walker::linalg and the hexapod small-
// motion model and its analyses.
// One translation unit for these headers: they share most of Eigen's kernels, which a
// single file compiles once. Every key is defined before the first include (the headers
// are #pragma once: a header included before its key is set would instantiate nothing).
#define WALKER_INSTANTIATE_linalg_detail_balance 1
#define WALKER_INSTANTIATE_linalg_detail_rcond 1
#define WALKER_INSTANTIATE_linalg_assignment 1
#define WALKER_INSTANTIATE_linalg_symmetric 1
#define WALKER_INSTANTIATE_linalg_quadratic_eigen 1
#define WALKER_INSTANTIATE_hexapod_small_motion_model 1
#define WALKER_INSTANTIATE_hexapod_characteristic_roots 1
#define WALKER_INSTANTIATE_hexapod_fast_slow 1
#define WALKER_INSTANTIATE_hexapod_metelitsyn 1
#define WALKER_INSTANTIATE_hexapod_isotropic_model 1
#define WALKER_INSTANTIATE_hexapod_isotropic_quartic 1
#define WALKER_INSTANTIATE_hexapod_frequency_response 1
#include <walker/linalg/detail/balance.hpp>
#include <walker/linalg/detail/rcond.hpp>
#include <walker/linalg/assignment.hpp>
#include <walker/linalg/symmetric.hpp>
#include <walker/linalg/quadratic_eigen.hpp>
#include <walker/hexapod/small_motion_model.hpp>
#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/fast_slow.hpp>
#include <walker/hexapod/metelitsyn.hpp>
#include <walker/hexapod/isotropic_model.hpp>
#include <walker/hexapod/isotropic_quartic.hpp>
#include <walker/hexapod/frequency_response.hpp>
