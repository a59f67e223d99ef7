// The sweep machinery on a coarse seed case with the SPH solver: a record for
// every run, a run forced to fail (an impossible velocity) recorded as failed
// while the others succeed, sweep.csv/json written, and a restart that skips
// the complete runs and redoes only the failed one.
#include "cs/deck/case_deck.hpp"
#include "cs/io/result_record.hpp"
#include "mpi_context.hpp"
#include "solver_dispatch.hpp"
#include "sweep.hpp"
#include "scratch_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using namespace cs;

namespace {

deck::Case coarse_seed_case() {
  // Resolution 8 and a 3 D × 2 D substrate keep each run to about a second;
  // 40 ns covers the first contact and the rebound onset.
  return deck::load_case(std::string(CS_SOURCE_DIR) + "/benchmarks/cases/al_on_al_seed.toml",
                         {"simulation.resolution=8", "simulation.end_time=40 ns",
                          "substrate.width=75 um", "substrate.depth=50 um", "output.frames=2"});
}

/// One SPH point at 600 m/s, one thread, into a fresh scratch directory `name`.
bench::SweepOptions one_point_sweep(const std::string& name) {
  bench::SweepOptions opt;
  opt.methods = {"sph"};
  opt.velocities = {600.0};
  opt.out_dir = cs::test::scratch_dir(name);
  opt.threads = 1;
  fs::remove_all(opt.out_dir);
  return opt;
}

}  // namespace

TEST(Sweep, RecordsEveryRunKeepsGoingAfterAFailureAndRestarts) {
  const deck::Case c = coarse_seed_case();
  bench::SweepOptions opt;
  opt.methods = {"sph"};
  // 3e5 m/s is far beyond the EOS fit and the domain: the run must fail with a
  // diagnosis, the other two must not be affected.
  opt.velocities = {600.0, 3.0e5, 800.0};
  opt.cohesion = {false};
  opt.out_dir = cs::test::scratch_dir("sweep");
  opt.threads = 1;
  fs::remove_all(opt.out_dir);
  const bench::MpiContext mpi;

  const bench::SweepOutcome first = bench::run_sweep(c, opt, mpi);
  bench::write_sweep_tables(c, opt, first);
  ASSERT_EQ(first.records.size(), 3u);
  EXPECT_EQ(first.runs_executed, 3);
  EXPECT_EQ(first.runs_skipped, 0);
  int ok = 0;
  for (const auto& r : first.records) {
    if (r.velocity_m_s == 3.0e5) {
      EXPECT_EQ(r.status.rfind("failed: ", 0), 0u) << r.status;
    } else {
      EXPECT_TRUE(r.ok()) << r.velocity_m_s << ": " << r.status;
      ok += r.ok();
    }
  }
  EXPECT_EQ(ok, 2);
  EXPECT_TRUE(fs::exists(opt.out_dir / "sweep.csv"));
  EXPECT_TRUE(fs::exists(opt.out_dir / "sweep.json"));
  std::ifstream csv(opt.out_dir / "sweep.csv");
  int lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  EXPECT_EQ(lines, 4);  // header + 3 runs, the failed one included

  // Restart with the same directory: the two complete runs are skipped.
  const auto stamp = fs::last_write_time(opt.out_dir / "sph_v600_r8_coh-off" / "summary.json");
  const bench::SweepOutcome second = bench::run_sweep(c, opt, mpi);
  EXPECT_EQ(second.runs_skipped, 2);
  EXPECT_EQ(second.runs_executed, 1);
  EXPECT_EQ(fs::last_write_time(opt.out_dir / "sph_v600_r8_coh-off" / "summary.json"), stamp);

  // A failed run into a complete run's directory leaves every file of the
  // complete run alone; its own files go to <dir>.failed.
  io::RunRequest req;
  req.velocity = 3.0e5;
  req.resolution = 8;
  req.out_dir = opt.out_dir / "sph_v600_r8_coh-off";
  req.threads = 1;
  const io::ResultRecord bad = bench::run_method("sph", c, req);
  EXPECT_FALSE(bad.ok());
  EXPECT_TRUE(io::read_result(req.out_dir / "summary.json").ok());
  EXPECT_EQ(fs::last_write_time(req.out_dir / "summary.json"), stamp);
  EXPECT_TRUE(fs::exists(req.out_dir / "series.csv"));
  EXPECT_FALSE(io::read_result(req.out_dir.string() + ".failed/summary.json").ok());
  fs::remove_all(opt.out_dir);
}

TEST(Sweep, TransitionsFromRecords) {
  std::vector<io::ResultRecord> rs(4);
  const double v[] = {600, 700, 800, 900};
  const bool bonded[] = {false, true, true, false};
  for (int i = 0; i < 4; ++i) {
    rs[i].method = "sph";
    rs[i].resolution = 20;
    rs[i].cohesion = true;
    rs[i].velocity_m_s = v[i];
    rs[i].bonded = bonded[i];
  }
  rs[2].status = "failed: test";  // ignored: 700 and 900 bracket the maximum
  const auto ts = bench::find_transitions(rs);
  ASSERT_EQ(ts.size(), 2u);
  EXPECT_EQ(ts[0].kind, "critical");
  EXPECT_DOUBLE_EQ(ts[0].lo, 600);
  EXPECT_DOUBLE_EQ(ts[0].hi, 700);
  EXPECT_EQ(ts[1].kind, "maximum");
  EXPECT_DOUBLE_EQ(ts[1].lo, 700);
  EXPECT_DOUBLE_EQ(ts[1].hi, 900);
}

