// Particle generation: N = D/dx points across the disc, exact disc mass for
// the ring lattice, the gap between the surfaces, fixed base layers.
#include "cs/mat/material_library.hpp"
#include "cs/sph/impact_setup.hpp"
#include "cs/sph/lattice.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace {

using namespace cs::sph;

const cs::mat::MaterialModel& aluminium() {
  static const cs::mat::MaterialModel m(cs::mat::find_material("aluminium-seed"));
  return m;
}

double span_x(const ParticleSystem& s) {
  const auto& x = s.particles.x;
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  return *hi - *lo;
}

TEST(SphLattice, SquareDiscHasNPointsAcross) {
  for (int n : {10, 11, 20}) {
    const double D = 25e-6, dx = D / n;
    ParticleSystem s(dx);
    s.add_body("p", aluminium(), 300.0);
    add_disc(s, 0.0, 0.0, D, 0.0, 0.0);
    EXPECT_NEAR(span_x(s), (n - 1) * dx, 1e-12) << n;
    // Cell-centred sampling: the particle area approximates πD²/4 within a few %.
    EXPECT_NEAR(static_cast<double>(s.size()) * dx * dx, M_PI * D * D / 4.0, 0.06 * M_PI * D * D / 4.0) << n;
  }
}

TEST(SphLattice, RingDiscMassIsExact) {
  for (int n : {10, 11, 20}) {
    const double D = 25e-6, dx = D / n;
    ParticleSystem s(dx);
    s.add_body("p", aluminium(), 300.0);
    add_ring_disc(s, 0.0, 0.0, D, 0.0, 0.0);
    double mass = 0.0, y_min = 1.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      mass += s.particles.mass[i];
      y_min = std::min(y_min, s.particles.y[i]);
    }
    const double rho = aluminium().params().rho0;
    EXPECT_NEAR(mass, rho * M_PI * D * D / 4.0, 1e-9 * mass) << n;
    EXPECT_NEAR(y_min, -0.5 * D + 0.5 * dx, 1e-12) << n;  // lowest point R − dx/2 below centre
  }
}

TEST(SphLattice, ImpactSetupGapAndFixedBase) {
  auto c = cs::deck::load_case(std::filesystem::path(CS_SOURCE_DIR) /
                               "benchmarks/cases/al_on_al_seed.toml");
  const SphOptions o;
  const int N = 10;
  const auto setup = build_impact(c, o, 780.0, N, false);
  const auto& p = setup.system.particles;
  const auto& part = setup.system.bodies[0];
  const auto& sub = setup.system.bodies[1];
  const double dx = c.particle.diameter / N;
  double y_part = 1.0, y_sub = -1.0;
  for (std::size_t i = part.begin; i < part.end; ++i) {
    y_part = std::min(y_part, p.y[i]);
    EXPECT_DOUBLE_EQ(p.vy[i], -780.0);
  }
  std::size_t fixed = 0;
  for (std::size_t i = sub.begin; i < sub.end; ++i) {
    y_sub = std::max(y_sub, p.y[i]);
    if (p.constraint[i] == Constraint::fixed) ++fixed;
  }
  // Surfaces (dx/2 outside the outer particles) are `gap` apart.
  EXPECT_NEAR((y_part - 0.5 * dx) - (y_sub + 0.5 * dx), c.impact.gap, 1e-12);
  const int nx = static_cast<int>(std::lround(c.substrate.width / dx));
  EXPECT_EQ(fixed, static_cast<std::size_t>(nx * o.fixed_layers));
}

}  // namespace
