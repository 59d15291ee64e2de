// examples/controller/controller.hpp — the two parts of the controller example.
#pragma once

namespace controller {

/// Section-4 isotropic-leg check (hexapod.md §5, §8): which gains keep the quartic (3.6)
/// Hurwitz, and a CVODE transient of the rigid-leg slow mode (3.5). True if the stable gains
/// form one interval (as the paper finds).
bool isotropic_check();

/// The online loop: 2000 ticks of a simulated 1 kHz controller over a moving stance and a
/// gain ramp; the stability degree and the fast (2.7) / slow (2.12) Metelitsyn margins per
/// tick from preallocated workspaces. True if the loop did not allocate and every checked
/// tick equals the allocating library path to 1e-10.
bool online_loop();

}  // namespace controller
