// The record's validity verdict (cs/impact/run_validity.hpp) on hand-built
// point sets whose answers are known exactly: a particle block resting on a
// substrate block (SPH-like cells of half size a, and FEM-like nodes with
// a = 0), then points pushed into the substrate and top points removed as
// erosion removes them.
//
// Checked to fail under deliberate mutations: the tangle depth measured from
// the point's centre instead of its material (d instead of d − a); the
// surface through the top points' centres instead of their tops; lost top
// points counted over the whole surface instead of under the splat; a point
// under an eroded gap judged against the bridge; no flat continuation to the
// axis in axisymmetry; COR² E0 with COR instead of COR².
#include "cs/impact/run_validity.hpp"

#include "cs/io/result_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using cs::deck::Geometry;
using namespace cs::impact;

// nx × ny cells of size a from (x_left, y_bottom); the points at the cell
// centres with half size a/2 (SPH), or at the cell corners with half size 0
// (nodes = true: a mesh's nodes, (nx + 1) × (ny + 1) of them).
void add_block(MaterialPoints& p, int body, double x_left, double y_bottom, int nx, int ny, double a,
               bool nodes = false) {
  const int mx = nodes ? nx + 1 : nx, my = nodes ? ny + 1 : ny;
  const double shift = nodes ? 0.0 : 0.5;
  for (int j = 0; j < my; ++j)
    for (int i = 0; i < mx; ++i) {
      const double x = x_left + (i + shift) * a, y = y_bottom + (j + shift) * a;
      p.x.push_back(x), p.y.push_back(y), p.x0.push_back(x), p.y0.push_back(y);
      p.half_size.push_back(nodes ? 0.0 : 0.5 * a), p.body.push_back(body);
      p.temperature.push_back(300.0), p.eqps.push_back(0.0);
    }
}

void remove_point(MaterialPoints& p, std::size_t i) {
  for (auto* v : {&p.x, &p.y, &p.x0, &p.y0, &p.half_size, &p.temperature, &p.eqps}) v->erase(v->begin() + i);
  p.body.erase(p.body.begin() + i);
}

constexpr double a = 1e-6, D = 10e-6;  // spacing 1 µm: 10 per diameter

ValidityInputs inputs(Geometry g, double foot_radius = 5e-6) {
  return {0, 1, D, a, g, 2.0, 0.1, 1e-3, foot_radius};
}

TEST(RunValidity, EnergiesAgainstTheRebound) {
  MaterialPoints p;
  add_block(p, 1, -20e-6, -10e-6, 40, 10, a);
  add_block(p, 0, -5e-6, 0.0, 10, 10, a);
  const auto top = top_initial_positions(p, 1, D);
  cs::io::Validity v = assess_validity(p, inputs(Geometry::plane_strain), top);
  EXPECT_DOUBLE_EQ(v.initial_energy, 2.0);
  EXPECT_DOUBLE_EQ(v.rebound_energy, 0.02);            // COR² E0 = 0.01 × 2
  EXPECT_DOUBLE_EQ(v.energy_error_over_rebound, 0.1);  // 1e-3 / 0.01
  ValidityInputs bonded = inputs(Geometry::plane_strain);
  bonded.cor = 0.0;
  v = assess_validity(p, bonded, top);
  EXPECT_EQ(v.rebound_energy, 0.0);
  EXPECT_TRUE(std::isinf(v.energy_error_over_rebound));  // no rebound to compare with
}

TEST(RunValidity, ResolvedBodiesAreNeitherTangledNorLost) {
  MaterialPoints p;
  add_block(p, 1, -20e-6, -10e-6, 40, 10, a);
  add_block(p, 0, -5e-6, 0.0, 10, 10, a);
  const auto top = top_initial_positions(p, 1, D);
  EXPECT_EQ(top.size(), 40u);
  const cs::io::Validity v = assess_validity(p, inputs(Geometry::plane_strain), top);
  EXPECT_EQ(v.interpenetration_m, 0.0);
  EXPECT_FALSE(v.tangled());
  EXPECT_EQ(v.lost_top_points, 0);
  EXPECT_FALSE(v.crater_lost());
  EXPECT_DOUBLE_EQ(v.tangle_depth_m, 0.5e-6);
}

// SPH-like cells: a particle cell whose centre lies d under the surface
// (the tops of the substrate's top cells, y = 0) has its material d − a/2
// inside; tangled beyond half a spacing, d > a.
TEST(RunValidity, CellsDeeperThanHalfASpacingAreTangled) {
  MaterialPoints p;
  add_block(p, 1, -20e-6, -10e-6, 40, 10, a);
  add_block(p, 0, -5e-6, 0.0, 10, 10, a);
  const auto top = top_initial_positions(p, 1, D);
  const std::size_t last = p.size() - 1, before = p.size() - 2;
  p.y[before] = -0.8e-6;  // 0.3 µm of material inside: not yet
  cs::io::Validity v = assess_validity(p, inputs(Geometry::plane_strain), top);
  EXPECT_NEAR(v.interpenetration_m, 0.3e-6, 1e-15);
  EXPECT_FALSE(v.tangled());
  p.y[last] = -1.2e-6;  // 0.7 µm inside
  v = assess_validity(p, inputs(Geometry::plane_strain), top);
  EXPECT_NEAR(v.interpenetration_m, 0.7e-6, 1e-15);
  EXPECT_EQ(v.tangled_points, 1);
  EXPECT_TRUE(v.tangled());
}

