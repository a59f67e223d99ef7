// The impact-outcome layer (common/include/cs/impact/): monitor, end rule,
// outcome decision, the metrics on hand-built point sets whose answers are
// known exactly, and the material points' round trip through frames.h5.
//
// Checked to fail under deliberate mutations of the layer: flattening without
// the points' half size; crater depth over every substrate point instead of
// the undeformed top; the splat without the cluster (ejected points widen
// it); contact time counting bonds as contact; a COR read without
// separation; max T over the particle only; settling while falling back;
// an approaching particle at the end reported as bonded.
#include "cs/impact/end_rule.hpp"
#include "cs/impact/frame_schedule.hpp"
#include "cs/impact/impact_metrics.hpp"
#include "cs/impact/impact_outcome.hpp"
#include "cs/impact/impact_series.hpp"
#include "cs/impact/material_point_frames.hpp"
#include "scratch_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace {

using cs::deck::Geometry;
using namespace cs::impact;

ContactState touching() { return {3, 0, 0, 0.0}; }
ContactState bonded() { return {0, 5, 0, 5e-6}; }
ContactState free_of_contact() { return {}; }

TEST(ImpactMonitor, ContactTimeSpansTheStepsInCompressionOnly) {
  ImpactMonitor m;
  m.observe(1e-9, free_of_contact());
  EXPECT_FALSE(m.contacted());
  m.observe(2e-9, touching());
  m.observe(5e-9, touching());
  m.observe(6e-9, bonded());  // held by bonds, no longer pressed
  EXPECT_TRUE(m.attached());
  EXPECT_FALSE(m.separated());
  m.observe(9e-9, free_of_contact());
  EXPECT_TRUE(m.separated());
  EXPECT_DOUBLE_EQ(m.contact_time(), 3e-9);       // 2 → 5 ns
  EXPECT_DOUBLE_EQ(m.separated_for(12e-9), 3e-9); // found separated at 9 ns
}

TEST(EndRule, SettlesOnlyWhenSeparatedAndMovingAway) {
  const EndRule rule{100e-9, 200e-9, 10e-9};
  ImpactMonitor m;
  m.observe(10e-9, touching());
  m.observe(20e-9, free_of_contact());
  EXPECT_TRUE(rule.go_on(29e-9, m, 5.0));
  EXPECT_FALSE(rule.go_on(30e-9, m, 5.0));   // 10 ns after separation, moving away
  EXPECT_TRUE(rule.go_on(30e-9, m, -5.0));   // separated but falling back: not settled
  EXPECT_FALSE(rule.go_on(100e-9, m, -5.0)); // end time
}

TEST(EndRule, ExtendsPastEndTimeOnlyWhileUnresolved) {
  const EndRule rule{100e-9, 200e-9, 10e-9};
  ImpactMonitor m;
  m.observe(50e-9, touching());
  EXPECT_TRUE(rule.go_on(150e-9, m, 2.0));    // attached, moving away
  EXPECT_FALSE(rule.go_on(150e-9, m, -2.0));  // attached, moving in: bonded
  EXPECT_FALSE(rule.go_on(200e-9, m, 2.0));   // max_end_time
  const EndRule no_settle{100e-9, 100e-9, 0.0};
  m.observe(60e-9, free_of_contact());
  EXPECT_TRUE(no_settle.go_on(99e-9, m, 5.0));
}