TEST(Sweep, VelocityLists) {
  EXPECT_EQ(bench::parse_velocity_list("500:1000:250"), (std::vector<double>{500, 750, 1000}));
  EXPECT_EQ(bench::parse_velocity_list("0.6 km/s,700"), (std::vector<double>{600, 700}));
  EXPECT_THROW(bench::parse_velocity_list("500:400:50"), std::invalid_argument);
  EXPECT_THROW(bench::parse_velocity_list("-5"), std::invalid_argument);
}

// Stale results: a changed deck must not reuse the records of the old one.
TEST(Sweep, RecordsOfAnotherDeckAreRunAgainAndKept) {
  const deck::Case old_deck = coarse_seed_case();
  const bench::SweepOptions opt = one_point_sweep("sweep_stale");
  const bench::MpiContext mpi;
  const bench::SweepOutcome first = bench::run_sweep(old_deck, opt, mpi);
  ASSERT_EQ(first.runs_executed, 1);

  deck::Case new_deck = deck::load_case(
      std::string(CS_SOURCE_DIR) + "/benchmarks/cases/al_on_al_seed.toml",
      {"simulation.resolution=8", "simulation.end_time=40 ns", "substrate.width=75 um",
       "substrate.depth=50 um", "output.frames=2", "impact.gap=0.5 um"});
  ASSERT_NE(new_deck.sha256, old_deck.sha256);
  const bench::SweepOutcome second = bench::run_sweep(new_deck, opt, mpi);
  EXPECT_EQ(second.runs_skipped, 0);
  EXPECT_EQ(second.runs_executed, 1);
  ASSERT_EQ(second.records.size(), 1u);
  EXPECT_EQ(second.records[0].provenance.deck_sha256, new_deck.sha256);
  // The old deck's complete run is moved aside, not lost.
  const fs::path aside =
      opt.out_dir / ("sph_v600_r8_coh-off.stale-" + old_deck.sha256.substr(0, 12));
  ASSERT_TRUE(fs::exists(aside / "summary.json"));
  EXPECT_EQ(io::read_result(aside / "summary.json").provenance.deck_sha256, old_deck.sha256);
  // And the new deck's run is reused from then on.
  EXPECT_EQ(bench::run_sweep(new_deck, opt, mpi).runs_skipped, 1);
  fs::remove_all(opt.out_dir);
}

// A complete record of csbench 0.27 or older has no validity verdict, which
// every table reads: the sweep runs the point again and keeps the old record
// aside. The record's verdict is written (validity), and the run is reused next.
TEST(Sweep, RecordsWithoutAVerdictAreRunAgainAndKept) {
  const deck::Case c = coarse_seed_case();
  const bench::SweepOptions opt = one_point_sweep("sweep_verdict");
  const bench::MpiContext mpi;
  ASSERT_EQ(bench::run_sweep(c, opt, mpi).runs_executed, 1);
  const fs::path run = opt.out_dir / "sph_v600_r8_coh-off";
  io::ResultRecord old = io::read_result(run / "summary.json");
  ASSERT_TRUE(old.validity.has_value());
  old.validity.reset();  // as 0.27 wrote it
  io::write_result(old, run / "summary.json");
  const bench::SweepOutcome again = bench::run_sweep(c, opt, mpi);
  EXPECT_EQ(again.runs_skipped, 0);
  EXPECT_EQ(again.runs_executed, 1);
  ASSERT_EQ(again.records.size(), 1u);
  EXPECT_TRUE(again.records[0].validity.has_value());
  const fs::path aside = opt.out_dir / ("sph_v600_r8_coh-off.stale-" + c.sha256.substr(0, 12));
  ASSERT_TRUE(fs::exists(aside / "summary.json"));
  EXPECT_FALSE(io::read_result(aside / "summary.json").validity.has_value());
  EXPECT_EQ(bench::run_sweep(c, opt, mpi).runs_skipped, 1);
  fs::remove_all(opt.out_dir);
}

// Early failures: a run refused before the solver starts still leaves a
// failed record where its directory is, and replacing a run leaves no staging.
TEST(Sweep, RefusedRunLeavesAFailedRecordAndReplacingLeavesNoStaging) {
  const deck::Case c = coarse_seed_case();
  io::RunRequest req;
  req.velocity = 600.0;
  req.resolution = 100000;  // refused by the memory bound before any allocation
  req.out_dir = cs::test::scratch_dir("refused_run");
  req.threads = 1;
  fs::remove_all(req.out_dir);
  const io::ResultRecord refused = bench::run_method("sph", c, req);
  EXPECT_EQ(refused.status.rfind("failed: resolution 100000: the run needs about", 0), 0u)
      << refused.status;
  ASSERT_TRUE(fs::exists(req.out_dir / "summary.json"));
  EXPECT_EQ(io::read_result(req.out_dir / "summary.json").status, refused.status);

  req.resolution = 8;
  ASSERT_TRUE(bench::run_method("sph", c, req).ok());
  ASSERT_TRUE(bench::run_method("sph", c, req).ok());  // over a complete run: exchanged
  EXPECT_TRUE(io::read_result(req.out_dir / "summary.json").ok());
  EXPECT_FALSE(fs::exists(req.out_dir.string() + ".partial"));
  fs::remove_all(req.out_dir);
}
