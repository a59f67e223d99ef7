// av_limiter: Π_ij from the velocity jump reconstructed at the pair's midpoint,
// v_ij − ½ φ_ij (L_i + L_j) r_ij, φ_ij the van Leer limiter of the projected
// gradients (Frontiere, Raskin & Owen 2017, Sect. 2.4). In a linear velocity
// field the kernel-corrected gradient is exact, both projections agree (φ = 1)
// and the jump vanishes: no viscous heating, where the plain viscosity heats
// every approaching pair. Across a velocity jump (two blocks colliding) the
// projections disagree and the viscosity stays.
// Would fail if: the reconstruction used the whole separation instead of half
// (the jump reverses, −v_ij, and the approaching test keeps Π = 0 anyway, so
// it is checked through the collision's heating), the reflected neighbour's
// gradient were not mirrored (RZ), or the limiter were dropped (φ = 1
// everywhere: the collision loses most of its viscosity).

#include "sph_switch_fixtures.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <numeric>
#include <vector>

namespace {

using namespace cs::sph;
using namespace cs_sph_switch_test;

std::vector<double> heat_after_one_step(const VelocityField& v, int n, bool limiter) {
  SphOptions o;
  o.fixed_time_step = 1e-12;
  o.artificial_stress = false;  // viscous_work also books its work
  o.av_limiter = limiter;
  Solver s(block(n, kDx, v), o, ContactSetup{}, kBox);
  EXPECT_TRUE(s.step()) << s.failure();
  return s.system().particles.viscous_work;
}

TEST(SphAvLimiter, LinearVelocityFieldsAreNotDissipated) {
  const int n = 20;
  const std::array<double, 4> fields[] = {
      {-1e8, 0.0, 0.0, -1e8},     // uniform compression
      {-0.5e8, -1e8, 1e8, -0.5e8},  // compression and rotation
      {0.0, 1e8, 0.0, 0.0},       // simple shear
  };
  for (const auto& A : fields) {
    const VelocityField v = [A](double x, double y) {
      return std::array<double, 2>{A[0] * x + A[1] * y, A[2] * x + A[3] * y};
    };
    const std::vector<double> plain = heat_after_one_step(v, n, false);
    const std::vector<double> limited = heat_after_one_step(v, n, true);
    double max_plain = 0.0, max_ratio = 0.0;
    for (std::size_t i : interior(n, 3)) {
      max_plain = std::max(max_plain, plain[i]);
      max_ratio = std::max(max_ratio, std::abs(limited[i]) / plain[i]);
    }
    std::cout << "A = (" << A[0] << ", " << A[1] << ", " << A[2] << ", " << A[3]
              << "): limited / plain heating at most " << max_ratio << "\n";
    EXPECT_GT(max_plain, 0.0);    // the plain viscosity heats this flow
    // The limited one does not: what is left (measured 9.6e-8 in compression,
    // 2.4e-8 with rotation, 3e-16 in shear) is the gradient of the step's
    // stress pass read against the velocities of its momentum pass.
    EXPECT_LT(max_ratio, 5e-7);
  }
}

// Two blocks meet at x = 0 at ±50 m/s: the particles next to the interface
// see a jump, not a gradient, and keep their viscosity.
TEST(SphAvLimiter, AVelocityJumpKeepsItsViscosity) {
  const int n = 20;
  const VelocityField v = [](double x, double) {
    return std::array<double, 2>{x < 0.0 ? 50.0 : -50.0, 0.0};
  };
  const std::vector<double> plain = heat_after_one_step(v, n, false);
  const std::vector<double> limited = heat_after_one_step(v, n, true);
  const double sum_plain = std::accumulate(plain.begin(), plain.end(), 0.0);
  const double sum_limited = std::accumulate(limited.begin(), limited.end(), 0.0);
  std::cout << "collision: limited / plain heating " << sum_limited / sum_plain << "\n";
  EXPECT_GT(sum_plain, 0.0);
  EXPECT_GT(sum_limited / sum_plain, 0.5);  // measured 0.58
  EXPECT_LE(sum_limited / sum_plain, 1.0 + 1e-12);
}

}  // namespace
