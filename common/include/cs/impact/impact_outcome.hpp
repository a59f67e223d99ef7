// The outcome of an impact, decided once for both methods (DESIGN rule of the
// result record): COR = rebound speed / impact speed from the particle's
// centre-of-mass velocity normal to the substrate, read once it has separated;
// a particle still attached at the end is bonded, COR = 0.
//
// Two ends are not outcomes and are reported as failed runs instead of
// "bonded": the particle never touched the substrate, and the run ended while
// the particle still moved into the substrate (attached, v_n < −1 % of the
// impact speed: the impact itself was not over).
#pragma once

#include "cs/impact/impact_monitor.hpp"

#include <string>

namespace cs::impact {

struct Outcome {
  bool bonded = false;
  double cor = 0.0;
  double rebound_velocity = 0.0;  ///< normal centre-of-mass velocity at the end, + away [m/s]
  std::string status = "ok";      ///< "ok" or "failed: <reason>"
};

/// Approaching faster than this fraction of the impact speed at the end:
/// unresolved, unless the particle had moved away while attached and is
/// being pulled back (ImpactMonitor::pulled_back). Above the splat's
/// vibration after an impact, which moves the centre of mass at well under
/// 1 % of V (SPH and FEM series of the seed case, 500–1000 m/s); a particle
/// bouncing on elastic bonds (bilinear, exponential) moves faster (14–16 m/s
/// at 700–900 m/s, RZ, 100–125 MPa exponential).
inline constexpr double kUnresolvedApproach = 0.01;

Outcome decide_outcome(const ImpactMonitor& m, double normal_velocity, double impact_velocity,
                       double end_time);

}  // namespace cs::impact
