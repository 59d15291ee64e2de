// walker's compiled instances: the root-locus sweeps, crossings and stable intervals (double;
// families AffineQep and QepCallback).
#define WALKER_INSTANTIATE_locus_adaptive 1
#define WALKER_INSTANTIATE_locus_affine_qep 1
#define WALKER_INSTANTIATE_locus_asymptotics 1
#define WALKER_INSTANTIATE_locus_batch 1
#define WALKER_INSTANTIATE_locus_crossings 1
#define WALKER_INSTANTIATE_locus_gain_family 1
#define WALKER_INSTANTIATE_locus_qep_callback 1
#define WALKER_INSTANTIATE_locus_root_locus 1
#define WALKER_INSTANTIATE_locus_step_rule 1
#include <walker/locus/adaptive.hpp>
#include <walker/locus/affine_qep.hpp>
#include <walker/locus/asymptotics.hpp>
#include <walker/locus/batch.hpp>
#include <walker/locus/crossings.hpp>
#include <walker/locus/gain_family.hpp>
#include <walker/locus/qep_callback.hpp>
#include <walker/locus/root_locus.hpp>
#include <walker/locus/step_rule.hpp>
