#include "cs/sph/material_points.hpp"

namespace cs::sph {

impact::MaterialPoints material_points(const ParticleSystem& s, double kernel_support) {
  const ParticleData& p = s.particles;
  impact::MaterialPoints m;
  m.x = p.x, m.y = p.y, m.x0 = p.x0, m.y0 = p.y0;
  m.half_size.assign(p.size(), 0.5 * s.spacing());
  m.body.assign(p.body.begin(), p.body.end());
  m.temperature.resize(p.size());
  m.eqps.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    m.temperature[i] = p.state[i].T;
    m.eqps[i] = p.state[i].eqps;
  }
  m.link_length = kernel_support;
  return m;
}

}  // namespace cs::sph
