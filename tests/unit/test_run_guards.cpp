// The harness's guards against hostile input and concurrent writers (issue
// 16): strict command-line lists, the run-size estimate, the output lock and
// the identity a sweep needs of a record before it reuses it.
#include "cs/deck/case_deck.hpp"
#include "cs/impact/run_size.hpp"
#include "cs/mat/material_library.hpp"
#include "cs/io/result_record.hpp"
#include "compare.hpp"
#include "output_lock.hpp"
#include "sweep.hpp"
#include "scratch_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

namespace fs = std::filesystem;
using namespace cs;

namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

deck::Case seed() {
  return deck::load_case(std::string(CS_SOURCE_DIR) + "/benchmarks/cases/al_on_al_seed.toml");
}

}  // namespace

TEST(CommandLineLists, VelocitiesAreStrict) {
  EXPECT_EQ(bench::parse_velocity_list("500:1000:50").size(), 11u);
  EXPECT_EQ(bench::parse_velocity_list("0.5 km/s,600").at(0), 500.0);
  EXPECT_EQ(message_of([] { bench::parse_velocity_list("500,500"); }),
            "--velocities: 500 m/s is listed twice");
  // Once an empty list that silently fell back to the deck's sweep.
  EXPECT_EQ(message_of([] { bench::parse_velocity_list("1:1e300:1"); }),
            "--velocities: range '1:1e300:1' gives 1e+300 values, more than the 10000 a deck may list");
  EXPECT_NE(message_of([] { bench::parse_velocity_list("500um"); }).find("--velocities: unit 'um'"),
            std::string::npos);
}

TEST(CommandLineLists, ResolutionsAreWholeNumbers) {
  EXPECT_EQ(bench::parse_resolution_list("12,20,40"), (std::vector<int>{12, 20, 40}));
  EXPECT_EQ(message_of([] { bench::parse_resolution_list("8x"); }),
            "--resolutions: '8x' is not a whole number");
  EXPECT_EQ(message_of([] { bench::parse_resolution_list("abc"); }),
            "--resolutions: 'abc' is not a whole number");
  EXPECT_EQ(message_of([] { bench::parse_resolution_list("3"); }),
            "--resolutions: 3 is below the minimum, 4");
  EXPECT_EQ(message_of([] { bench::parse_resolution_list("12,12"); }),
            "--resolutions: 12 is listed twice");
  EXPECT_EQ(message_of([] { bench::parse_resolution_list("99999999999"); }),
            "--resolutions: '99999999999' is not a whole number");
}

TEST(RunSize, SeedCaseEstimateAndLimits) {
  const deck::Case c = seed();
  io::RunRequest req;
  req.resolution = 12;
  req.velocity = 780.0;
  const impact::RunSize s = impact::estimate_run_size(c, req, impact::kSphBytesPerPoint);
  // (π/4 D² + 7D × 7D) / (D/12)² = 113.1 + 7056 points (the SPH lattice has 7421).
  EXPECT_NEAR(s.points, 7169.1, 0.1);
  // dt = 0.2 dx / (c_L + v); steps = max_end_time / dt = 300 ns / dt.
  const double dx = 25e-6 / 12;
  const double c_L = mat::find_material("aluminium-seed").longitudinal_wave_speed();
  EXPECT_NEAR(s.steps, 300e-9 * (c_L + 780.0) / (0.2 * dx), 1e-6 * s.steps);
  impact::RunLimits l;
  l.memory_bytes = 1e9;
  EXPECT_EQ(impact::exceeds(s, l), "");
  l.point_steps = 0.5 * s.point_steps();
  EXPECT_NE(impact::exceeds(s, l).find("point-steps"), std::string::npos);
  req.resolution = 100000;
  const impact::RunSize huge = impact::estimate_run_size(c, req, impact::kSphBytesPerPoint);
  EXPECT_NE(impact::exceeds(huge, l).find("of memory"), std::string::npos);
}

TEST(OutputLock, SecondWriterIsRefusedUntilTheFirstLetsGo) {
  const fs::path dir = cs::test::scratch_dir("output_lock") / "run";
  fs::remove_all(dir.parent_path());
  {
    const bench::OutputLock first(dir);
    const std::string e = message_of([&] { bench::OutputLock second(dir); });
    EXPECT_NE(e.find("another csbench is writing " + dir.string()), std::string::npos) << e;
  }
  EXPECT_EQ(message_of([&] { bench::OutputLock again(dir); }), "");
  EXPECT_FALSE(fs::exists(dir));  // the lock lives beside the directory, not in it
}

TEST(RunIdentity, AStaleRecordIsNotReused) {
  io::ResultRecord r;
  r.method = "sph";
  r.velocity_m_s = 600.0;
  r.resolution = 12;
  r.cohesion = false;
  r.provenance.deck_sha256 = "abc";
  const io::RunIdentity id{"sph", "abc", 600.0, 12, false};
  EXPECT_TRUE(io::is_run_of(r, id));
  for (auto changed : {io::RunIdentity{"fem", "abc", 600.0, 12, false},
                       io::RunIdentity{"sph", "abd", 600.0, 12, false},
                       io::RunIdentity{"sph", "abc", 600.0000001, 12, false},
                       io::RunIdentity{"sph", "abc", 600.0, 16, false},
                       io::RunIdentity{"sph", "abc", 600.0, 12, true}})
    EXPECT_FALSE(io::is_run_of(r, changed));
}

TEST(KeptAside, CompareSkipsTheDirectoriesKeptBesideARun) {
  const fs::path sweep = cs::test::scratch_dir("kept_aside");
  fs::remove_all(sweep);
  io::ResultRecord r;
  r.method = "sph";
  r.case_name = "seed";
  r.velocity_m_s = 600.0;
  r.resolution = 8;
  r.status = "ok";
  for (const char* d : {"sph_v600_r8_coh-off", "sph_v600_r8_coh-off.partial",
                        "sph_v600_r8_coh-off.failed", "sph_v600_r8_coh-off.stale-0123456789ab"})
    io::write_result(r, sweep / d / "summary.json");
  EXPECT_EQ(bench::collect_runs({sweep}).runs.size(), 1u);
  EXPECT_FALSE(io::is_kept_aside("a/sph_v600_r8_coh-off"));
  EXPECT_TRUE(io::is_kept_aside("a/b.partial"));
  fs::remove_all(sweep);
}
