// walker/locus.hpp — root-locus sweeps over an affine parameter: tracked branches on a grid or
// adaptively, imaginary-axis crossings refined by Newton, stable intervals, asymptotics.
#pragma once

#include <walker/locus/adaptive.hpp>
#include <walker/locus/affine_qep.hpp>
#include <walker/locus/asymptotics.hpp>
#include <walker/locus/batch.hpp>
#include <walker/locus/crossings.hpp>
#include <walker/locus/gain_family.hpp>
#include <walker/locus/qep_callback.hpp>
#include <walker/locus/root_locus.hpp>
#include <walker/locus/step_rule.hpp>
