// walker's compiled instances (double): the physical hexapod with its workspaces and stability
// maps, the biped analyses without the CVODE layer, and the root-locus sweeps, crossings and
// stable intervals (families AffineQep and QepCallback).
// One translation unit: these headers share Eigen's kernels, which one file compiles
// once. Every key is defined before the first include (the headers are #pragma once: a
// header included before its key is set would instantiate nothing).
#define WALKER_INSTANTIATE_hexapod_physical_model 1
#define WALKER_INSTANTIATE_hexapod_stability_workspace 1
#define WALKER_INSTANTIATE_hexapod_stability_map 1
#define WALKER_INSTANTIATE_biped_body 1
#define WALKER_INSTANTIATE_biped_trajectory 1
#define WALKER_INSTANTIATE_biped_legs 1
#define WALKER_INSTANTIATE_biped_feasibility 1
#define WALKER_INSTANTIATE_biped_footprint_track 1
#define WALKER_INSTANTIATE_biped_balancer_dynamics 1
#define WALKER_INSTANTIATE_biped_reduced_model 1
#define WALKER_INSTANTIATE_biped_periodic_gait 1
#define WALKER_INSTANTIATE_locus_adaptive 1
#define WALKER_INSTANTIATE_locus_affine_qep 1
#define WALKER_INSTANTIATE_locus_asymptotics 1
#define WALKER_INSTANTIATE_locus_batch 1
#define WALKER_INSTANTIATE_locus_crossings 1
#define WALKER_INSTANTIATE_locus_gain_family 1
#define WALKER_INSTANTIATE_locus_qep_callback 1
#define WALKER_INSTANTIATE_locus_root_locus 1
#define WALKER_INSTANTIATE_locus_step_rule 1
#include <walker/hexapod/physical_model.hpp>
#include <walker/hexapod/stability_workspace.hpp>
#include <walker/hexapod/stability_map.hpp>
#include <walker/biped/approximations.hpp>
#include <walker/biped/balancer_dynamics.hpp>
#include <walker/biped/body.hpp>
#include <walker/biped/comfortable_gait.hpp>
#include <walker/biped/feasibility.hpp>
#include <walker/biped/footprint_track.hpp>
#include <walker/biped/legs.hpp>
#include <walker/biped/periodic_gait.hpp>
#include <walker/biped/reduced_model.hpp>
#include <walker/biped/trajectory.hpp>
#include <walker/locus/adaptive.hpp>
#include <walker/locus/affine_qep.hpp>
#include <walker/locus/asymptotics.hpp>
#include <walker/locus/batch.hpp>
#include <walker/locus/crossings.hpp>
#include <walker/locus/gain_family.hpp>
#include <walker/locus/qep_callback.hpp>
#include <walker/locus/root_locus.hpp>
#include <walker/locus/step_rule.hpp>
