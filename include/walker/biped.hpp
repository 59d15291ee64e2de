// walker/biped.hpp — the biped "balancer" model (biped.md): the 3-D hybrid rigid-body model
// (body, suspension trajectories, footprint track and phase schedule, the weighted (1.4)
// integrated phase by phase, reactions and their feasibility, legs and joint torques, 3-D
// periodic gaits), the comfortable gait (4.1)–(4.5), the reduced Euler-angle equations (4.7),
// the natural periodic solution and the paper's analytic approximations (4.10)–(4.13).
#pragma once

#include <walker/biped/approximations.hpp>
#include <walker/biped/balancer_dynamics.hpp>
#include <walker/biped/balancer_simulate.hpp>
#include <walker/biped/body.hpp>
#include <walker/biped/comfortable_gait.hpp>
#include <walker/biped/feasibility.hpp>
#include <walker/biped/footprint_track.hpp>
#include <walker/biped/gait_feasibility.hpp>
#include <walker/biped/legs.hpp>
#include <walker/biped/periodic_gait.hpp>
#include <walker/biped/periodic_motion.hpp>
#include <walker/biped/reduced_model.hpp>
#include <walker/biped/trajectory.hpp>
