// Longitudinal elastic wave speed in a bar under uniaxial strain: the end of
// a plane-strain bar (lateral motion held) is driven at 1 m/s; the front's
// arrival (the half-amplitude crossing of the particle velocity) at two
// stations gives the speed, which must be sqrt((K + 4G/3)/ρ) = 6.50 km/s for
// the seed aluminium (docs/design.md) within 0.3 % (4 × the −0.07 % achieved).
#include "cs/fem/block_problem.hpp"
#include "cs/fem/explicit_solver.hpp"
#include "cs/mat/material_library.hpp"
#include "verification_record.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace cs;

TEST(FemWaveSpeed, LongitudinalSpeedInUniaxialStrainWithinThreeTenthsOfAPercent) {
  const mat::MaterialParams al = mat::find_material("aluminium-seed");
  const double c_L = al.longitudinal_wave_speed();
  EXPECT_NEAR(c_L, 6500.0, 30.0);  // DESIGN.md reference number

  const double L = 1.0e-3, h = L / 200;
  fem::ExplicitSolver s(fem::BlockProblem(al)
                            .elastic()
                            .block({0.0, 0.0, L, h, 200, 1, 0, 0.0, 0.0})
                            .uniaxial_strain()
                            .drive_left_end(1.0)
                            .threads(1));

  const double x1 = 0.25 * L, x2 = 0.75 * L;
  const std::size_t n1 = s.nearest_node(x1, 0.0), n2 = s.nearest_node(x2, 0.0);
  double t1 = -1.0, t2 = -1.0, v1_prev = 0.0, v2_prev = 0.0, t_prev = 0.0;
  while (s.time() < 0.95 * L / c_L && (t1 < 0 || t2 < 0)) {
    ASSERT_TRUE(s.step()) << s.failure();
    const double v1 = s.node_velocity(n1)[0], v2 = s.node_velocity(n2)[0], t = s.time();
    // Linear interpolation of the 0.5 m/s crossing between steps.
    if (t1 < 0 && v1 >= 0.5) t1 = t_prev + (0.5 - v1_prev) / (v1 - v1_prev) * (t - t_prev);
    if (t2 < 0 && v2 >= 0.5) t2 = t_prev + (0.5 - v2_prev) / (v2 - v2_prev) * (t - t_prev);
    v1_prev = v1, v2_prev = v2, t_prev = t;
  }
  ASSERT_GT(t1, 0.0);
  ASSERT_GT(t2, t1);
  const double c = (s.node_position(n2)[0] - s.node_position(n1)[0]) / (t2 - t1);
  RecordProperty("wave_speed_m_s", std::to_string(c));
  std::printf("FEM wave speed %.1f m/s, theory %.1f m/s, error %.2f %%\n", c, c_L,
              100.0 * (c / c_L - 1.0));
  cs::test::expect_verified("fem_wave_speed", "c_L, uniaxial-strain bar [m/s]", c, c_L, 3e-3,
                            "sqrt((K + 4G/3)/rho), seed Table 1");
}

}  // namespace
