// Both methods on one deck through the one outcome layer (cs/impact/):
//
//  1. Each record's metrics are the same function (impact::measure_impact)
//     applied to the run's last frame read back from frames.h5, bitwise, and
//     its COR is the last series row's normal velocity over the impact speed.
//  2. The committed physics numbers of results/main/comparison.csv (the main
//     job, seed case, r = 12) are pinned per metric at 800 m/s without
//     cohesion. Tolerances: the seed-case jet is chaotic, so a build for
//     another CPU (CS_NATIVE_ARCH: other vector widths, FMA) moves every
//     metric by round-off carried through the run. Measured
//     (scripts/outcome_sensitivity.sh, results/outcome_sensitivity.md): a
//     portable build (CS_NATIVE_ARCH=OFF) moves the SPH metrics by at most
//     8e-15 relative; the impact speed changed in its 12th digit moves them by
//     at most 1.5e-11 (FEM contact time), linearly (the 10th digit: 1.5e-9),
//     so no discrete event (an erosion, a contact pair, the stopping step)
//     flips at r = 12. The tolerance, 1e-10, is seven times the second.
//  3. Mixed-mode bonds (cs/mat/cohesive_law.hpp) do the work they book: the
//     seed case bonded by an exponential law with shear (β = 1, σc = 30 MPa,
//     SPH tributary bond areas) closes its energy budget as the seed's
//     bonds do.
#include "cs/fem/run.hpp"
#include "cs/impact/impact_metrics.hpp"
#include "cs/impact/material_point_frames.hpp"
#include "cs/io/point_frames.hpp"
#include "cs/sph/run.hpp"
#include "scratch_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace cs;

deck::Case seed_case() {
  return deck::load_case(std::filesystem::path(CS_SOURCE_DIR) / "benchmarks/cases/al_on_al_seed.toml");
}

io::ResultRecord run(const std::string& method, const deck::Case& c, double v, int r,
                     const std::filesystem::path& out, bool cohesion = false) {
  io::RunRequest q;
  q.velocity = v;
  q.resolution = r;
  q.cohesion = cohesion;
  q.progress = false;
  q.threads = 1;
  q.out_dir = out;
  std::filesystem::remove_all(out);
  return method == "sph" ? sph::run(c, q) : fem::run(c, q);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

/// The last row of series.csv as column → value.
std::map<std::string, double> last_series_row(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  const auto cols = split(header), vals = split(last);
  std::map<std::string, double> row;
  for (std::size_t k = 0; k < cols.size() && k < vals.size(); ++k) row[cols[k]] = std::stod(vals[k]);
  return row;
}

class OutcomeOfBothMethods : public ::testing::TestWithParam<std::string> {};

TEST_P(OutcomeOfBothMethods, RecordIsTheOutcomeLayerAppliedToTheLastFrame) {
  const std::string method = GetParam();
  deck::Case c = seed_case();
  c.output.frames = 2;
  const auto out = cs::test::scratch_dir("outcome_frames_" + method);
  const io::ResultRecord r = run(method, c, 800.0, 8, out);
  ASSERT_EQ(r.status, "ok") << method;
  const auto frames = out / "frames.h5";
  const std::size_t n = io::count_point_frames(frames);
  ASSERT_GE(n, 2u);
  const impact::MaterialPoints p = impact::material_points_of(io::read_point_frame(frames, n - 1));
  const impact::ImpactMetrics m = impact::measure_impact(p, 0, 1, c.particle.diameter, c.geometry);
  EXPECT_EQ(r.flattening_ratio, m.flattening_ratio) << method;
  EXPECT_EQ(r.crater_depth_m, m.crater_depth) << method;
  EXPECT_EQ(r.penetration_depth_m, m.penetration_depth) << method;
  EXPECT_EQ(r.max_temperature_K, m.max_temperature) << method;
  EXPECT_EQ(r.max_eqps, m.max_eqps) << method;
  EXPECT_GT(m.splat_points, 0u);

  // The COR is read from the particle's centre-of-mass velocity at the end,
  // the series' last row (CSV keeps 10 significant digits).
  const auto row = last_series_row(out / "series.csv");
  ASSERT_FALSE(r.bonded);
  EXPECT_NEAR(r.cor, row.at("particle_com_vy") / r.velocity_m_s, 1e-9 * std::abs(r.cor) + 1e-15);
  EXPECT_EQ(row.at("contact_pairs"), 0.0);  // separated at the end
  std::filesystem::remove_all(out);
}

/// One row of results/main/comparison.csv.
std::map<std::string, std::string> committed_row(const std::string& method, int velocity) {
  std::ifstream in(std::filesystem::path(CS_SOURCE_DIR) / "results/main/comparison.csv");
  std::string header, line;
  std::getline(in, header);
  const auto cols = split(header);
  while (std::getline(in, line)) {
    const auto vals = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < cols.size() && k < vals.size(); ++k) row[cols[k]] = vals[k];
    if (row["method"] == method && row["velocity [m/s]"] == std::to_string(velocity) &&
        row["cohesion"] == "off")
      return row;
  }
  return {};
}

