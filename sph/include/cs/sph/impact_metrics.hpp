// Outcome measures of an impact from the particle positions and states
// (DESIGN.md result record). The substrate's original top surface is y = 0.
#pragma once

#include "cs/sph/particle_system.hpp"

namespace cs::sph {

struct ImpactMetrics {
  /// Lateral extent of the particle over its initial diameter, (x_max − x_min + dx)/D.
  double flattening_ratio = 0.0;
  /// Deepest downward displacement of the substrate's top particle row [m].
  double crater_depth = 0.0;
  /// Depth of the particle's lowest surface below the original substrate surface [m].
  double penetration_depth = 0.0;
  double max_temperature = 0.0;  ///< over all particles [K]
  double max_eqps = 0.0;         ///< over all particles [-]
};

ImpactMetrics measure_impact(const ParticleSystem& s, int particle_body, int substrate_body,
                             double diameter);

}  // namespace cs::sph
