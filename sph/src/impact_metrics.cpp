#include "cs/sph/impact_metrics.hpp"

#include <algorithm>
#include <limits>

namespace cs::sph {

ImpactMetrics measure_impact(const ParticleSystem& s, int particle_body, int substrate_body,
                             double diameter) {
  const ParticleData& p = s.particles;
  const double dx = s.spacing();
  ImpactMetrics m;
  const Body& part = s.bodies[static_cast<std::size_t>(particle_body)];
  double x_lo = std::numeric_limits<double>::max(), x_hi = -x_lo, y_lo = x_lo;
  for (std::size_t i = part.begin; i < part.end; ++i) {
    x_lo = std::min(x_lo, p.x[i]);
    x_hi = std::max(x_hi, p.x[i]);
    y_lo = std::min(y_lo, p.y[i]);
  }
  m.flattening_ratio = (x_hi - x_lo + dx) / diameter;
  m.penetration_depth = std::max(0.0, -(y_lo - 0.5 * dx));

  const Body& sub = s.bodies[static_cast<std::size_t>(substrate_body)];
  for (std::size_t i = sub.begin; i < sub.end; ++i)
    if (p.y0[i] > -dx) m.crater_depth = std::max(m.crater_depth, p.y0[i] - p.y[i]);

  for (std::size_t i = 0; i < p.size(); ++i) {
    m.max_temperature = std::max(m.max_temperature, p.state[i].T);
    m.max_eqps = std::max(m.max_eqps, p.state[i].eqps);
  }
  return m;
}

}  // namespace cs::sph