TEST(ImpactOutcome, ReboundBondedNeverTouchedUnresolved) {
  ImpactMonitor never;
  EXPECT_NE(decide_outcome(never, -700.0, 700.0, 1e-7).status.find("never touched"), std::string::npos);

  ImpactMonitor rebound;
  rebound.observe(1e-9, touching());
  rebound.observe(2e-9, free_of_contact());
  const Outcome r = decide_outcome(rebound, 21.0, 700.0, 1e-7);
  EXPECT_EQ(r.status, "ok");
  EXPECT_FALSE(r.bonded);
  EXPECT_DOUBLE_EQ(r.cor, 0.03);

  ImpactMonitor stays;
  stays.observe(1e-9, touching());
  const Outcome b = decide_outcome(stays, -1.0, 700.0, 1e-7);  // vibrating on the substrate
  EXPECT_EQ(b.status, "ok");
  EXPECT_TRUE(b.bonded);
  EXPECT_EQ(b.cor, 0.0);

  // Still attached at max_end_time but moving away: not separated, so bonded
  // (DESIGN rule), whatever the velocity.
  const Outcome held = decide_outcome(stays, 3.0, 700.0, 1e-7);
  EXPECT_TRUE(held.bonded);
  EXPECT_EQ(held.cor, 0.0);

  // Still ploughing in at 580 m/s: the run was too short, not a bond.
  const Outcome u = decide_outcome(stays, -580.0, 700.0, 1e-7);
  EXPECT_FALSE(u.bonded);
  EXPECT_NE(u.status.find("unresolved"), std::string::npos) << u.status;

  // Bouncing on its bonds: it moved away while attached and is pulled back
  // at 2 % of V: it stays. Once it separates, the pull-back is forgotten.
  ImpactMonitor bouncing;
  bouncing.observe(1e-9, touching());
  bouncing.note_motion(-600.0);
  EXPECT_FALSE(bouncing.pulled_back());
  bouncing.observe(2e-9, bonded());
  bouncing.note_motion(15.0);
  bouncing.observe(3e-9, bonded());
  bouncing.note_motion(-14.0);
  EXPECT_TRUE(bouncing.pulled_back());
  const Outcome p = decide_outcome(bouncing, -14.0, 700.0, 1e-7);
  EXPECT_EQ(p.status, "ok");
  EXPECT_TRUE(p.bonded);
  bouncing.observe(4e-9, free_of_contact());
  bouncing.observe(5e-9, touching());  // fell back: a second impact under way
  EXPECT_FALSE(bouncing.pulled_back());
  EXPECT_NE(decide_outcome(bouncing, -14.0, 700.0, 1e-7).status.find("unresolved"), std::string::npos);
}

// A square lattice of n × n cells of size a, the cell centres as points of one body.
void add_block(MaterialPoints& p, int body, double x_left, double y_bottom, int nx, int ny, double a) {
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = x_left + (i + 0.5) * a, y = y_bottom + (j + 0.5) * a;
      p.x.push_back(x), p.y.push_back(y), p.x0.push_back(x), p.y0.push_back(y);
      p.half_size.push_back(0.5 * a), p.body.push_back(body);
      p.temperature.push_back(300.0), p.eqps.push_back(0.0);
    }
}

TEST(ImpactMetrics, FlatteningCraterAndPenetrationOfABlock) {
  const double a = 1e-6, D = 10e-6;
  MaterialPoints p;
  p.link_length = 1.5 * a;
  add_block(p, 1, -20e-6, -10e-6, 40, 10, a);  // substrate, top at y = 0
  add_block(p, 0, -5e-6, 0.0, 10, 10, a);      // particle: 10 cells = D wide
  const ImpactMetrics m0 = measure_impact(p, 0, 1, D, Geometry::plane_strain);
  EXPECT_NEAR(m0.flattening_ratio, 1.0, 1e-12);
  EXPECT_NEAR(m0.crater_depth, 0.0, 1e-18);
  EXPECT_NEAR(m0.penetration_depth, 0.0, 1e-18);

  // Press the top substrate row at x < 0 down by 2 µm and the particle with it,
  // and move a particle point far out (an ejected particle).
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.x[i] < 0.0) p.y[i] -= 2e-6;
    if (p.body[i] == 0) p.temperature[i] = 500.0, p.eqps[i] = 0.4;
  }
  p.x.back() += 30e-6;
  p.temperature.back() = 900.0;
  p.temperature[3] = 950.0;  // a substrate point: max T is over both bodies
  p.eqps[3] = 0.7;
  const ImpactMetrics m = measure_impact(p, 0, 1, D, Geometry::plane_strain);
  EXPECT_NEAR(m.crater_depth, 2e-6, 1e-18);
  EXPECT_NEAR(m.penetration_depth, 2e-6, 1e-18);
  EXPECT_EQ(m.detached_points, 1u);
  EXPECT_EQ(m.splat_points, 99u);
  EXPECT_NEAR(m.flattening_ratio, 1.0, 1e-12);  // the ejected point does not widen the splat
  EXPECT_DOUBLE_EQ(m.max_temperature, 950.0);   // max T is over every point
  EXPECT_DOUBLE_EQ(m.max_eqps, 0.7);
}

