// walker/poly.hpp — the characteristic-polynomial toolkit walker::poly (umbrella header).
//
// COEFFICIENT ORDER: Polynomial, RootSolver, roots(): ASCENDING (c[0] + c[1] z + ...);
// roots_batch(): DESCENDING rows (numpy layout).
// ROOT ORDER everywhere: real part descending, ties |imag| ascending, conjugate pairs
// adjacent with the positive imaginary part first (pairs exactly conjugate).
#pragma once

#include <walker/poly/polynomial.hpp>      // Polynomial, Evaluation, kMaxDegree
#include <walker/poly/roots.hpp>           // RootOptions, Roots, RootSolver, roots()
#include <walker/poly/batch.hpp>           // roots_batch(), roots_sweep()
#include <walker/poly/hurwitz.hpp>         // RouthCount, routh_count(), is_hurwitz(), ...
#include <walker/poly/gain_intervals.hpp>  // stable_gain_intervals()
