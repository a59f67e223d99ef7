// The rezone's geometry (cs/fem/rezone.hpp): polygon volumes against the
// closed forms of a rectangle and of a ring (Pappus), the swept volumes that
// must add up exactly to a moved polygon's change of volume (the identity
// the conservative remap rests on), and the shape quality of known shapes.
#include "cs/fem/rezone.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace {

using cs::fem::Point2;

Point2 pt(double x, double y) { return Point2{{x, y}}; }
std::array<Point2, 4> quad(Point2 a, Point2 b, Point2 c, Point2 d) { return {{a, b, c, d}}; }

TEST(FemRezoneGeometry, PolygonVolumesOfARectangleAndARing) {
  const Point2 box[4] = {pt(1.0, 0.0), pt(2.0, 0.0), pt(2.0, 3.0), pt(1.0, 3.0)};
  EXPECT_DOUBLE_EQ(cs::fem::polygon_volume(box, 4, false), 3.0);
  // Revolved round x = 0: a ring of radii 1 and 2, height 3: π (4 − 1) 3.
  EXPECT_NEAR(cs::fem::polygon_volume(box, 4, true), 9.0 * M_PI, 1e-13);
  const Point2 clockwise[4] = {box[3], box[2], box[1], box[0]};
  EXPECT_DOUBLE_EQ(cs::fem::polygon_volume(clockwise, 4, false), -3.0);
}

TEST(FemRezoneGeometry, AFaceMovingDownGivesTheRegionAboveItsSweep) {
  // The face (0,0) → (1,0) has the region above it on its left.
  EXPECT_DOUBLE_EQ(cs::fem::swept_volume(pt(0, 0), pt(1, 0), pt(0, -0.25), pt(1, -0.25), false), 0.25);
  EXPECT_DOUBLE_EQ(cs::fem::swept_volume(pt(0, 0), pt(1, 0), pt(0, 0.25), pt(1, 0.25), false), -0.25);
  // Sliding along itself sweeps nothing.
  EXPECT_DOUBLE_EQ(cs::fem::swept_volume(pt(0, 0), pt(1, 0), pt(0.3, 0), pt(1.3, 0), false), 0.0);
}

TEST(FemRezoneGeometry, SweptVolumesAddUpToTheChangeOfAMovedPolygon) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> move(-0.15, 0.15);
  for (bool axi : {false, true}) {
    for (int trial = 0; trial < 20; ++trial) {
      // A counter-clockwise pentagon off the axis, each vertex moved at random.
      std::vector<Point2> p = {pt(1.0, 0.0), pt(2.0, 0.2), pt(2.3, 1.1), pt(1.5, 1.8), pt(0.9, 0.9)};
      std::vector<Point2> q = p;
      for (auto& v : q) v[0] += move(rng), v[1] += move(rng);
      double swept = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const std::size_t j = (i + 1) % p.size();
        swept += cs::fem::swept_volume(p[i], p[j], q[i], q[j], axi);
      }
      const double change = cs::fem::polygon_volume(q.data(), 5, axi) - cs::fem::polygon_volume(p.data(), 5, axi);
      EXPECT_NEAR(swept, change, 1e-14 * cs::fem::polygon_volume(p.data(), 5, axi)) << "axi " << axi;
    }
  }
}

TEST(FemRezoneGeometry, ShapeQualityOfKnownShapes) {
  // Lexicographic vertex order: (−,−), (+,−), (−,+), (+,+).
  EXPECT_DOUBLE_EQ(cs::fem::shape_quality(quad(pt(0, 0), pt(1, 0), pt(0, 1), pt(1, 1))), 1.0);
  EXPECT_DOUBLE_EQ(cs::fem::shape_quality(quad(pt(0, 0), pt(0, 1), pt(1, 0), pt(1, 1))), 1.0);  // clockwise
  EXPECT_NEAR(cs::fem::shape_quality(quad(pt(0, 0), pt(1, 0), pt(0, 0.05), pt(1, 0.05))), 0.05, 1e-15);
  const double c = std::cos(M_PI / 3), s = std::sin(M_PI / 3);  // a rhombus of 60°
  EXPECT_NEAR(cs::fem::shape_quality(quad(pt(0, 0), pt(1, 0), pt(c, s), pt(1 + c, s))), s, 1e-15);
  // A folded corner (vertex 3 pulled inside past the diagonal 1–2).
  EXPECT_LT(cs::fem::shape_quality(quad(pt(0, 0), pt(1, 0), pt(0, 1), pt(0.3, 0.3))), 0.0);
}

}  // namespace
