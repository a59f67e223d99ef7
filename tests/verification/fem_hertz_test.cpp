// Axisymmetric elastic Hertz impact (plasticity off): the 25 µm aluminium
// sphere on the same material at 50 m/s. Hertz's contact time for a sphere on
// a half-space, t_c = 2.87 (m²/(R E*² V))^(1/5), E* = E/(2(1 − ν²)), is
// 39.0 ns (docs/design.md); the FEM contact time (first to last step with a
// pair in compression, cs/impact/impact_monitor.hpp) must be within 4.6 %
// (3 × the −1.55 % achieved at 48 elements across) and the COR above 0.95. The deck is
// benchmarks/cases/fem_hertz_elastic.toml, run through cs::fem::run().
#include "cs/deck/case_deck.hpp"
#include "cs/fem/run.hpp"
#include "cs/mat/material_library.hpp"
#include "verification_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace cs;

TEST(FemHertz, HertzFormulaGivesTheDesignNumber) {
  const mat::MaterialParams al = mat::find_material("aluminium-seed");
  const double R = 12.5e-6, V = 50.0;
  const double m = al.rho0 * 4.0 / 3.0 * M_PI * R * R * R;
  const double nu = al.poisson_ratio(), E = al.youngs_modulus();
  const double Es = E / (2.0 * (1.0 - nu * nu));
  const double tc = 2.87 * std::pow(m * m / (R * Es * Es * V), 0.2);
  EXPECT_NEAR(tc * 1e9, 39.0, 0.3);
}

TEST(FemHertz, ElasticSphereContactTimeAndRestitution) {
  const deck::Case c = deck::load_case(CS_SOURCE_DIR "/benchmarks/cases/fem_hertz_elastic.toml");
  io::RunRequest req;
  req.velocity = c.impact.velocity;
  req.resolution = c.simulation.resolution;
  req.progress = false;
  req.threads = 1;  // a loaded 2-core CI box: barriers of 2 threads cost more than they gain
  const io::ResultRecord r = fem::run(c, req);
  std::printf("Hertz: status %s, contact time %.2f ns (Hertz 39.0 ns, %+.2f %%), COR %.4f, "
              "energy error %.3g, %lld elements, %lld steps, %.3g element-steps/s\n",
              r.status.c_str(), r.contact_time_s * 1e9, 100.0 * (r.contact_time_s / 39.0e-9 - 1.0),
              r.cor, r.energy.total_error_rel, r.n_points, r.n_steps, r.point_steps_per_s);
  ASSERT_EQ(r.status, "ok");
  EXPECT_FALSE(r.bonded);
  cs::test::expect_verified("fem_hertz_contact_time", "contact time, elastic sphere, 50 m/s [s]",
                            r.contact_time_s, 39.0e-9, 0.046,
                            "Hertz: t_c = 2.87 (m^2 / (R E*^2 V))^(1/5) (Johnson 1985)");
  EXPECT_GT(r.cor, 0.95);
  EXPECT_LT(r.cor, 1.01);
  EXPECT_LT(r.max_eqps, 1e-12);  // plasticity off
  // 2.3e-5 of E0; 0.95 % before [fem.experimental] vertex_contact, the gain of nodes
  // sinking unopposed in the wedges behind concave vertices (contact_search.cpp).
  cs::test::expect_bounded("fem_hertz_energy", "energy budget error", r.energy.total_error_rel,
                           1e-4, "energy conservation: exact zero");
}

}  // namespace
