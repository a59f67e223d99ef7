// Elastic particle (plasticity off) on an elastic substrate at low speed: the
// impact is nearly conservative, so the coefficient of restitution must exceed
// 0.9 (Hertzian limit COR → 1, DESIGN.md); the loss is elastic waves left in
// the substrate and artificial-viscosity heat.
#include "cs/sph/run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

namespace {

TEST(SphElasticRebound, LowSpeedElasticImpactCorAboveNinetyPercent) {
  auto c = cs::deck::load_case(std::filesystem::path(CS_SOURCE_DIR) /
                               "benchmarks/cases/al_on_al_seed.toml");
  c.simulation.plasticity = false;
  c.simulation.end_time = 150e-9;
  cs::io::RunRequest req;
  req.velocity = 50.0;
  req.resolution = 12;
  req.progress = false;
  const auto r = cs::sph::run(c, req);
  std::cout << "elastic 50 m/s: COR " << r.cor << ", contact time " << r.contact_time_s * 1e9
            << " ns, energy error " << r.energy.total_error_rel << ", steps " << r.n_steps << "\n";
  ASSERT_TRUE(r.ok()) << r.status;
  EXPECT_FALSE(r.bonded);
  EXPECT_GT(r.cor, 0.9);
  EXPECT_LE(r.cor, 1.0 + 1e-3);
  EXPECT_LT(r.max_eqps, 1e-12);  // no plastic flow
}

}  // namespace
