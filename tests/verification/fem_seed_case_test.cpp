// The seed case (benchmarks/cases/al_on_al_seed.toml) at 780 m/s without
// cohesion, plane strain, coarse (12 elements across the diameter), through
// cs::fem::run() with a run directory: the particle flattens, the substrate
// is cratered, and the run is valid to the end or stops with the distortion
// diagnosis; the run directory holds the record, series and frames.
//
// A pure Lagrangian mesh does not survive the jet that forms at the contact
// edge at this speed (the seed paper, Sect. 1, on FEM's "early end"): with
// fem.erosion = false and 12 elements across the diameter the run stops at
// t ≈ 7.6 ns with the distortion diagnosis. With the default erosion (see
// fem_erosion_impact_test.cpp) the jet's elements go and the run completes;
// the assertions hold either way.
#include "cs/deck/case_deck.hpp"
#include "cs/fem/run.hpp"
#include "scratch_dir.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace cs;

TEST(FemSeedCase, ParticleFlattensAndCratersTheSubstrate) {
  const deck::Case c = deck::load_case(CS_SOURCE_DIR "/benchmarks/cases/al_on_al_seed.toml");
  io::RunRequest req;
  req.velocity = 780.0;
  req.resolution = 12;
  req.cohesion = false;
  req.progress = false;
  req.threads = 1;  // a loaded 2-core CI box: barriers of 2 threads cost more than they gain
  req.out_dir = cs::test::scratch_dir("fem_seed_case_test");
  std::filesystem::remove_all(req.out_dir);
  const io::ResultRecord r = fem::run(c, req);
  std::printf("seed 780 m/s: %s; flattening %.3f, crater %.2f um, penetration %.2f um, COR %.3f, "
              "bonded %d, max T %.0f K, max eqps %.2f, energy error %.3g, %lld elements, "
              "%lld steps, %.1f s, %.3g element-steps/s\n",
              r.status.c_str(), r.flattening_ratio, r.crater_depth_m * 1e6,
              r.penetration_depth_m * 1e6, r.cor, r.bonded, r.max_temperature_K, r.max_eqps,
              r.energy.total_error_rel, r.n_points, r.n_steps, r.wall_s, r.point_steps_per_s);
  ASSERT_EQ(r.status, "ok");  // with erosion (the default) every seed impact completes
  EXPECT_EQ(r.method, "fem");
  EXPECT_GT(r.flattening_ratio, 1.15);             // the disc has spread sideways
  EXPECT_GT(r.crater_depth_m, 0.08 * 25e-6);       // a crater deeper than 2 µm
  EXPECT_GT(r.penetration_depth_m, 0.08 * 25e-6);  // the particle sits in it
  EXPECT_GT(r.max_eqps, 1.0);                      // heavy plastic flow at the interface
  EXPECT_GT(r.max_temperature_K, 350.0);           // adiabatic heating
  const double E0 = r.energy.kinetic + r.energy.internal + r.energy.plastic + r.energy.viscous +
                    r.energy.contact;
  EXPECT_GT(r.energy.plastic, 0.1 * E0);
  EXPECT_LT(r.energy.total_error_rel, 0.05);
  EXPECT_FALSE(r.bonded);    // no cohesion: it rebounds (seed Fig. 3)
  EXPECT_GT(r.cor, 0.005);
  EXPECT_LT(r.cor, 0.5);
  for (const char* f : {"summary.json", "series.h5", "series.csv", "frames.xdmf", "frame_0000.h5",
                        "frames.h5", "points.xdmf"})
    EXPECT_TRUE(std::filesystem::exists(req.out_dir / f)) << f;
}

}  // namespace

// The element loop sums its plastic and viscous works, and the node loop the
// support's work, per element and node and then in index order (not by an
// OpenMP reduction), so 1 and 2 threads give the same bits. 20 elements
// across gives 2258 elements, above the 1000 at which the loops go parallel.
namespace {
void expect_bitwise_identical_for_one_and_two_threads(const std::vector<std::string>& sets) {
  const deck::Case c = deck::load_case(CS_SOURCE_DIR "/benchmarks/cases/al_on_al_seed.toml", sets);
  io::ResultRecord r[2];
  for (int threads : {1, 2}) {
    io::RunRequest req;
    req.velocity = 780.0;
    req.resolution = 20;
    req.progress = false;
    req.threads = threads;
    r[threads - 1] = fem::run(c, req);
  }
  ASSERT_GE(r[0].n_points, 1000);
  EXPECT_EQ(r[0].n_steps, r[1].n_steps);
  EXPECT_GT(r[0].energy.viscous, 0.0);
  EXPECT_EQ(r[0].energy.viscous, r[1].energy.viscous);  // differed in the last bit with reductions
  EXPECT_EQ(r[0].energy.plastic, r[1].energy.plastic);
  EXPECT_EQ(r[0].energy.total_error_rel, r[1].energy.total_error_rel);
  EXPECT_EQ(r[0].max_temperature_K, r[1].max_temperature_K);
  EXPECT_EQ(r[0].crater_depth_m, r[1].crater_depth_m);
  EXPECT_EQ(r[0].status, r[1].status);
}
}  // namespace

TEST(FemSeedCase, BitwiseIdenticalForOneAndTwoThreads) {
  expect_bitwise_identical_for_one_and_two_threads({"simulation.end_time=15 ns"});
}

// Conduction projects, flows and deposits per node and element, in index order.
TEST(FemSeedCase, ConductingBitwiseIdenticalForOneAndTwoThreads) {
  expect_bitwise_identical_for_one_and_two_threads(
      {"simulation.end_time=15 ns", "simulation.heat_conduction=true"});
}
