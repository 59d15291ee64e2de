// walker's compiled instances: the biped analyses on the CVODE layer (double; needs SUNDIALS).
#define WALKER_INSTANTIATE_biped_balancer_simulate 1
#define WALKER_INSTANTIATE_biped_gait_feasibility 1
#define WALKER_INSTANTIATE_biped_periodic_motion 1
#include <walker/biped/balancer_simulate.hpp>
#include <walker/biped/gait_feasibility.hpp>
#include <walker/biped/periodic_motion.hpp>
