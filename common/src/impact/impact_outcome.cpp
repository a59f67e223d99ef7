#include "cs/impact/impact_outcome.hpp"

#include "cs/io/text_output.hpp"

namespace cs::impact {

Outcome decide_outcome(const ImpactMonitor& m, double normal_velocity, double impact_velocity,
                       double end_time) {
  Outcome o;
  o.rebound_velocity = normal_velocity;
  if (!m.contacted()) {
    o.status =
        "failed: the particle never touched the substrate before " + io::format("%.1f ns", end_time * 1e9);
    return o;
  }
  // Approaching fast at the end: still in its first compression (the run was
  // too short), unless it had moved away while attached and is being pulled
  // back (a particle bouncing on elastic bonds: it stays).
  const bool approaching =
      normal_velocity < -kUnresolvedApproach * impact_velocity && !m.pulled_back();
  if (approaching) {
    o.status = std::string("failed: unresolved: the particle still moves into the substrate at ") +
               io::format("%.3g m/s", -normal_velocity) + " at the end (" + (m.attached() ? "attached" : "separated") +
               "); raise simulation.end_time";
    return o;
  }
  if (m.separated() && normal_velocity > 0.0) {
    o.cor = normal_velocity / impact_velocity;
    return o;
  }
  // Attached at the end, or at rest on the surface: it stays.
  o.bonded = true;
  return o;
}

}  // namespace cs::impact
