// walker/hexapod.hpp — small motions of a walking machine with force feedback
// (Gorinevsky & Shneider; hexapod.md).
#pragma once

#include "walker/hexapod/characteristic_roots.hpp"
#include "walker/hexapod/fast_slow.hpp"
#include "walker/hexapod/frequency_response.hpp"
#include "walker/hexapod/isotropic_model.hpp"
#include "walker/hexapod/isotropic_quartic.hpp"
#include "walker/hexapod/metelitsyn.hpp"
#include "walker/hexapod/physical_model.hpp"
#include "walker/hexapod/simulate.hpp"
#include "walker/hexapod/small_motion_model.hpp"
#include "walker/hexapod/stability_map.hpp"
#include "walker/hexapod/stability_workspace.hpp"
