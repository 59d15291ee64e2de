// walker's compiled instances: time-domain integration on SUNDIALS CVODE (double).
#define WALKER_INSTANTIATE_ode_integrator 1
#define WALKER_INSTANTIATE_ode_linear 1
#include <walker/ode/integrator.hpp>
#include <walker/ode/linear.hpp>
#include <walker/ode/sundials.hpp>
