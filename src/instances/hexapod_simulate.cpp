// walker's compiled instances: transients of the hexapod's small-motion and slow models (double).
#define WALKER_INSTANTIATE_hexapod_simulate 1
#include <walker/hexapod/simulate.hpp>