TEST(ImpactMetrics, AxisymmetricFlatteningIsTwiceTheRadius) {
  const double a = 1e-6, D = 10e-6;
  MaterialPoints p;
  p.link_length = 1.5 * a;
  add_block(p, 0, 0.0, 0.0, 7, 10, a);  // r from 0 to 7 µm
  add_block(p, 1, 0.0, -5e-6, 20, 5, a);
  const ImpactMetrics m = measure_impact(p, 0, 1, D, Geometry::axisymmetric);
  EXPECT_NEAR(m.flattening_ratio, 1.4, 1e-12);
  EXPECT_NEAR(m.foot_radius, 7e-6, 1e-18);
  EXPECT_NEAR(m.final_length, 10e-6, 1e-18);
}

// A rod (Taylor bar) 4 cells wide and 12 high whose lowest row has spread to
// 8 cells: final length 12 a, foot radius 4 a (RZ: the rod on the axis) or
// half of the 8-cell width (plane strain, centred).
TEST(ImpactMetrics, RodFinalLengthAndFootRadius) {
  const double a = 1e-3;
  MaterialPoints p;
  p.link_length = 1.5 * a;
  add_block(p, 0, 0.0, 1.0 * a, 2, 11, a);  // the shank, r ∈ [0, 2a]
  add_block(p, 0, 0.0, 0.0, 4, 1, a);       // the foot, r ∈ [0, 4a]
  add_block(p, 1, 0.0, -3.0 * a, 10, 3, a);
  const ImpactMetrics rz = measure_impact(p, 0, 1, 4.0 * a, Geometry::axisymmetric);
  EXPECT_NEAR(rz.final_length, 12.0 * a, 1e-15);
  EXPECT_NEAR(rz.foot_radius, 4.0 * a, 1e-15);
  for (std::size_t i = 0; i < p.size(); ++i) p.x[i] -= 2.0 * a;  // foot from −2a to 2a
  const ImpactMetrics ps = measure_impact(p, 0, 1, 4.0 * a, Geometry::plane_strain);
  EXPECT_NEAR(ps.final_length, 12.0 * a, 1e-15);
  EXPECT_NEAR(ps.foot_radius, 2.0 * a, 1e-15);
  EXPECT_NEAR(ps.flattening_ratio, 1.0, 1e-12);
}

TEST(ImpactSeries, IntervalGivesAboutAThousandSamples) {
  EXPECT_EQ(series_interval(0, 150e-9, 1.5e-12), 100);
  EXPECT_EQ(series_interval(7, 150e-9, 1.5e-12), 7);
  EXPECT_EQ(series_interval(0, 1e-9, 1e-9), 1);
}

TEST(FrameSchedule, EvenlyOverTheRunAndTheFinalStateOnce) {
  FrameSchedule f(3, 100e-9);
  EXPECT_TRUE(f.due(0.0));
  EXPECT_FALSE(f.due(49e-9));
  EXPECT_TRUE(f.due(50e-9));
  EXPECT_TRUE(f.due(100e-9));
  EXPECT_FALSE(f.due(101e-9));
  EXPECT_TRUE(f.final_due(120e-9, false));  // went on past end_time
  FrameSchedule none(0, 100e-9);
  EXPECT_FALSE(none.due(0.0));
  EXPECT_FALSE(none.final_due(100e-9, true));
}

TEST(MaterialPointFrames, RoundTripThroughFramesH5) {
  MaterialPoints p;
  p.link_length = 2.6e-6;
  add_block(p, 0, -2e-6, 0.0, 4, 3, 1e-6);
  p.temperature[5] = 612.345678901234;
  p.y[7] -= 1.23456789e-7;
  const auto dir = cs::test::scratch_dir("material_point_frames");
  std::filesystem::create_directories(dir);
  {
    cs::io::PointFrameWriter w(dir, "frames.h5", "");
    const FrameContent c = frame_content(p);
    w.write(0.0, c.position, c.fields, c.attributes);
    w.write(1e-9, c.position, c.fields, c.attributes);
  }
  EXPECT_EQ(cs::io::count_point_frames(dir / "frames.h5"), 2u);
  const MaterialPoints q = material_points_of(cs::io::read_point_frame(dir / "frames.h5", 1));
  EXPECT_EQ(q.x, p.x);
  EXPECT_EQ(q.y, p.y);
  EXPECT_EQ(q.y0, p.y0);
  EXPECT_EQ(q.temperature, p.temperature);  // double precision: bitwise
  EXPECT_EQ(q.body, p.body);
  EXPECT_EQ(q.link_length, p.link_length);
  std::filesystem::remove_all(dir);
}

}  // namespace
