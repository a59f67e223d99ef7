// The seed case at a cold-spray speed (700 m/s, plane strain, 12 elements
// across the particle, no cohesion) with the default element erosion: the run
// completes the impact to separation, the energy balance (eroded energy as a
// sink) closes, erosion takes only the jet, and the particle rebounds, as
// the seed (Fig. 3, no cohesive zone: COR > 0 at every velocity) and the SPH
// solver report. Also checks the run directory's outputs: series.csv with
// the column names shared with SPH, and frames.h5 with the nodes as points
// in the SPH layout (benchmarks/analysis/compare_plots.py, particle_points()).
//
// Measured when written (r = 12, 700 m/s): COR 0.024, contact 81 ns, energy
// error 0.25 %, 8 particle elements eroded (7.0 % of its mass, 15 % of E0),
// ~7 s. Without erosion the same run stops at t ≈ 7–30 ns with "element
// distortion".
#include "cs/deck/case_deck.hpp"
#include "cs/fem/run.hpp"
#include "scratch_dir.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace cs;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

TEST(FemErosionImpact, SeedCaseAt700CompletesAndRebounds) {
  deck::Case c = deck::load_case(CS_SOURCE_DIR "/benchmarks/cases/al_on_al_seed.toml");
  c.output.frames = 3;
  io::RunRequest req;
  req.velocity = 700.0;
  req.resolution = 12;
  req.cohesion = false;
  req.progress = false;
  req.threads = 1;
  req.out_dir = cs::test::scratch_dir("fem_erosion_impact_test");
  std::filesystem::remove_all(req.out_dir);
  const io::ResultRecord r = fem::run(c, req);
  std::printf("erosion 700 m/s: %s; COR %.4f, bonded %d, contact %.1f ns, flattening %.3f, "
              "crater %.2f um, max T %.0f K, max eqps %.2f, energy error %.3g, %.1f s\n",
              r.status.c_str(), r.cor, r.bonded, r.contact_time_s * 1e9, r.flattening_ratio,
              r.crater_depth_m * 1e6, r.max_temperature_K, r.max_eqps, r.energy.total_error_rel,
              r.wall_s);
  ASSERT_EQ(r.status, "ok");
  EXPECT_LT(r.energy.total_error_rel, 0.02);  // eroded energy booked as a sink
  EXPECT_FALSE(r.bonded);                     // separated without cohesion
  EXPECT_GT(r.cor, 0.005);
  EXPECT_LT(r.cor, 0.1);
  EXPECT_GT(r.flattening_ratio, 1.3);
  EXPECT_GT(r.crater_depth_m, 0.2 * 25e-6);

  // series.csv: the shared column names, and the eroded mass of the particle.
  std::ifstream csv(req.out_dir / "series.csv");
  std::string header, line, last;
  std::getline(csv, header);
  while (std::getline(csv, line))
    if (!line.empty()) last = line;
  const std::vector<std::string> cols = split(header);
  const std::vector<std::string> shared = {"time", "particle_com_vx", "particle_com_vy",
                                           "particle_kinetic", "kinetic", "internal", "plastic",
                                           "thermal", "viscous", "contact", "cohesive"};
  ASSERT_GE(cols.size(), shared.size());
  for (std::size_t k = 0; k < shared.size(); ++k) EXPECT_EQ(cols[k], shared[k]);
  const std::vector<std::string> vals = split(last);
  ASSERT_EQ(vals.size(), cols.size());
  double eroded_particle = -1.0, eroded_energy = -1.0, error = -1.0;
  bool has_pairs = false;
  for (std::size_t k = 0; k < cols.size(); ++k) {
    if (cols[k] == "eroded_particle_mass") eroded_particle = std::stod(vals[k]);
    if (cols[k] == "eroded") eroded_energy = std::stod(vals[k]);
    if (cols[k] == "total_error_rel") error = std::stod(vals[k]);
    has_pairs = has_pairs || cols[k] == "contact_pairs";
  }
  EXPECT_TRUE(has_pairs);
  EXPECT_NEAR(error, r.energy.total_error_rel, 1e-6);
  const double m_particle = 2700.0 * M_PI * 12.5e-6 * 12.5e-6;  // ρ0 π R² per metre
  std::printf("eroded: %.2f %% of the particle's mass, %.3g J/m\n",
              100.0 * eroded_particle / m_particle, eroded_energy);
  EXPECT_GT(eroded_particle, 0.0);                 // the jet does erode at this speed ...
  EXPECT_LT(eroded_particle, 0.10 * m_particle);   // ... but no more than a tenth of the particle
  EXPECT_GT(eroded_energy, 0.0);

  // frames.h5: frame_00000 … with attribute time, position n × 3 and body.
  const std::string file = (req.out_dir / "frames.h5").string();
  ASSERT_TRUE(std::filesystem::exists(file));
  // Read without HDF5's advisory file lock (flock), which a loaded CI box's
  // /tmp may refuse for a file just closed by the writer.
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_file_locking(fapl, false, true);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, fapl);
  H5Pclose(fapl);
  ASSERT_GE(f, 0);
  const hid_t g = H5Gopen2(f, "frame_00000", H5P_DEFAULT);
  ASSERT_GE(g, 0);
  double t0 = -1.0;
  const hid_t a = H5Aopen(g, "time", H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_DOUBLE, &t0);
  H5Aclose(a);
  EXPECT_DOUBLE_EQ(t0, 0.0);
  hsize_t dims[2] = {0, 0}, bdims[2] = {0, 0};
  const hid_t pos = H5Dopen2(g, "position", H5P_DEFAULT);
  const hid_t ps = H5Dget_space(pos);
  EXPECT_EQ(H5Sget_simple_extent_dims(ps, dims, nullptr), 2);
  EXPECT_EQ(dims[1], 3u);
  H5Sclose(ps);
  H5Dclose(pos);
  const hid_t body = H5Dopen2(g, "body", H5P_DEFAULT);
  const hid_t bs = H5Dget_space(body);
  H5Sget_simple_extent_dims(bs, bdims, nullptr);
  EXPECT_EQ(bdims[0], dims[0]);
  std::vector<float> b(bdims[0]);
  H5Dread(body, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, b.data());
  std::size_t n_particle = 0;
  for (float x : b) n_particle += x == 0.0f ? 1 : 0;
  EXPECT_GT(n_particle, 50u);  // the particle's nodes (body 0)
  EXPECT_LT(n_particle, bdims[0]);
  H5Sclose(bs);
  H5Dclose(body);
  for (const char* field : {"velocity", "eqps", "temperature", "damage", "pressure"})
    EXPECT_GT(H5Lexists(g, field, H5P_DEFAULT), 0) << field;
  H5Gclose(g);
  // 0 and 75 ns are due, but the rebound settles before 75 ns: the second
  // frame is the final state (cs/impact/frame_schedule.hpp).
  EXPECT_GT(H5Lexists(f, "frame_00001", H5P_DEFAULT), 0);
  H5Fclose(f);
}

}  // namespace
