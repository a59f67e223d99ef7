// The contact search's geometry (cs/fem/contact_geometry.hpp): where a point
// lies against a face, and the wedge behind a concave vertex, checked against
// hand-computed distances. Faces run a → b with the outward normal
// (t_y, −t_x)/|t|: right to left on a surface whose outside is up.
#include "cs/fem/contact_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace cs::fem;

// A bowl (the crater's floor as the particle sees it): (2, 1) → (0, 0) → (−2, 1).
const Face kBowlRight{{{2.0, 1.0}}, {{0.0, 0.0}}};
const Face kBowlLeft{{{0.0, 0.0}}, {{-2.0, 1.0}}};

TEST(FemContactGeometry, ProjectionGivesTheSignedDepthAlongTheOutwardNormal) {
  const FaceProjection p = project_on_face({{0.5, -1.0}}, {{1.0, 0.0}}, {{-1.0, 0.0}});  // outside is up
  EXPECT_DOUBLE_EQ(p.xi, 0.25);
  EXPECT_DOUBLE_EQ(p.gap, -1.0);
  EXPECT_DOUBLE_EQ(project_on_face({{0.0, 0.3}}, {{1.0, 0.0}}, {{-1.0, 0.0}}).gap, 0.3);
}

TEST(FemContactGeometry, APointBelowTheBowlsFloorIsPushedTowardsTheVertex) {
  // (0, −0.3) is behind both faces' lines (gap −0.6/√5 against each) and
  // beyond both ends at the vertex (ξ = 1.06 on the right face, −0.06 on the
  // left one): it projects onto neither face.
  const FaceProjection right = project_on_face({{0.0, -0.3}}, kBowlRight.a, kBowlRight.b);
  EXPECT_NEAR(right.xi, 1.06, 1e-12);
  EXPECT_NEAR(right.gap, -0.6 / std::sqrt(5.0), 1e-12);
  const VertexPush push = concave_vertex_push({{0.0, -0.3}}, kBowlRight, true, kBowlLeft);
  ASSERT_TRUE(push.in_wedge);
  EXPECT_NEAR(push.gap, -0.3, 1e-12);  // its distance to the vertex
  EXPECT_NEAR(push.normal[0], 0.0, 1e-12);
  EXPECT_NEAR(push.normal[1], 1.0, 1e-12);
  EXPECT_NEAR(push.weight, 0.5, 1e-12);  // on the bisector
}

TEST(FemContactGeometry, OnTheWedgesEdgeThePushIsTheFacesOwn) {
  // Just inside the wedge next to its edge at the right face (the
  // perpendicular to it at the vertex), depth 0.2: the push is that face's
  // depth and normal, so the spring ½ ε g² A does not jump there.
  const double s5 = std::sqrt(5.0);
  const double nx = -1.0 / s5, ny = 2.0 / s5;  // the right face's outward normal
  const double tx = -2.0 / s5, ty = -1.0 / s5;  // its direction, towards the left face
  const Point2 p{{-0.2 * nx + 1e-9 * tx, -0.2 * ny + 1e-9 * ty}};
  const VertexPush push = concave_vertex_push(p, kBowlRight, true, kBowlLeft);
  ASSERT_TRUE(push.in_wedge);
  EXPECT_NEAR(push.gap, -0.2, 1e-8);
  EXPECT_NEAR(push.normal[0], nx, 1e-7);
  EXPECT_NEAR(push.normal[1], ny, 1e-7);
  EXPECT_NEAR(push.weight, 0.0, 1e-7);
  // Just outside it, the point projects onto the right face, at the same depth.
  const Point2 q{{-0.2 * nx - 1e-9 * tx, -0.2 * ny - 1e-9 * ty}};
  EXPECT_FALSE(concave_vertex_push(q, kBowlRight, true, kBowlLeft).in_wedge);
  EXPECT_NEAR(project_on_face(q, kBowlRight.a, kBowlRight.b).gap, -0.2, 1e-8);
}

TEST(FemContactGeometry, AConvexVertexHasNoWedge) {
  // A dome, (2, −1) → (0, 0) → (−2, −1): a point under its top projects onto
  // a face (ξ = 0.94 on the right one), which pushes it.
  const Face right{{{2.0, -1.0}}, {{0.0, 0.0}}}, left{{{0.0, 0.0}}, {{-2.0, -1.0}}};
  EXPECT_FALSE(concave_vertex_push({{0.0, -0.3}}, right, true, left).in_wedge);
  EXPECT_NEAR(project_on_face({{0.0, -0.3}}, right.a, right.b).xi, 0.94, 1e-12);
  // In front of the bowl's vertex nothing pushes either.
  EXPECT_FALSE(concave_vertex_push({{0.0, 0.1}}, kBowlRight, true, kBowlLeft).in_wedge);
}

TEST(FemContactGeometry, AnAxisVertexMeetsItsMirrorImage) {
  // In RZ the right half of the bowl ends on the axis; its mirror image is
  // the left half, oriented as the surface runs.
  const Face mirror = mirror_across_axis(kBowlRight.a, kBowlRight.b);
  EXPECT_DOUBLE_EQ(mirror.a[0], kBowlLeft.a[0]);
  EXPECT_DOUBLE_EQ(mirror.a[1], kBowlLeft.a[1]);
  EXPECT_DOUBLE_EQ(mirror.b[0], kBowlLeft.b[0]);
  EXPECT_DOUBLE_EQ(mirror.b[1], kBowlLeft.b[1]);
  // A node just off the axis below the floor: pushed by its distance to the
  // axis vertex, sqrt(0.05² + 0.3²).
  const VertexPush push = concave_vertex_push({{0.05, -0.3}}, kBowlRight, true, mirror);
  ASSERT_TRUE(push.in_wedge);
  EXPECT_NEAR(push.gap, -std::hypot(0.05, 0.3), 1e-12);
}

}  // namespace
