// walker/hexapod.hpp — small motions of a walking machine with force feedback
// (Gorinevsky & Shneider; hexapod.md).
#pragma once

#include "walker/hexapod/isotropic_quartic.hpp"
