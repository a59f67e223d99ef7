// Result record: JSON round trip with every DESIGN.md field, atomic writing;
// time series written to CSV.
#include "cs/io/result_record.hpp"
#include "cs/io/sha256.hpp"
#include "cs/io/time_series.hpp"
#include "scratch_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace cs::io;

TEST(ResultRecord, JsonHasEveryDesignField) {
  ResultRecord r;
  const nlohmann::json j = to_json(r);
  for (const char* key :
       {"method", "case", "velocity_m_s", "resolution", "cohesion", "status", "cor", "bonded",
        "rebound_velocity_m_s", "flattening_ratio", "foot_radius_m", "final_length_m",
        "crater_depth_m", "penetration_depth_m",
        "max_temperature_K", "max_eqps", "contact_time_s", "energy", "n_points", "n_steps",
        "wall_s", "point_steps_per_s", "provenance"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"kinetic", "internal", "plastic", "thermal", "viscous", "contact",
                          "cohesive", "total_error_rel"})
    EXPECT_TRUE(j["energy"].contains(key)) << key;
  for (const char* key : {"git_commit", "build_type", "compiler", "threads", "ranks",
                          "deck_sha256", "started_utc"})
    EXPECT_TRUE(j["provenance"].contains(key)) << key;
}

TEST(ResultRecord, RoundTripThroughFile) {
  ResultRecord r;
  r.method = "sph";
  r.case_name = "al_on_al_seed";
  r.velocity_m_s = 780.0;
  r.resolution = 20;
  r.status = "failed: NaN in pressure at particle 12, step 40, t = 1.2e-9 s";
  r.cor = 0.123456789012345;
  r.energy.cohesive = 1.5e-7;
  r.n_steps = 1234567890123LL;
  r.provenance = current_provenance(sha256_hex("abc"));
  const auto dir = cs::test::scratch_dir("result_record");
  std::filesystem::remove_all(dir);
  write_result(r, dir / "summary.json");
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json.tmp"));
  const ResultRecord back = read_result(dir / "summary.json");
  EXPECT_EQ(back.status, r.status);
  EXPECT_FALSE(back.ok());
  EXPECT_DOUBLE_EQ(back.cor, r.cor);
  EXPECT_DOUBLE_EQ(back.energy.cohesive, 1.5e-7);
  EXPECT_EQ(back.n_steps, r.n_steps);
  EXPECT_EQ(back.provenance.deck_sha256, sha256_hex("abc"));
  EXPECT_EQ(back.provenance.started_utc.size(), 20u);  // 2026-12-13T12:00:00Z
  std::filesystem::remove_all(dir);
}

TEST(TimeSeries, ColumnsAndCsv) {
  TimeSeries ts({"t", "v"});
  ts.append({0.0, 780.0});
  ts.append({1e-9, 770.5});
  EXPECT_EQ(ts.rows(), 2u);
  EXPECT_DOUBLE_EQ(ts.column("v")[1], 770.5);
  EXPECT_THROW(ts.append({1.0}), std::invalid_argument);
  EXPECT_THROW(ts.column("x"), std::out_of_range);
  const auto file = cs::test::scratch_dir("series") / "series.csv";
  std::filesystem::create_directories(file.parent_path());
  ts.write_csv(file);
  std::ifstream in(file);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header, "t,v");
  EXPECT_EQ(row, "0,780");
  ts.write_hdf5(file.parent_path() / "series.h5");
  EXPECT_GT(std::filesystem::file_size(file.parent_path() / "series.h5"), 0u);
}

// A record read back is checked, not trusted: what names directories and
// table rows, and every count, must be what csbench writes.
TEST(ResultRecord, ReadingRefusesWhatCsbenchNeverWrites) {
  ResultRecord r;
  r.method = "sph";
  r.case_name = "seed";
  r.velocity_m_s = 600.0;
  r.resolution = 8;
  r.status = "ok";
  r.provenance = current_provenance(sha256_hex("deck"));
  const nlohmann::json good = to_json(r);
  EXPECT_EQ(result_from_json(good).resolution, 8);
  const std::pair<const char*, nlohmann::json> edits[] = {
      {"resolution", 8.9},   {"resolution", 1e10}, {"resolution", 3},
      {"method", "zzz"},     {"case", "a/b"},      {"case", "a|b"},
      {"velocity_m_s", 0.0}, {"n_steps", -1}};
  for (const auto& [key, value] : edits) {
    nlohmann::json bad = good;
    bad[key] = value;
    EXPECT_THROW(result_from_json(bad), std::exception) << key << " = " << value;
  }
  for (const char* sha : {"x/y", "ABC", ""}) {
    nlohmann::json bad = good;
    bad["provenance"]["deck_sha256"] = sha;
    if (*sha) EXPECT_THROW(result_from_json(bad), std::exception) << sha;
    else EXPECT_NO_THROW(result_from_json(bad));  // a record of no deck (tests) has none
  }
}
