// walker's compiled instances (double): time-domain integration on SUNDIALS CVODE and the hexapod
// and biped analyses on it (needs SUNDIALS).
// One translation unit: these headers share Eigen's kernels, which one file compiles
// once. Every key is defined before the first include (the headers are #pragma once: a
// header included before its key is set would instantiate nothing).
#define WALKER_INSTANTIATE_ode_integrator 1
#define WALKER_INSTANTIATE_ode_linear 1
#define WALKER_INSTANTIATE_hexapod_simulate 1
#define WALKER_INSTANTIATE_biped_balancer_simulate 1
#define WALKER_INSTANTIATE_biped_gait_feasibility 1
#define WALKER_INSTANTIATE_biped_periodic_motion 1
#include <walker/ode/integrator.hpp>
#include <walker/ode/linear.hpp>
#include <walker/ode/sundials.hpp>
#include <walker/hexapod/simulate.hpp>
#include <walker/biped/balancer_simulate.hpp>
#include <walker/biped/gait_feasibility.hpp>
#include <walker/biped/periodic_motion.hpp>
