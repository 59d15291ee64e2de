// walker/walker.hpp — umbrella header: everything walker offers.
//
// Domains (one folder each, one idea per header):
//   walker/poly     characteristic polynomials: roots, Hurwitz tests, stable gain intervals
//   walker/linalg   quadratic eigenvalue problems, symmetric-matrix helpers, assignment
//   walker/ode      SUNDIALS CVODE integration (6.x and 7.x)
//   walker/hexapod  small motions of a walking machine with force feedback
//   walker/biped    the biped balancer: comfortable gait, reduced model (4.7), periodic gait
//   walker/locus    root loci and exact stability boundaries of QEP families over a gain
// Errors: walker/error.hpp (one walker::Error hierarchy, thrown everywhere).
// walker/core.hpp is the same without the time domain (no SUNDIALS); walker/instance.hpp says
// how the analyses are compiled (on use, header-only; or once, in walker::compiled).
#pragma once

#include "walker/biped.hpp"
#include "walker/error.hpp"
#include "walker/hexapod.hpp"
#include "walker/linalg.hpp"
#include "walker/locus.hpp"
#include "walker/ode.hpp"
#include "walker/poly.hpp"
