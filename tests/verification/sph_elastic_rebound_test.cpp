// Elastic particle impact at low speed (plasticity off).
//
// On a rigid wall (fixed particles) nothing but the disc's own vibration and
// artificial-viscosity heat can take energy, so the coefficient of
// restitution must exceed 0.9 (the Hertzian limit is COR → 1, DESIGN.md).
//
// On an elastic substrate in plane strain the impact also radiates elastic
// waves into the half-plane. Unlike a sphere on a half-space (Hunter 1957:
// a loss ∝ (v/c)^{3/5} → 0), a line load on a half-plane radiates a fraction
// of the impact energy that does not vanish as v → 0 (the radiative part of
// the 2D surface compliance is frequency independent), so the 2D COR stays
// well below 1 at any speed. That case checks the energy budget closes and
// that the COR is resolution independent (converged), not a COR near 1.
#include "cs/mat/material_library.hpp"
#include "cs/sph/lattice.hpp"
#include "cs/sph/run.hpp"
#include "cs/sph/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

namespace {

using namespace cs::sph;

TEST(SphElasticRebound, ElasticDiscOnRigidWallCorAboveNinetyPercent) {
  const double D = 25e-6, v = 50.0;
  const int resolution = 16;
  const double dx = D / resolution;
  cs::mat::ModelOptions mo;
  mo.plasticity = false;
  const cs::mat::MaterialModel al(cs::mat::find_material("aluminium-seed"), mo);
  ParticleSystem s(dx);
  s.add_body("particle", al, 300.0);
  add_ring_disc(s, 0.0, 0.5 * D + 0.01 * D, D, 0.0, -v);
  s.add_body("wall", al, 300.0);
  add_rectangle(s, -D, -4 * dx, 2 * resolution, 4, 0.0, 0.0, Constraint::fixed);
  ContactSetup contact;
  contact.body_a = 0;
  contact.body_b = 1;
  Solver solver(std::move(s), SphOptions{}, contact, DomainBox{-1e-3, 1e-3, -1e-3, 1e-3});
  bool touched = false;
  int separated_steps = 0;
  while (solver.time() < 200e-9 && separated_steps < 50) {
    ASSERT_TRUE(solver.step()) << solver.failure();
    const bool touching = solver.contact().touching_pairs() > 0;
    touched = touched || touching;
    separated_steps = touched && !touching ? separated_steps + 1 : 0;
  }
  ASSERT_EQ(separated_steps, 50) << "the disc did not separate";
  const double cor = solver.com_velocity(0)[1] / v;
  const auto e = solver.energy();
  std::cout << "elastic disc on a rigid wall, 50 m/s: COR " << cor << ", viscous loss "
            << e.viscous / (e.total() - e.viscous) << " of the rest\n";
  EXPECT_GT(cor, 0.9);
  EXPECT_LE(cor, 1.0);
}

double elastic_substrate_cor(int resolution, double& energy_error) {
  auto c = cs::deck::load_case(std::filesystem::path(CS_SOURCE_DIR) /
                               "benchmarks/cases/al_on_al_seed.toml");
  c.simulation.plasticity = false;
  cs::io::RunRequest req;
  req.velocity = 50.0;
  req.resolution = resolution;
  req.progress = false;
  const auto r = cs::sph::run(c, req);
  EXPECT_TRUE(r.ok()) << r.status;
  EXPECT_FALSE(r.bonded);
  EXPECT_LT(r.max_eqps, 1e-12);  // no plastic flow
  energy_error = r.energy.total_error_rel;
  std::cout << "elastic substrate, resolution " << resolution << ": COR " << r.cor
            << ", contact time " << r.contact_time_s * 1e9 << " ns, energy error "
            << energy_error << "\n";
  return r.cor;
}

TEST(SphElasticRebound, ElasticSubstrateRadiatesButConverges) {
  double err_coarse = 0.0, err_fine = 0.0;
  const double coarse = elastic_substrate_cor(10, err_coarse);
  const double fine = elastic_substrate_cor(14, err_fine);
  EXPECT_LT(err_coarse, 0.01);
  EXPECT_LT(err_fine, 0.01);
  EXPECT_GT(fine, 0.5);
  EXPECT_LT(fine, 0.9);                 // plane-strain wave radiation (see above)
  EXPECT_NEAR(coarse, fine, 0.05);      // not a discretisation artefact
}

}  // namespace
