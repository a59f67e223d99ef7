// Output directories are csbench's alone (output_dir.hpp), and every run of a
// sweep has a name of its own (run_name).
#include "output_dir.hpp"
#include "solver_dispatch.hpp"
#include "scratch_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace fs = std::filesystem;
using cs::bench::OutputKind;

TEST(OutputDir, OneSpellingPerPlace) {
  EXPECT_EQ(cs::bench::normal_output_path("o/"), fs::path("o"));
  EXPECT_EQ(cs::bench::normal_output_path("./a//o///"), fs::path("a/o"));
  EXPECT_EQ(cs::bench::normal_output_path("/tmp/o/"), fs::path("/tmp/o"));
  for (const char* bad : {"", ".", "./", "..", "/", "a/.."})
    EXPECT_THROW(cs::bench::normal_output_path(bad), std::invalid_argument) << bad;
}

TEST(OutputDir, OnlyCsbenchsOwnIsClaimed) {
  const fs::path root = cs::test::scratch_dir("output_dir_claim");
  fs::remove_all(root);
  fs::create_directories(root / "empty");
  EXPECT_NO_THROW(cs::bench::claim_output_dir(root / "absent", OutputKind::run));
  EXPECT_NO_THROW(cs::bench::claim_output_dir(root / "empty", OutputKind::run));
  // A user's folder and a user's file are refused, and left as they were.
  fs::create_directories(root / "thesis");
  std::ofstream(root / "thesis" / "thesis.tex") << "x";
  std::ofstream(root / "notes.txt") << "x";
  EXPECT_THROW(cs::bench::claim_output_dir(root / "thesis", OutputKind::run), std::invalid_argument);
  EXPECT_THROW(cs::bench::remove_output_dir(root / "thesis", OutputKind::run), std::invalid_argument);
  EXPECT_TRUE(fs::exists(root / "thesis" / "thesis.tex"));
  EXPECT_THROW(cs::bench::claim_output_dir(root / "notes.txt", OutputKind::run), std::invalid_argument);
  // A marked run directory is a run's, not a sweep's.
  cs::bench::mark_output_dir(root / "run", OutputKind::run);
  std::ofstream(root / "run" / "anything") << "x";
  EXPECT_NO_THROW(cs::bench::claim_output_dir(root / "run", OutputKind::run));
  EXPECT_THROW(cs::bench::claim_output_dir(root / "run", OutputKind::sweep), std::invalid_argument);
  // A run written before markers: only a run's files, a summary among them.
  fs::create_directories(root / "old");
  for (const char* f : {"summary.json", "series.h5", "frames.xdmf"}) std::ofstream(root / "old" / f) << "x";
  EXPECT_NO_THROW(cs::bench::claim_output_dir(root / "old", OutputKind::run));
  std::ofstream(root / "old" / "thesis.tex") << "x";
  EXPECT_THROW(cs::bench::claim_output_dir(root / "old", OutputKind::run), std::invalid_argument);
  // A sweep written before markers: its tables, run locks and runs, nothing else.
  fs::create_directories(root / "sweep");
  fs::copy(root / "run", root / "sweep" / "sph_v600_r8_coh-off");
  for (const char* f : {"sweep.csv", ".sph_v600_r8_coh-off.lock"}) std::ofstream(root / "sweep" / f) << "x";
  EXPECT_NO_THROW(cs::bench::claim_output_dir(root / "sweep", OutputKind::sweep));
  std::ofstream(root / "sweep" / "thesis.tex") << "x";
  EXPECT_THROW(cs::bench::claim_output_dir(root / "sweep", OutputKind::sweep), std::invalid_argument);
  cs::bench::remove_output_dir(root / "run", OutputKind::run);
  EXPECT_FALSE(fs::exists(root / "run"));
  fs::remove_all(root);
}

TEST(RunName, TheExactVelocity) {
  EXPECT_EQ(cs::bench::run_name("sph", 600.0, 20, false), "sph_v600_r20_coh-off");
  EXPECT_EQ(cs::bench::run_name("fem", 537.5, 8, true), "fem_v537.5_r8_coh-on");
  // %g gave 600 for both: one row for two velocities.
  EXPECT_EQ(cs::bench::run_name("sph", 600.0001, 8, false), "sph_v600.0001_r8_coh-off");
  EXPECT_NE(cs::bench::run_name("sph", 1234.5678, 8, false), cs::bench::run_name("sph", 1234.57, 8, false));
}
