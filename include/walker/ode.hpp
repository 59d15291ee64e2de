// walker/ode.hpp — time-domain integration on SUNDIALS CVODE.
#pragma once

#include "walker/ode/integrator.hpp"
#include "walker/ode/linear.hpp"
#include "walker/ode/sundials.hpp"
