// The substrate's absorbing layer (cs/impact/absorbing_layer.hpp), the one
// profile both methods damp with: k(d) = s (c_L / w) (d / w)², d the depth
// into a layer of width w along the base and sides.
#include "cs/deck/case_deck.hpp"
#include "cs/impact/absorbing_layer.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using cs::impact::AbsorbingLayer;

TEST(AbsorbingLayer, QuadraticRampFromTheInnerEdgeToThePeakAtTheBoundary) {
  const AbsorbingLayer layer{50e-6, 1.5};
  const double c_L = 6503.0, peak = 1.5 * c_L / 50e-6;  // 1.95e8 1/s
  EXPECT_DOUBLE_EQ(layer.rate(0.0, c_L), peak);          // at the boundary
  EXPECT_DOUBLE_EQ(layer.rate(25e-6, c_L), 0.25 * peak); // half way in: (1/2)²
  EXPECT_DOUBLE_EQ(layer.rate(40e-6, c_L), peak * 0.2 * 0.2);
  EXPECT_EQ(layer.rate(50e-6, c_L), 0.0);                // the inner edge
  EXPECT_EQ(layer.rate(80e-6, c_L), 0.0);                // outside the layer
  EXPECT_EQ(AbsorbingLayer{}.rate(0.0, c_L), 0.0);       // off
  EXPECT_FALSE(AbsorbingLayer{}.enabled());
}

TEST(AbsorbingLayer, BaseAndSidesAreBoundariesTheAxisIsNot) {
  // Substrate x ∈ [−87.5, 87.5] µm above y = −175 µm; RZ: x ∈ [0, 87.5] µm.
  const double L = -87.5e-6, R = 87.5e-6, B = -175e-6;
  EXPECT_NEAR(AbsorbingLayer::to_boundary(0.0, -170e-6, L, R, B, false), 5e-6, 1e-15);   // base
  EXPECT_NEAR(AbsorbingLayer::to_boundary(-80e-6, -10e-6, L, R, B, false), 7.5e-6, 1e-15); // left side
  EXPECT_NEAR(AbsorbingLayer::to_boundary(80e-6, -10e-6, L, R, B, false), 7.5e-6, 1e-15);  // right side
  EXPECT_NEAR(AbsorbingLayer::to_boundary(1e-6, -10e-6, 0.0, R, B, true), 86.5e-6, 1e-15); // RZ: not the axis
}

TEST(AbsorbingLayer, DeckDefaultIsTwoDiametersInBothMethods) {
  const auto c = cs::deck::load_case(CS_SOURCE_DIR "/benchmarks/cases/al_on_al_seed.toml");
  EXPECT_DOUBLE_EQ(c.substrate.absorbing.width, 2.0 * c.particle.diameter);
  EXPECT_DOUBLE_EQ(c.substrate.absorbing.strength, 1.0);
}

}  // namespace
