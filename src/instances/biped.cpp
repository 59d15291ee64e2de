// walker's compiled instances: the biped analyses without the CVODE layer (double).
#define WALKER_INSTANTIATE_biped_body 1
#define WALKER_INSTANTIATE_biped_trajectory 1
#define WALKER_INSTANTIATE_biped_legs 1
#define WALKER_INSTANTIATE_biped_feasibility 1
#define WALKER_INSTANTIATE_biped_footprint_track 1
#define WALKER_INSTANTIATE_biped_balancer_dynamics 1
#define WALKER_INSTANTIATE_biped_reduced_model 1
#define WALKER_INSTANTIATE_biped_periodic_gait 1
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
