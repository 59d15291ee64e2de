// walker/biped.hpp — the biped "balancer" model (biped.md): comfortable gait (4.1)–(4.5), the
// reduced Euler-angle equations (4.7), the natural periodic solution and the paper's analytic
// approximations (4.10)–(4.13).
#pragma once

#include <walker/biped/approximations.hpp>
#include <walker/biped/comfortable_gait.hpp>
#include <walker/biped/periodic_gait.hpp>
#include <walker/biped/reduced_model.hpp>
