// The global remesh ([fem.experimental] remesh, src/remesh.cpp) gives a body a
// new gmsh mesh of its current shape and carries its state across. What it
// must keep, checked on the seed case in RZ at r = 12, 700 m/s:
//   - a particle in free flight keeps its uniform velocity and density, and
//     its undisturbed, unstressed state (the transfer of a uniform field is
//     exact);
//   - in an impact, each body's mass and axial momentum are kept to
//     round-off, Σ m e_int to round-off, and what the transfer changed of
//     the kinetic, internal and penalty-spring energy is the ledger's
//     `remap` sink, so that the ledger's total is the same before and after;
//   - the run is the same, bit for bit, on one thread and on two.
#include "cs/fem/explicit_solver.hpp"
#include "cs/fem/remesh.hpp"
#include "fem_seed_impact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace cs;

fem::Problem remeshed_impact(double velocity) {
  fem::Problem p = cs::test::fem_seed_impact(deck::Geometry::axisymmetric, velocity, 12);
  p.options.erosion = false;
  p.options.remesh = true;
  return p;
}

double axial_momentum(const fem::ExplicitSolver& s, int body) { return s.body_mass(body) * s.body_com_velocity(body)[1]; }

TEST(FemRemesh, KeepsAFlyingParticleUniform) {
  fem::ExplicitSolver s(remeshed_impact(700.0));
  const double m0 = s.body_mass(0);
  ASSERT_TRUE(s.remesh_now(0)) << s.failure();
  EXPECT_EQ(s.remesh_summary().remeshes[0], 1);
  EXPECT_NEAR(s.body_mass(0), m0, 1e-14 * m0);
  const double worst_dv = cs::test::largest_flight_velocity_error(s, 700.0);
  EXPECT_LT(worst_dv, 1e-9);  // [m/s], of 700
  ASSERT_TRUE(s.step()) << s.failure();
  const double worst_p = cs::test::largest_pressure(s);
  std::printf("particle remeshed: %zu elements; largest |v - v0| %.2g m/s, |p| %.2g Pa after a step\n",
              s.remesh_summary().elements[0], worst_dv, worst_p);
  EXPECT_LT(worst_p, 1e3);  // [Pa]: a density kept to ~1e-14 (K = 79 GPa)
}

TEST(FemRemesh, ConservesMassMomentumAndBooksTheRemap) {
  fem::Problem p = remeshed_impact(700.0);
  p.options.remesh_interval = 2000000000;  // only the remeshes below
  fem::ExplicitSolver s(p);
  const double E0 = s.energies().total();
  ASSERT_TRUE(s.advance_to(8.0e-9)) << s.failure();
  for (int body = 0; body < 2; ++body) {
    const double m[2] = {s.body_mass(0), s.body_mass(1)};
    const double P[2] = {axial_momentum(s, 0), axial_momentum(s, 1)};
    const fem::Energies before = s.energies();
    ASSERT_TRUE(s.remesh_now(body)) << s.failure();
    const fem::Energies after = s.energies();
    const double changed = (after.kinetic + after.internal + after.contact) -
                           (before.kinetic + before.internal + before.contact);
    std::printf("body %d remeshed (%zu elements): kinetic %+.3g %%, internal %+.2g %%, springs %+.3g %% of E0\n", body,
                s.remesh_summary().elements[body], 100.0 * (after.kinetic - before.kinetic) / E0,
                100.0 * (after.internal - before.internal) / E0, 100.0 * (after.contact - before.contact) / E0);
    for (int b = 0; b < 2; ++b) {
      EXPECT_NEAR(s.body_mass(b), m[b], 1e-13 * m[b]);
      EXPECT_NEAR(axial_momentum(s, b), P[b], 1e-12 * m[0] * 700.0) << "body " << b;
    }
    EXPECT_NEAR(after.internal, before.internal, 1e-11 * E0);     // Σ m e_int, by overlaps
    EXPECT_NEAR(after.remap - before.remap, -changed, 1e-14 * E0);  // the sink is the change
    EXPECT_NEAR(after.total(), before.total(), 1e-12 * E0);
  }
  ASSERT_TRUE(s.advance_to(9.0e-9)) << s.failure();
}

TEST(FemRemesh, IsTheSameOnOneThreadAndOnTwo) {
  fem::Problem p1 = remeshed_impact(700.0), p2 = p1;
  p2.threads = 2;
  fem::ExplicitSolver s1(p1), s2(p2);
  ASSERT_TRUE(s1.advance_to(12.0e-9)) << s1.failure();
  ASSERT_TRUE(s2.advance_to(12.0e-9)) << s2.failure();
  EXPECT_GT(s1.remesh_summary().remeshes[0] + s1.remesh_summary().remeshes[1], 0);
  EXPECT_EQ(s1.n_steps(), s2.n_steps());
  EXPECT_EQ(s1.n_nodes(), s2.n_nodes());
  EXPECT_EQ(s1.energies().total(), s2.energies().total());
  for (std::size_t n = 0; n < s1.n_nodes(); n += 7) EXPECT_EQ(s1.node_position(n), s2.node_position(n));
}

}  // namespace
