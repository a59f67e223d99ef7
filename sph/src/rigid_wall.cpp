#include "cs/sph/rigid_wall.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace cs::sph {

void RigidWall::compute_forces(const ParticleSystem& s) {
  const Body& b = s.bodies[static_cast<std::size_t>(body_)];
  const ParticleData& p = s.particles;
  begin_ = b.begin;
  fy_.assign(b.size(), 0.0);
  energy_.assign(b.size(), 0.0);
  touching_.assign(b.size(), 0);
  const double half_d0 = 0.5 * penalty_.distance();
  for (std::size_t i = b.begin; i < b.end; ++i) {
    const double r = p.y[i] - y_wall_ + half_d0;  // centre distance to the image under it
    if (r >= penalty_.distance()) continue;
    const double weight = rings_ ? 2.0 * M_PI * std::abs(p.x[i]) : 1.0;
    fy_[i - b.begin] = weight * penalty_.force(r);
    energy_[i - b.begin] = weight * penalty_.energy(r);
    touching_[i - b.begin] = 1;
  }
}

std::size_t RigidWall::touching() const {
  return static_cast<std::size_t>(std::count(touching_.begin(), touching_.end(), std::uint8_t{1}));
}

double RigidWall::energy() const { return std::accumulate(energy_.begin(), energy_.end(), 0.0); }

}  // namespace cs::sph
