// The cold-spray impact of a case deck as particles: the powder particle (a
// disc, body 0) above the substrate (a rectangle, body 1) whose top surface is
// y = 0, with the deck's gap between the surfaces; fixed layers under the base
// (and rollers beside the sides) when the deck fixes them.
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/sph/particle_system.hpp"
#include "cs/sph/solver.hpp"
#include "cs/sph/sph_options.hpp"

#include <vector>

namespace cs::sph {

struct ImpactSetup {
  ParticleSystem system{1.0};
  int particle_body = 0, substrate_body = 1;
  ContactSetup contact;
  DomainBox domain{};
  std::vector<double> damping_rate;  ///< absorbing layer, per particle [1/s]
  double diameter = 0.0;             ///< particle diameter [m]
  double velocity = 0.0;             ///< impact speed [m/s]
};

/// Builds the impact of `c` at `velocity` with `resolution` particles across
/// the particle diameter; `cohesion` switches the Dugdale–Barenblatt bonds on.
ImpactSetup build_impact(const deck::Case& c, const SphOptions& o, double velocity,
                         int resolution, bool cohesion);

/// Throws (located at cohesion.enabled) for cohesion on a rigid substrate: a
/// frictionless plane wall (rigid_wall.hpp) has no bond slots.
void check_cohesion(const deck::Case& c, bool cohesion);

}  // namespace cs::sph
