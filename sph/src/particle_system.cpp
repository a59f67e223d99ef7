#include "cs/sph/particle_system.hpp"

#include <cmath>
#include <stdexcept>

namespace cs::sph {

int ParticleSystem::add_body(std::string name, const mat::MaterialModel& model,
                             double temperature) {
  if (bodies.size() >= 255) throw std::length_error("at most 255 bodies");
  const std::size_t n = particles.size();
  bodies.push_back(Body{std::move(name), n, n, model, temperature});
  return static_cast<int>(bodies.size()) - 1;
}

void ParticleSystem::add_particle(double x, double y, double vx, double vy,
                                  Constraint constraint, double area) {
  if (bodies.empty()) throw std::logic_error("add_body() before add_particle()");
  Body& b = bodies.back();
  const mat::MaterialParams& m = b.model.params();
  ParticleData& p = particles;
  p.x.push_back(x);
  p.y.push_back(y);
  p.x0.push_back(x);
  p.y0.push_back(y);
  const bool still = constraint == Constraint::fixed;
  p.vx.push_back(still || constraint == Constraint::roller_x ? 0.0 : vx);
  p.vy.push_back(still ? 0.0 : vy);
  p.ax.push_back(0.0);
  p.ay.push_back(0.0);
  const double a = area > 0.0 ? area : spacing_ * spacing_;
  p.mass.push_back(m.rho0 * a * (axisymmetric() ? 2.0 * M_PI * std::abs(x) : 1.0));
  p.rho.push_back(m.rho0);
  p.sound_speed.push_back(m.longitudinal_wave_speed());
  p.sxx.push_back(0.0);
  p.sxy.push_back(0.0);
  p.syy.push_back(0.0);
  p.szz.push_back(0.0);
  p.plastic_work.push_back(0.0);
  p.viscous_work.push_back(0.0);
  p.body.push_back(static_cast<std::uint8_t>(bodies.size() - 1));
  p.constraint.push_back(constraint);
  p.state.push_back(b.model.initial_state(b.initial_temperature));
  b.end = p.size();
}

}  // namespace cs::sph
