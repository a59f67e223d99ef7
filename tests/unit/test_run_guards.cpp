// The harness's guards against hostile input and concurrent writers:
// strict command-line lists, the run-size estimate, the output lock and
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

#include <cmath>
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

/// SPH's memory per point with the given step.
impact::StepModel sph_steps(double courant = impact::kCourantLowerBound, double fixed = 0.0,
                            const char* key = "") {
  impact::StepModel m;
  m.bytes_per_point = impact::kSphBytesPerPoint;
  m.courant = courant;
  m.fixed_time_step = fixed;
  m.step_key = key;
  return m;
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
  const impact::RunSize s = impact::estimate_run_size(c, req, sph_steps());
  // ceil(π/4 D² / dx²) + ceil(7D / dx)² at dx = D/12: 114 + 7056 points (the SPH lattice has 7421).
  EXPECT_EQ(s.points, 114.0 + 84.0 * 84.0);
  // dt = 0.2 dx / (c_L + v); steps = ceil(max_end_time / dt) = ceil(300 ns / dt).
  const double dx = 25e-6 / 12;
  const double c_L = mat::find_material("aluminium-seed").longitudinal_wave_speed();
  EXPECT_EQ(s.steps, std::ceil(300e-9 * (c_L + 780.0) / (0.2 * dx)));
  impact::RunLimits l;
  l.memory_bytes = 1e9;
  EXPECT_TRUE(impact::exceeds(s, l).empty());
  l.point_steps = 0.5 * s.point_steps();
  EXPECT_NE(impact::exceeds(s, l).why.find("point-steps"), std::string::npos);
  req.resolution = 100000;
  const impact::RunSize huge = impact::estimate_run_size(c, req, sph_steps());
  EXPECT_NE(impact::exceeds(huge, l).why.find("of memory"), std::string::npos);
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

// The step count follows the time step the method will take: a deck's CFL
// number, a fixed step, and conduction's diffusion limit (run_size.hpp).
TEST(RunSize, StepsFollowTheMethodsTimeStep) {
  deck::Case c = seed();
  io::RunRequest req;
  req.resolution = 12;
  req.velocity = 780.0;
  const double base = impact::estimate_run_size(c, req, sph_steps()).steps;
  const impact::StepModel slow = sph_steps(0.02);
  EXPECT_NEAR(impact::estimate_run_size(c, req, slow).steps / base, 10.0, 1e-3);
  const impact::StepModel fixed = sph_steps(0.2, 1e-12, "sph.fixed_time_step");
  const impact::RunSize f = impact::estimate_run_size(c, req, fixed);
  EXPECT_EQ(f.steps, std::ceil(300e-9 / 1e-12));
  impact::RunLimits l;
  l.memory_bytes = 1e9;
  l.point_steps = 1e6;
  EXPECT_EQ(impact::exceeds(f, l).key, "sph.fixed_time_step");
  // A free disk of 0 bytes is a limit, not "unknown".
  l.point_steps = 1e30;
  l.output_bytes = 0.0;
  EXPECT_EQ(impact::exceeds(f, l).key, "output.frames");
}

TEST(RunSize, ABodyThinnerThanTwoSpacingsIsRefused) {
  deck::Case c = seed();
  io::RunRequest req;
  req.resolution = 20;  // dx = 1.25 um
  EXPECT_TRUE(impact::unresolvable_body(c, req).empty());
  c.substrate.depth = 2.4e-6;
  EXPECT_EQ(impact::unresolvable_body(c, req).key, "substrate.depth");
  req.resolution = 10;
  EXPECT_EQ(impact::unresolvable_body(c, req).key, "substrate.depth");
  c.substrate.depth = 175e-6;
  c.particle.shape = deck::ParticleShape::rectangle;
  c.particle.height = 1e-12;
  EXPECT_EQ(impact::unresolvable_body(c, req).key, "particle.height");
}
