// Dugdale–Barenblatt bonds on the FEM contact pairs: the elastic Hertz
// impact (axisymmetric, 50 m/s, plasticity off) with the seed's cohesion
// (σc = 6.1 MPa, δc = 0.2 µm). The kinetic energy (2.8e-8 J) dwarfs the
// work of separation, so the sphere still rebounds, every bond breaks, the
// COR drops slightly, and the work done against the bonds is about σc δc
// times the largest Hertz contact area π a², a = 2.9 µm (within a factor 2:
// the ring of nodes at the contact edge carries a whole tributary area).
#include "cs/deck/case_deck.hpp"
#include "cs/fem/run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace cs;

TEST(FemCohesion, BondsBreakAndAbsorbTheirWorkOfSeparation) {
  deck::Case c = deck::load_case(CS_SOURCE_DIR "/benchmarks/cases/fem_hertz_elastic.toml");
  c.cohesion.traction = 6.1e6;
  c.cohesion.critical_opening = 0.2e-6;
  io::RunRequest req;
  req.velocity = 50.0;
  req.resolution = 32;
  req.progress = false;
  req.threads = 1;  // a loaded 2-core CI box: barriers of 2 threads cost more than they gain
  req.cohesion = false;
  const io::ResultRecord off = fem::run(c, req);
  req.cohesion = true;
  const io::ResultRecord on = fem::run(c, req);
  const double a = 2.9e-6, W_est = 6.1e6 * 0.2e-6 * M_PI * a * a;
  std::printf("cohesion: COR off %.4f on %.4f; cohesive work %.3g J (estimate %.3g J); "
              "contact time off %.2f ns on %.2f ns\n",
              off.cor, on.cor, on.energy.cohesive, W_est, off.contact_time_s * 1e9,
              on.contact_time_s * 1e9);
  ASSERT_EQ(off.status, "ok");
  ASSERT_EQ(on.status, "ok");
  EXPECT_DOUBLE_EQ(off.energy.cohesive, 0.0);
  EXPECT_FALSE(on.bonded);  // every bond broke: the sphere left
  EXPECT_LT(on.cor, off.cor);
  EXPECT_GT(on.cor, 0.9);
  EXPECT_GT(on.energy.cohesive, 0.5 * W_est);
  EXPECT_LT(on.energy.cohesive, 2.0 * W_est);
  // The contact time is the span of compression (cs/impact/impact_monitor.hpp):
  // bonds that break within 0.2 µm of opening leave it as it was (measured
  // 38.68 vs 38.71 ns at r = 32; 0.5 % is five times that).
  EXPECT_NEAR(on.contact_time_s, off.contact_time_s, 5e-3 * off.contact_time_s);
}

// The same impact bonded by the exponential law with shear (β = 1) at the
// seed's fracture energy (σc = 6.1 MPa / e at the seed's δc, so Gc = e σc δc
// = 1.22 J/m²): every bond still breaks, and the work against them is again
// about Gc π a² (measured 4.4e-11 J, as with the seed's law; the estimate
// 3.2e-11 J; the same factor-2 band).
TEST(FemCohesion, MixedModeBondsAbsorbTheirWorkOfSeparation) {
  deck::Case c = deck::load_case(CS_SOURCE_DIR "/benchmarks/cases/fem_hertz_elastic.toml");
  c.cohesion.law = mat::CohesiveShape::exponential;
  c.cohesion.traction = 6.1e6 / std::exp(1.0);
  c.cohesion.critical_opening = 0.2e-6;
  c.cohesion.shear_weight = 1.0;
  io::RunRequest req;
  req.velocity = 50.0;
  req.resolution = 32;
  req.progress = false;
  req.threads = 1;
  req.cohesion = true;
  const io::ResultRecord on = fem::run(c, req);
  const double a = 2.9e-6, W_est = c.cohesion.cohesive_law().fracture_energy() * M_PI * a * a;
  std::printf("mixed-mode cohesion: COR %.4f, cohesive work %.3g J (estimate %.3g J), energy error %.3g\n",
              on.cor, on.energy.cohesive, W_est, on.energy.total_error_rel);
  ASSERT_EQ(on.status, "ok");
  EXPECT_FALSE(on.bonded);
  EXPECT_GT(on.cor, 0.9);
  EXPECT_GT(on.energy.cohesive, 0.5 * W_est);
  EXPECT_LT(on.energy.cohesive, 2.0 * W_est);
}

}  // namespace
