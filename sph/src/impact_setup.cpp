#include "cs/sph/impact_setup.hpp"

#include "cs/sph/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cs::sph {

void check_cohesion(const deck::Case& c, bool cohesion) {
  if (c.substrate.rigid && cohesion)
    throw deck::error_at(c, "cohesion.enabled",
                         "a rigid substrate is a frictionless wall without cohesion in the SPH "
                         "solver; disable cohesion");
}

ImpactSetup build_impact(const deck::Case& c, const SphOptions& o, double velocity,
                         int resolution, bool cohesion) {
  if (resolution < 2) throw std::invalid_argument("resolution must be at least 2");
  const double D = c.particle.diameter;
  const double dx = D / resolution;
  ImpactSetup s;
  const bool axi = c.geometry == deck::Geometry::axisymmetric;
  s.system = ParticleSystem(dx, c.geometry);
  s.diameter = D;
  s.velocity = velocity;
  const mat::ModelOptions mo = deck::model_options(c);

  // Particle: lowest row dx/2 above y = gap, so the surfaces are `gap` apart.
  s.particle_body = s.system.add_body(
      "particle", mat::MaterialModel(deck::particle_material(c), mo), c.particle.temperature);
  if (c.particle.shape == deck::ParticleShape::rectangle) {
    // A bar (peer problems): resolution × round(height/dx) points.
    const int ny_bar = std::max(1, static_cast<int>(std::lround(c.particle.height / dx)));
    const int nx_bar = axi ? std::max(1, resolution / 2) : resolution;
    add_rectangle(s.system, axi ? 0.0 : -0.5 * resolution * dx, c.impact.gap, nx_bar, ny_bar,
                  0.0, -velocity);
  } else if (axi) {
    // The sphere: the meridian half of the disc lattice the deck chooses.
    if (o.ring_disc)
      add_half_ring_disc(s.system, c.impact.gap + 0.5 * D, D, 0.0, -velocity);
    else
      add_half_disc(s.system, c.impact.gap + 0.5 * D, D, 0.0, -velocity);
  } else if (o.ring_disc) {
    add_ring_disc(s.system, 0.0, c.impact.gap + 0.5 * D, D, 0.0, -velocity);
  } else {
    add_disc(s.system, 0.0, c.impact.gap + 0.5 * D, D, 0.0, -velocity);
  }
  const double top = c.impact.gap +
                     (c.particle.shape == deck::ParticleShape::rectangle ? c.particle.height : D);

  // Substrate: nx × ny dynamic points under y = 0, fixed rows below, rollers
  // beside; a rigid substrate (a plate) is nx × ny fixed points. Axisymmetric:
  // the half x ∈ [0, width/2] (a cylinder of diameter `width`), the axis its
  // left side (no rollers there: the reflections hold it).
  s.substrate_body = s.system.add_body(
      "substrate", mat::MaterialModel(deck::substrate_material(c), mo), c.substrate.temperature);
  const double width = axi ? 0.5 * c.substrate.width : c.substrate.width;
  const int nx = std::max(1, static_cast<int>(std::lround(width / dx)));
  const int ny = std::max(1, static_cast<int>(std::lround(c.substrate.depth / dx)));
  const int base = c.substrate.fix_base && !c.substrate.rigid ? o.fixed_layers : 0;
  const int side = c.substrate.fix_sides && !c.substrate.rigid ? o.fixed_layers : 0;
  const double x_left = axi ? 0.0 : -0.5 * nx * dx;
  for (int j = -base; j < ny; ++j) {
    for (int i = axi ? 0 : -side; i < nx + side; ++i) {
      Constraint k = Constraint::free;
      if (j < 0 || c.substrate.rigid)
        k = Constraint::fixed;
      else if (i < 0 || i >= nx)
        k = Constraint::roller_x;
      s.system.add_particle(x_left + (i + 0.5) * dx, -ny * dx + (j + 0.5) * dx, 0.0, 0.0, k);
    }
  }

  s.contact.body_a = s.particle_body;
  s.contact.body_b = s.substrate_body;
  s.contact.rigid_wall = c.substrate.rigid;
  check_cohesion(c, cohesion);
  if (cohesion)
    s.contact.cohesion = c.cohesion.cohesive_law();

  // Anything beyond twice the impact speed over the whole run is a blow-up.
  const double margin = std::max(2.0 * D, 2.0 * velocity * c.simulation.end_time);
  const double x_right = x_left + (nx + side) * dx;
  // Axisymmetric: a ring that crosses the axis by a spacing has blown up.
  s.domain = DomainBox{axi ? -dx : -x_right - margin, x_right + margin,
                       -(ny + base) * dx - margin, top + margin};

  // Absorbing layer inside the substrate along its base and sides (the outer
  // side only in axisymmetry): cs/impact/absorbing_layer.hpp, on the free
  // substrate particles, with the lattice's edges as the boundaries.
  s.damping_rate.assign(s.system.size(), 0.0);
  if (o.absorbing.enabled()) {
    const ParticleData& p = s.system.particles;
    const Body& sub = s.system.bodies[static_cast<std::size_t>(s.substrate_body)];
    const double c_L = sub.model.params().longitudinal_wave_speed();
    const double bottom = -ny * dx, left = x_left, right = axi ? nx * dx : -x_left;
    for (std::size_t i = sub.begin; i < sub.end; ++i) {
      if (p.constraint[i] != Constraint::free) continue;
      const double d = impact::AbsorbingLayer::to_boundary(p.x[i], p.y[i], left, right, bottom, axi);
      s.damping_rate[i] = o.absorbing.rate(d, c_L);
    }
  }
  return s;
}

}  // namespace cs::sph
