// The generated meshes and the element: masses (the lumped mass adds up to
// ρ × area, or ρ × volume in axisymmetry), the initial gap, rigid motion
// without stress, and a uniform compression patch test.
#include "cs/fem/block_problem.hpp"
#include "cs/fem/explicit_solver.hpp"
#include "cs/mat/material_library.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace cs;

fem::Problem impact(deck::Geometry g, int n) {
  fem::Problem p;
  const mat::MaterialParams al = mat::find_material("aluminium-seed");
  p.bodies[0] = {al, 300.0};
  p.bodies[1] = {al, 300.0};
  p.geometry = g;
  p.resolution = n;
  p.impact_velocity = 100.0;
  return p;
}

TEST(FemMesh, PlaneStrainMassesAndGap) {
  const fem::Problem p = impact(deck::Geometry::plane_strain, 20);
  fem::ExplicitSolver s(p);
  const double R = 0.5 * p.particle_diameter, rho = p.bodies[0].material.rho0;
  // The O-grid's straight chords lose a little area: within 1 % of πR².
  EXPECT_NEAR(s.body_mass(0) / (rho * M_PI * R * R), 1.0, 0.01);
  EXPECT_NEAR(s.body_mass(1) / (rho * p.substrate_width * p.substrate_depth), 1.0, 1e-12);
  const auto pb = s.body_bounds(0), sb = s.body_bounds(1);
  EXPECT_NEAR(pb[1] - sb[3], p.gap, 1e-12);
  EXPECT_NEAR(pb[2] - pb[0], p.particle_diameter, 1e-12);
  EXPECT_NEAR(sb[2] - sb[0], p.substrate_width, 1e-12);
  EXPECT_NEAR(s.body_com_velocity(0)[1], -100.0, 1e-9);
  EXPECT_GT(s.n_elements(), 2000u);
}

TEST(FemMesh, AxisymmetricMassIsTheSphere) {
  const fem::Problem p = impact(deck::Geometry::axisymmetric, 20);
  fem::ExplicitSolver s(p);
  const double R = 0.5 * p.particle_diameter, rho = p.bodies[0].material.rho0;
  EXPECT_NEAR(s.body_mass(0) / (rho * 4.0 / 3.0 * M_PI * R * R * R), 1.0, 0.015);
  const double Rs = 0.5 * p.substrate_width;
  EXPECT_NEAR(s.body_mass(1) / (rho * M_PI * Rs * Rs * p.substrate_depth), 1.0, 1e-9);
  EXPECT_NEAR(s.body_bounds(0)[0], 0.0, 1e-15);  // the half-disc ends on the axis
}

TEST(FemMesh, RigidTranslationStaysStressFree) {
  const mat::MaterialParams al = mat::find_material("aluminium-seed");
  fem::ExplicitSolver s(fem::BlockProblem(al).block({0.0, 0.0, 10e-6, 5e-6, 10, 5, 0, 300.0, -200.0}));
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(s.step());
  for (std::size_t e = 0; e < s.n_elements(); ++e) {
    EXPECT_NEAR(s.element_pressure(e), 0.0, 1.0);  // Pa: round-off only
    EXPECT_NEAR(s.element_stress(e, 0, 1), 0.0, 1.0);
  }
  EXPECT_NEAR(s.body_com_velocity(0)[0], 300.0, 1e-9);
}

TEST(FemMesh, UniformCompressionPatchTest) {
  // A distorted-free block driven at its left end with lateral motion held is
  // compressed uniformly behind the wave; in the elastic range the pressure
  // equals K ε_v (and the stress σxx = (K + 4G/3) ε) to first order.
  const mat::MaterialParams al = mat::find_material("aluminium-seed");
  fem::ExplicitSolver s(fem::BlockProblem(al)
                            .elastic()
                            .block({0.0, 0.0, 400e-6, 2e-6, 200, 1, 0, 0.0, 0.0})
                            .uniaxial_strain()
                            .drive_left_end(2.0));
  const double cL = al.longitudinal_wave_speed();
  ASSERT_TRUE(s.advance_to(0.8 * 400e-6 / cL));
  // Behind the front: ε = v/cL, σxx = −ρ cL v.
  const double rho = al.rho0;
  const double sxx = -rho * cL * 2.0;
  double sum = 0.0;
  int n = 0;
  for (std::size_t e = 0; e < s.n_elements(); ++e) {
    const double x = s.element_centroid(e)[0];
    if (x > 40e-6 && x < 240e-6) sum += s.element_stress(e, 0, 0), ++n;
  }
  EXPECT_NEAR(sum / n / sxx, 1.0, 0.01);
}

}  // namespace