// FEM-like nodes (a = 0): tangled beyond half an element under the surface,
// which follows the substrate's top nodes as they move.
TEST(RunValidity, NodesDeeperThanHalfAnElementAreTangled) {
  MaterialPoints p;
  add_block(p, 1, -20e-6, -10e-6, 40, 10, a, true);
  add_block(p, 0, -5e-6, 0.25e-6, 10, 10, a, true);
  const auto top = top_initial_positions(p, 1, D);
  EXPECT_EQ(top.size(), 41u);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.body[i] == 1 && std::abs(p.y0[i]) < 1e-12) p.y[i] -= 2e-6;  // the surface pressed down 2 µm
  const std::size_t node = p.size() - 6;                  // a top node of the particle, x = 0
  ASSERT_NEAR(p.x[node], 0.0, 1e-12);
  p.y[node] = -2.4e-6;  // 0.4 µm under the pressed surface
  cs::io::Validity v = assess_validity(p, inputs(Geometry::plane_strain), top);
  EXPECT_NEAR(v.interpenetration_m, 0.4e-6, 1e-15);
  EXPECT_FALSE(v.tangled());
  p.y[node] = -2.6e-6;
  v = assess_validity(p, inputs(Geometry::plane_strain), top);
  EXPECT_NEAR(v.interpenetration_m, 0.6e-6, 1e-15);
  EXPECT_TRUE(v.tangled());
}

// Erosion takes the top nodes at x0 = −1, 0, 1 µm (under the splat) and one
// at 15 µm (beyond it): three lost, the crater lost. A particle node in the
// gap is nearest the bridge across it and is not judged; one under the
// intact surface is.
TEST(RunValidity, ErodedTopPointsUnderTheSplatLoseTheCrater) {
  MaterialPoints p;
  add_block(p, 1, -20e-6, -10e-6, 40, 10, a, true);
  add_block(p, 0, -5e-6, 0.25e-6, 10, 10, a, true);
  const auto top = top_initial_positions(p, 1, D);
  for (double gone : {15e-6, 1e-6, 0.0, -1e-6})
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.body[i] == 1 && std::abs(p.y0[i]) < 1e-12 && std::abs(p.x0[i] - gone) < 1e-12) {
        remove_point(p, i);
        break;
      }
  const std::size_t in_gap = p.size() - 6;  // x = 0
  p.y[in_gap] = -0.9e-6;                    // in the pit erosion left
  cs::io::Validity v = assess_validity(p, inputs(Geometry::plane_strain), top);
  EXPECT_EQ(v.lost_top_points, 3);
  EXPECT_TRUE(v.crater_lost());
  EXPECT_FALSE(v.tangled());
  const std::size_t beside = in_gap - 4;  // x = −4 µm: under an intact surface
  p.y[beside] = -0.9e-6;
  v = assess_validity(p, inputs(Geometry::plane_strain), top);
  EXPECT_NEAR(v.interpenetration_m, 0.9e-6, 1e-15);
  EXPECT_TRUE(v.tangled());
  EXPECT_EQ(v.tangled_points, 1);
  // A narrower splat (foot radius 0.5 µm) holds only the point at x0 = 0.
  EXPECT_EQ(assess_validity(p, inputs(Geometry::plane_strain, 0.5e-6), top).lost_top_points, 1);
}

// In axisymmetry the surface runs flat from the first top cell (x = a/2) to
// the axis: a particle cell at x = 0.2 µm under it is judged.
TEST(RunValidity, AxisymmetricSurfaceReachesTheAxis) {
  MaterialPoints p;
  add_block(p, 1, 0.0, -10e-6, 20, 10, a);
  add_block(p, 0, 0.0, 0.0, 5, 10, a);
  const auto top = top_initial_positions(p, 1, D);
  const std::size_t axis_cell = p.size() - 5;  // the particle's top row, x = a/2
  p.x[axis_cell] = 0.2e-6;
  p.y[axis_cell] = -1.5e-6;
  const cs::io::Validity v = assess_validity(p, inputs(Geometry::axisymmetric), top);
  EXPECT_NEAR(v.interpenetration_m, 1.0e-6, 1e-15);
  EXPECT_TRUE(v.tangled());
}

TEST(RunValidity, RecordRoundTripKeepsTheVerdict) {
  cs::io::ResultRecord r;
  r.method = "sph";
  r.case_name = "c";
  r.velocity_m_s = 500.0;
  r.resolution = 20;
  cs::io::Validity v;
  v.initial_energy = 0.2, v.rebound_energy = 0.0;
  v.energy_error_over_rebound = std::numeric_limits<double>::infinity();
  v.tangled_points = 3;
  r.validity = v;
  const nlohmann::json j = cs::io::to_json(r);
  EXPECT_TRUE(j.at("validity").at("energy_error_over_rebound").is_null());
  const cs::io::ResultRecord back = cs::io::result_from_json(j);
  ASSERT_TRUE(back.validity.has_value());
  EXPECT_TRUE(std::isinf(back.validity->energy_error_over_rebound));
  EXPECT_EQ(back.validity->tangled_points, 3);
  nlohmann::json bad = j;
  bad["validity"]["tangled"] = false;  // three deep points and "not tangled"
  EXPECT_THROW(cs::io::result_from_json(bad), std::runtime_error);
  bad.erase("validity");  // a record of 0.27 or older: read, without a verdict
  EXPECT_FALSE(cs::io::result_from_json(bad).validity.has_value());
}

}  // namespace
