// The copper Taylor bar of Wilkins & Guinan (1973) with the FEM reference in
// axisymmetry (benchmarks/cases/taylor_bar_cu.toml: L0 32.4 mm, R0 3.2 mm,
// 227 m/s onto a rigid frictionless wall, 80 µs) at 8 elements across the
// rod. Published final state: length 21.42–21.48 mm, foot radius 7.11–7.22 mm
// (Simo 1992 7.12; Zienkiewicz 7.11; a converged FE study 7.22). Achieved
// (results/taylor_bar.md): 21.56 mm and 7.37 mm, unchanged at 16 and 32
// across (21.55, 7.37–7.39): +0.5 % of the band's middle 21.45 mm, held to
// 1.5 %; +2.1 % of 7.22 mm, held to the 3 % target.
#include "cs/deck/case_deck.hpp"
#include "cs/fem/run.hpp"
#include "verification_record.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace {

using namespace cs;

TEST(FemTaylorBar, CopperBarFinalLengthAndFootRadius) {
  const deck::Case c = deck::load_case(CS_SOURCE_DIR "/benchmarks/cases/taylor_bar_cu.toml");
  io::RunRequest req;
  req.velocity = c.impact.velocity;
  req.resolution = 8;
  req.progress = false;
  req.threads = 1;
  const io::ResultRecord r = fem::run(c, req);
  std::printf("FEM Taylor bar r = 8: %s, final length %.3f mm, foot radius %.3f mm, energy "
              "error %.3g, %lld steps\n",
              r.status.c_str(), r.final_length_m * 1e3, r.foot_radius_m * 1e3,
              r.energy.total_error_rel, r.n_steps);
  ASSERT_EQ(r.status, "ok");
  test::expect_verified("fem_taylor_bar_length", "final length, Cu Taylor bar, RZ [m]",
                        r.final_length_m, 21.45e-3, 0.015,
                        "Wilkins & Guinan 1973; Simo 1992, Zienkiewicz: 21.42-21.48 mm");
  test::expect_verified("fem_taylor_bar_foot", "foot radius, Cu Taylor bar, RZ [m]",
                        r.foot_radius_m, 7.22e-3, 0.03,
                        "converged FE study 7.22 mm (Simo 1992 7.12, Zienkiewicz 7.11)");
  // 6.8e-4 achieved; 3e-3 is 4.4 × that.
  test::expect_bounded("fem_taylor_bar_energy", "energy budget error", r.energy.total_error_rel,
                       3e-3, "energy conservation: exact zero");
}

}  // namespace
