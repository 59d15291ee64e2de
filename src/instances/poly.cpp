// walker's compiled instances: the polynomial toolkit walker::poly (double).
#define WALKER_INSTANTIATE_poly_roots 1
#define WALKER_INSTANTIATE_poly_batch 1
#define WALKER_INSTANTIATE_poly_hurwitz 1
#define WALKER_INSTANTIATE_poly_gain_intervals 1
#include <walker/poly/polynomial.hpp>
#include <walker/poly/detail/double_double.hpp>
#include <walker/poly/roots.hpp>
#include <walker/poly/batch.hpp>
#include <walker/poly/hurwitz.hpp>
#include <walker/poly/gain_intervals.hpp>
