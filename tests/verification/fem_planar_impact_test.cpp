// Symmetric planar impact: a flyer slab hits an identical target slab at v
// (plane strain, lateral motion held: uniaxial strain, penalty contact
// between the slabs). Behind the shock the pressure must be the Hugoniot
// state P = ρ0 (c + S up) up, up = v/2 (DESIGN.md: 3.88 GPa at 500 m/s,
// 8.21 GPa at 1000 m/s), within 0.6 % (3.3–3.75 × the +0.16 % and −0.18 %
// achieved). The material is the seed aluminium with
// its strength removed (A = B = 0), so that the mean pressure is the whole
// longitudinal stress as in the hydrodynamic Hugoniot table; with strength
// the elastic precursor and the 2/3 Y offset would blur the comparison.
#include "cs/fem/block_problem.hpp"
#include "cs/fem/explicit_solver.hpp"
#include "cs/mat/hugoniot.hpp"
#include "cs/mat/material_library.hpp"
#include "verification_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace cs;

double shocked_pressure(double v) {
  mat::MaterialParams al = mat::find_material("aluminium-seed");
  al.jc.A = 0.0;
  al.jc.B = 0.0;
  const double L = 200.0e-6, h = 1.0e-6, gap = 0.05e-6;
  fem::ExplicitSolver s(fem::BlockProblem(al)
                            .block({-L - gap, 0.0, -gap, h, 200, 1, 0, v, 0.0})  // flyer
                            .block({0.0, 0.0, L, h, 200, 1, 1, 0.0, 0.0})        // target
                            .uniaxial_strain()
                            .threads(1));
  const double Us = mat::linear_us_up_shock(al, v).shock_velocity;
  // The shock has run 0.6 L into the target; sample 0.15 L … 0.45 L.
  EXPECT_TRUE(s.advance_to(gap / v + 0.6 * L / Us)) << s.failure();
  EXPECT_EQ(s.n_eroded(), 0u);  // a planar shock distorts nothing
  double sum = 0.0;
  int n = 0;
  for (std::size_t e = 0; e < s.n_elements(); ++e) {
    const auto c = s.element_centroid(e);
    if (s.element_body(e) == 1 && c[0] > 0.15 * L && c[0] < 0.45 * L) {
      sum += s.element_pressure(e);
      ++n;
    }
  }
  return sum / n;
}

class FemPlanarImpact : public ::testing::TestWithParam<double> {};

TEST_P(FemPlanarImpact, ShockPressureMatchesHugoniotWithinSixTenthsOfAPercent) {
  const double v = GetParam();
  const mat::MaterialParams al = mat::find_material("aluminium-seed");
  const double P_ref = mat::linear_us_up_shock(al, v).pressure;
  const double P = shocked_pressure(v);
  std::printf("planar impact v = %.0f m/s: P = %.3f GPa, Hugoniot %.3f GPa, error %.2f %%\n", v,
              P * 1e-9, P_ref * 1e-9, 100.0 * (P / P_ref - 1.0));
  cs::test::expect_verified("fem_hugoniot_" + std::to_string(static_cast<int>(v)),
                            "shocked pressure [Pa]", P, P_ref, 6e-3,
                            "linear Us-up Hugoniot rho0 (c + S up) up, seed Table 1");
}

INSTANTIATE_TEST_SUITE_P(DesignTable, FemPlanarImpact, ::testing::Values(500.0, 1000.0));

TEST(FemPlanarImpact, ReferenceTableOfDesign) {
  const mat::MaterialParams al = mat::find_material("aluminium-seed");
  EXPECT_NEAR(mat::linear_us_up_shock(al, 500.0).pressure * 1e-9, 3.88, 0.01);
  EXPECT_NEAR(mat::linear_us_up_shock(al, 1000.0).pressure * 1e-9, 8.21, 0.01);
}

}  // namespace
