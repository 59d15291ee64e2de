// walker/core.hpp — umbrella header of walker::core: every analysis that needs no SUNDIALS
// (everything in walker/walker.hpp but the time domain: walker/ode, hexapod/simulate.hpp and
// the biped's simulated phases — balancer_simulate.hpp, gait_feasibility.hpp,
// periodic_motion.hpp). A consumer of these links walker::core (or walker::core_compiled) and
// needs no SUNDIALS to configure, compile or link (examples/core_consumer proves it).
#pragma once

#include "walker/error.hpp"
#include "walker/linalg.hpp"
#include "walker/poly.hpp"

#include "walker/biped/approximations.hpp"
#include "walker/biped/balancer_dynamics.hpp"
#include "walker/biped/body.hpp"
#include "walker/biped/comfortable_gait.hpp"
#include "walker/biped/feasibility.hpp"
#include "walker/biped/footprint_track.hpp"
#include "walker/biped/legs.hpp"
#include "walker/biped/periodic_gait.hpp"
#include "walker/biped/reduced_model.hpp"
#include "walker/biped/trajectory.hpp"
#include "walker/hexapod/characteristic_roots.hpp"
#include "walker/hexapod/fast_slow.hpp"
#include "walker/hexapod/frequency_response.hpp"
#include "walker/hexapod/isotropic_model.hpp"
#include "walker/hexapod/isotropic_quartic.hpp"
#include "walker/hexapod/metelitsyn.hpp"
#include "walker/hexapod/physical_model.hpp"
#include "walker/hexapod/small_motion_model.hpp"
#include "walker/hexapod/stability_map.hpp"
#include "walker/hexapod/stability_workspace.hpp"
#include "walker/locus.hpp"
