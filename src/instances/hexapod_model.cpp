// walker's compiled instances (double): the hexapod small-motion model and its analyses.
#define WALKER_INSTANTIATE_hexapod_small_motion_model 1
#define WALKER_INSTANTIATE_hexapod_characteristic_roots 1
#define WALKER_INSTANTIATE_hexapod_fast_slow 1
#define WALKER_INSTANTIATE_hexapod_metelitsyn 1
#define WALKER_INSTANTIATE_hexapod_isotropic_model 1
#define WALKER_INSTANTIATE_hexapod_isotropic_quartic 1
#define WALKER_INSTANTIATE_hexapod_frequency_response 1
#include <walker/hexapod/small_motion_model.hpp>
#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/fast_slow.hpp>
#include <walker/hexapod/metelitsyn.hpp>
#include <walker/hexapod/isotropic_model.hpp>
#include <walker/hexapod/isotropic_quartic.hpp>
#include <walker/hexapod/frequency_response.hpp>
