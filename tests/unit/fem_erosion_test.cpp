// The erosion criterion and ledger of the FEM reference (cs/fem/erosion.hpp):
// which measure erodes an element and what the ledger books.
#include "cs/fem/erosion.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

namespace {

using namespace cs::fem;

TEST(FemErosion, CriterionNamesTheCause) {
  ErosionCriterion c;  // J ratio 0.05, Δt ratio 0.05, no strain limit, no damage
  EXPECT_EQ(erosion_cause(c, 1.0, 1.0, 10.0, 5.0), ErosionCause::none);  // a square, however strained
  EXPECT_EQ(erosion_cause(c, 0.06, 0.06, 0.0, 0.0), ErosionCause::none);
  EXPECT_EQ(erosion_cause(c, 0.04, 1.0, 0.0, 0.0), ErosionCause::distortion);
  EXPECT_EQ(erosion_cause(c, 1.0, 0.04, 0.0, 0.0), ErosionCause::time_step);
  EXPECT_EQ(erosion_cause(c, 0.0, 0.0, 0.0, 0.0), ErosionCause::distortion);  // folded first
  // Damage as an indicator (the seed's setting) never erodes; with degradation it does.
  EXPECT_EQ(erosion_cause(c, 1.0, 1.0, 0.0, 1.0), ErosionCause::none);
  c.damage = true;
  EXPECT_EQ(erosion_cause(c, 1.0, 1.0, 0.0, 1.0), ErosionCause::damage);
  EXPECT_EQ(erosion_cause(c, 1.0, 1.0, 0.0, 0.99), ErosionCause::none);
  c.max_eqps = 3.0;
  EXPECT_EQ(erosion_cause(c, 1.0, 1.0, 3.5, 0.0), ErosionCause::strain);
  EXPECT_EQ(erosion_cause(c, 1.0, 1.0, 2.5, 0.0), ErosionCause::none);
}

TEST(FemErosion, LedgerBooksMassAndEnergyPerBody) {
  ErosionLedger l;
  l.book(ErosionCause::distortion, 0, 1.0, 0.5, 2.0, 1.5);
  l.book(ErosionCause::time_step, 1, 3.0, 0.25, 1.0, 0.5);
  EXPECT_EQ(l.elements, 2u);
  EXPECT_DOUBLE_EQ(l.mass, 4.0);
  EXPECT_DOUBLE_EQ(l.body_mass[0], 1.0);
  EXPECT_DOUBLE_EQ(l.body_mass[1], 3.0);
  EXPECT_DOUBLE_EQ(l.energy(), 3.75);
  EXPECT_DOUBLE_EQ(l.dissipated, 2.0);
  const std::array<double, 2> masses{{10.0, 300.0}};
  const std::string s = l.summary(masses, 37.5);
  EXPECT_NE(s.find("2 elements (distortion 1, time step 1)"), std::string::npos) << s;
  EXPECT_NE(s.find("10 % of the particle's mass"), std::string::npos) << s;
  EXPECT_NE(s.find("1 % of the substrate's"), std::string::npos) << s;
  EXPECT_NE(s.find("10 % of E0"), std::string::npos) << s;
}

using Quad = std::array<std::array<double, 2>, 4>;

// Crossing-number test: is (px, py) inside the polygon?
bool inside(const Quad& poly, double px, double py) {
  bool in = false;
  for (int i = 0, j = 3; i < 4; j = i++) {
    const auto &a = poly[i], &b = poly[j];
    if ((a[1] > py) != (b[1] > py) && px < (b[0] - a[0]) * (py - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
  }
  return in;
}

// A face that erosion exposes points out of its element even where the
// element is re-entrant. The element is the substrate's jet-root sliver of
// the FEM run (RZ, r = 40, 500 m/s, no cohesion) at 45 ns, positions in µm:
// the rebuilt surface had taken the normal of its face 3–2 from the centroid,
// which lies outside that face, and the penalty pulled the particle back in.
TEST(FemErosion, ExposedFacePointsOutOfAReentrantElement) {
  using P = std::array<double, 2>;
  const Quad x0{{P{{0, 0}}, P{{1, 0}}, P{{0, 1}}, P{{1, 1}}}};  // lexicographic
  const Quad x{{P{{10.766, -1.294}}, P{{11.389, -1.199}}, P{{12.588, -0.219}}, P{{13.138, 0.170}}}};
  const Quad cycle{{x[0], x[1], x[3], x[2]}};  // 0 → 1 → 3 → 2
  const std::array<int, 2> ab = outward_edge(x0, 2);
  ASSERT_EQ(ab[0], 3);
  ASSERT_EQ(ab[1], 2);
  const auto &a = x[ab[0]], &b = x[ab[1]];
  const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
  const double nx = (b[1] - a[1]) / len, ny = -(b[0] - a[0]) / len;
  const double mx = 0.5 * (a[0] + b[0]), my = 0.5 * (a[1] + b[1]), eps = 0.01;
  EXPECT_FALSE(inside(cycle, mx + eps * nx, my + eps * ny));  // out along n
  EXPECT_TRUE(inside(cycle, mx - eps * nx, my - eps * ny));   // into the element against n
  // The centroid lies on the outer side of this face: the old rule's failure.
  double cx = 0.0, cy = 0.0;
  for (const auto& p : x) cx += 0.25 * p[0], cy += 0.25 * p[1];
  EXPECT_GT((cx - a[0]) * nx + (cy - a[1]) * ny, 0.0);
  // A clockwise-numbered element gets every face the other way round.
  const Quad mirrored{{P{{0, 0}}, P{{-1, 0}}, P{{0, 1}}, P{{-1, 1}}}};
  for (int k = 0; k < 4; ++k) {
    const std::array<int, 2> ccw = outward_edge(x0, k), cw = outward_edge(mirrored, k);
    EXPECT_EQ(cw[0], ccw[1]);
    EXPECT_EQ(cw[1], ccw[0]);
  }
}

}  // namespace
