// walker's compiled instances: the physical hexapod, its preallocated workspaces and stability maps (double).
#define WALKER_INSTANTIATE_hexapod_physical_model 1
#define WALKER_INSTANTIATE_hexapod_stability_workspace 1
#define WALKER_INSTANTIATE_hexapod_stability_map 1
#include <walker/hexapod/physical_model.hpp>
#include <walker/hexapod/stability_workspace.hpp>
#include <walker/hexapod/stability_map.hpp>
