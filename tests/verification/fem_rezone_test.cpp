// The rezone ([fem.experimental] rezone, src/rezone.cpp) moves interior nodes and
// remaps the state onto the moved mesh. What it must keep, checked on the
// seed particle in RZ at r = 12:
//   - a uniform state stays uniform: a particle in free flight, every
//     interior node moved, keeps its velocity and its density to round-off
//     (a density off by 1e-3 would show as 80 MPa of pressure in the next
//     step, K = ρ0 c0² = 79 GPa);
//   - in an impact, mass, momentum and Σ m e_int are conserved to round-off,
//     and the kinetic energy it changes is what it reports, and small;
//   - the run is the same, bit for bit, on one thread and on two.
#include "cs/fem/explicit_solver.hpp"
#include "cs/fem/rezone.hpp"
#include "fem_seed_impact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace cs;

fem::Problem rezoned_impact(double velocity) {
  fem::Problem p = cs::test::fem_seed_impact(deck::Geometry::axisymmetric, velocity, 12);
  p.options.rezone = true;
  return p;
}

std::array<double, 2> momentum(const fem::ExplicitSolver& s, int body) {
  const auto v = s.body_com_velocity(body);
  return {{s.body_mass(body) * v[0], s.body_mass(body) * v[1]}};
}

TEST(FemRezone, KeepsAFlyingParticleUniform) {
  fem::Problem p = rezoned_impact(700.0);
  p.options.rezone_quality = 1.0;  // every element: every interior node moves
  fem::ExplicitSolver s(p);
  const double m0 = s.body_mass(0);
  const long long moves = s.rezone_now();
  EXPECT_GT(moves, 20);  // 42: the moves that would worsen an element are refused
  EXPECT_NEAR(s.body_mass(0), m0, 1e-14 * m0);
  const double worst_dv = cs::test::largest_flight_velocity_error(s, 700.0);
  EXPECT_LT(worst_dv, 1e-10);  // [m/s], of 700
  ASSERT_TRUE(s.step()) << s.failure();
  const double worst_p = cs::test::largest_pressure(s);
  std::printf("%lld moves; largest |v - v0| %.2g m/s, |p| %.2g Pa after a step\n", moves, worst_dv, worst_p);
  EXPECT_LT(worst_p, 1e3);  // [Pa]: round-off of a density kept to ~1e-14
}

TEST(FemRezone, ConservesMassMomentumAndInternalEnergyOfAnImpact) {
  fem::Problem p = rezoned_impact(700.0);
  p.options.rezone_interval = 1000000;  // only the pass below
  fem::ExplicitSolver s(p);
  const double E0 = s.energies().total();
  ASSERT_TRUE(s.advance_to(15.0e-9)) << s.failure();
  const double m[2] = {s.body_mass(0), s.body_mass(1)};
  const std::array<double, 2> P[2] = {momentum(s, 0), momentum(s, 1)};
  const fem::Energies before = s.energies();
  const long long moves = s.rezone_now();
  const fem::Energies after = s.energies();
  const fem::RezoneSummary z = s.rezone_summary();
  std::printf("%lld moves (largest %.3g um): kinetic %+.3g %% of E0, internal %+.2g %% of E0\n", moves,
              1e6 * z.max_move, 100.0 * (after.kinetic - before.kinetic) / E0,
              100.0 * (after.internal - before.internal) / E0);
  EXPECT_GT(moves, 0);
  for (int b = 0; b < 2; ++b) {
    EXPECT_NEAR(s.body_mass(b), m[b], 1e-13 * m[b]);
    const auto Pb = momentum(s, b);
    const double scale = m[0] * 700.0;
    for (int c = 0; c < 2; ++c) EXPECT_NEAR(Pb[c], P[b][c], 1e-12 * scale) << "body " << b << ", component " << c;
  }
  EXPECT_NEAR(after.internal, before.internal, 1e-12 * E0);
  EXPECT_NEAR(after.kinetic - before.kinetic, z.kinetic_change, 1e-12 * E0);
  // The central momentum flux changes the kinetic energy by 1.0e-5 E0 here;
  // taking the Q1 field at each moved node's new place changed it by 1.3e-4 E0.
  EXPECT_LT(std::abs(z.kinetic_change), 3e-5 * E0);
  ASSERT_TRUE(s.advance_to(20.0e-9)) << s.failure();
}

TEST(FemRezone, IsTheSameOnOneThreadAndOnTwo) {
  fem::Problem p1 = rezoned_impact(700.0), p2 = p1;
  p2.threads = 2;
  fem::ExplicitSolver s1(p1), s2(p2);
  ASSERT_TRUE(s1.advance_to(20.0e-9)) << s1.failure();
  ASSERT_TRUE(s2.advance_to(20.0e-9)) << s2.failure();
  EXPECT_GT(s1.rezone_summary().node_moves, 0);
  EXPECT_EQ(s1.n_steps(), s2.n_steps());
  EXPECT_EQ(s1.energies().total(), s2.energies().total());
  EXPECT_EQ(s1.rezone_summary().kinetic_change, s2.rezone_summary().kinetic_change);
  for (std::size_t n = 0; n < s1.n_nodes(); n += 7) EXPECT_EQ(s1.node_position(n), s2.node_position(n));
}

}  // namespace
