// Jet-tip stability under the kernel correction: the seed case at 1000 m/s and r = 40
// on a small substrate (tests/data/sph_jet_tip_r40.toml), its first 40 ns.
// The jet tips are clusters of 6–7 particles whose kernel-correction matrix M
// has one small eigenvalue; with the old conditioning test (det M > 0.1) B
// reached ≈ 18 along one direction there, the energy budget drifted (3.5 % by
// 30 ns in the full case) and a tip particle left at ~10⁶ m/s at 33 ns. With
// B limited in every direction (stress_update.cpp) the run stays within its
// budget and no particle moves much faster than the impact.
#include "cs/deck/case_deck.hpp"
#include "cs/sph/impact_setup.hpp"
#include "cs/sph/solver.hpp"
#include "cs/sph/sph_options.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <omp.h>

namespace {

TEST(SphJetTip, StableAt1000MetresPerSecondAndResolution40) {
  const auto c =
      cs::deck::load_case(std::filesystem::path(CS_TEST_DATA_DIR) / "sph_jet_tip_r40.toml");
  const auto o = cs::sph::parse_sph_options(c);
  const double v0 = c.impact.velocity;
  auto setup = cs::sph::build_impact(c, o, v0, c.simulation.resolution, false);
  std::vector<double> damping = std::move(setup.damping_rate);
  cs::sph::Solver s(std::move(setup.system), o, setup.contact, setup.domain);
  s.set_absorbing_layer(std::move(damping));
  const double e0 = s.energy().total();
  double worst_error = 0.0;
  while (s.time() < c.simulation.end_time) {
    ASSERT_TRUE(s.step()) << s.failure();
    if (s.steps() % 50 == 0) {
      const auto e = s.energy();
      worst_error = std::max(worst_error, std::abs(e.total() + e.absorbed - e0) / e0);
    }
  }
  const auto& p = s.system().particles;
  double v_max = 0.0, t_min = 1e300, t_max = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    v_max = std::max(v_max, std::hypot(p.vx[i], p.vy[i]));
    t_min = std::min(t_min, p.state[i].T);
    t_max = std::max(t_max, p.state[i].T);
  }
  std::cout << "steps " << s.steps() << ", worst budget error " << worst_error << ", max |v| "
            << v_max << " m/s, T " << t_min << "–" << t_max << " K\n";
  EXPECT_LT(worst_error, 5e-3);  // 1.5e-3 with the fix; the old test blew up at 26.8 ns
  EXPECT_LT(v_max, 3.0 * v0);
  EXPECT_GT(t_min, 0.0);
}

}  // namespace