/// Relative tolerance of the pinned metrics (see the file comment).
constexpr double kPinnedTolerance = 1e-10;

TEST_P(OutcomeOfBothMethods, CommittedMainJobNumbersAt800) {
  const std::string method = GetParam();
  const auto row = committed_row(method, 800);
  ASSERT_FALSE(row.empty()) << "no " << method << " row at 800 m/s in results/main/comparison.csv";
  const deck::Case c = seed_case();
  const io::ResultRecord r = run(method, c, 800.0, std::stoi(row.at("resolution")), {});
  ASSERT_EQ(r.status, row.at("status"));
  EXPECT_EQ(r.bonded ? "yes" : "no", row.at("bonded"));
  const std::map<std::string, double> now = {
      {"COR", r.cor},
      {"flattening ratio", r.flattening_ratio},
      {"crater depth [um]", r.crater_depth_m * 1e6},
      {"max T [K]", r.max_temperature_K},
      {"max eqps", r.max_eqps},
      {"contact time [ns]", r.contact_time_s * 1e9}};
  for (const auto& [column, value] : now) {
    // The CSV keeps 12 significant digits: the committed value stands for an
    // interval of half its last digit, widened by the tolerance.
    const std::string& text = row.at(column);
    const auto dot = text.find('.');
    const int decimals = dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
    const double committed = std::stod(text);
    const double half_digit = text.find('e') != std::string::npos
                                  ? 5e-12 * std::abs(committed)  // %.12g in exponent form
                                  : 0.5 * std::pow(10.0, -decimals);
    EXPECT_NEAR(value, committed, half_digit * (1.0 + 1e-9) + kPinnedTolerance * std::abs(committed))
        << method << " " << column;
  }
}

// Measured at 700 m/s, r = 12: both bond (COR 0), energy error 0.17 % (SPH)
// and 0.47 % (FEM) against 0.17 % and 0.39 % with the seed's bonds (results/
// main); the bound is the suite's 1 % budget (FemEnergy, SphSeedImpact).
TEST_P(OutcomeOfBothMethods, MixedModeBondsCloseTheEnergyBudget) {
  const std::string method = GetParam();
  const deck::Case c = deck::load_case(
      std::filesystem::path(CS_SOURCE_DIR) / "benchmarks/cases/al_on_al_seed.toml",
      {"cohesion.law=exponential", "cohesion.shear_weight=1", "cohesion.traction=30 MPa",
       "sph.bond_area=tributary"});
  const auto out = cs::test::scratch_dir("mixed_mode_" + method);
  const io::ResultRecord r = run(method, c, 700.0, 12, out, true);
  ASSERT_EQ(r.status, "ok") << method;
  EXPECT_TRUE(r.bonded) << method;
  EXPECT_LT(r.energy.total_error_rel, 0.01) << method;
  EXPECT_GT(r.energy.cohesive, 0.0) << method;
  const auto last = last_series_row(out / "series.csv");
  EXPECT_GT(last.at("intact_bonds"), 0.0) << method;
  EXPECT_GT(last.at("bonded_area"), 0.0) << method;
  std::filesystem::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Methods, OutcomeOfBothMethods, ::testing::Values("sph", "fem"));

}  // namespace
