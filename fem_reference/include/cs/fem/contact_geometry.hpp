// The geometry of the contact search (fem_reference/src/contact_search.cpp):
// where a point lies against a face of the other body's surface, and the
// wedge behind a concave vertex, where it projects onto neither of the
// vertex's faces and its closest point on the surface is the vertex
// (Wriggers, Computational Contact Mechanics, 2nd ed. 2006, §4.1.1 and §9.1).
// A face runs a → b with its outward normal (t_y, −t_x)/|t|, t = b − a: the
// contact surfaces are oriented so (cs/fem/erosion.hpp, outward_edge).
// Deal.II-free, so that the unit tests check it directly.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "cs/fem/point2.hpp"

namespace cs::fem {

/// Where p lies against the face a → b: ξ along it (0 at a, 1 at b) and the
/// signed distance from its line along the outward normal, negative behind.
struct FaceProjection {
  double xi = 0.0;
  double gap = 0.0;
};

inline FaceProjection project_on_face(const Point2& p, const Point2& a, const Point2& b) {
  const double tx = b[0] - a[0], ty = b[1] - a[1], len2 = tx * tx + ty * ty;
  if (!(len2 > 0.0)) return {0.5, 0.0};
  return {((p[0] - a[0]) * tx + (p[1] - a[1]) * ty) / len2,
          ((p[0] - a[0]) * ty - (p[1] - a[1]) * tx) / std::sqrt(len2)};
}

/// A face a → b with a vertex on the axis of an axisymmetric body (r = 0),
/// mirrored across it to (−b_r, b_z) → (−a_r, a_z): the surface's face on
/// the far side of the axis, oriented as the surface runs, so its outward
/// normal is the mirror image of the face's.
struct Face {
  Point2 a, b;
};

inline Face mirror_across_axis(const Point2& a, const Point2& b) {
  return {{{-b[0], b[1]}}, {{-a[0], a[1]}}};
}

/// The push towards a concave vertex: p is in its wedge when it is behind
/// both faces' lines and beyond both faces' ends at the vertex; then the gap
/// is −|p − v| and the normal points from p to the vertex. `weight` is how
/// far round the wedge p lies, from the first face's normal side (0) to the
/// second's (1): on the wedge's edge at a face, the perpendicular to it at
/// the vertex, the push is that face's own (depth and normal), so a penalty
/// blended by it is continuous across the edges.
struct VertexPush {
  bool in_wedge = false;
  double gap = 0.0;
  Point2 normal{{0.0, 0.0}};
  double weight = 0.0;
};

/// p against the vertex shared by `first` (whose end at the vertex is its b
/// when `vertex_is_b_of_first`, else its a) and `second` (the other end).
inline VertexPush concave_vertex_push(const Point2& p, const Face& first, bool vertex_is_b_of_first,
                                      const Face& second) {
  const Point2& v = vertex_is_b_of_first ? first.b : first.a;
  const FaceProjection p1 = project_on_face(p, first.a, first.b);
  const FaceProjection p2 = project_on_face(p, second.a, second.b);
  const bool beyond1 = vertex_is_b_of_first ? p1.xi > 1.0 : p1.xi < 0.0;
  const bool beyond2 = vertex_is_b_of_first ? p2.xi < 0.0 : p2.xi > 1.0;
  if (!(p1.gap < 0.0 && p2.gap < 0.0 && beyond1 && beyond2)) return {};
  const double dx = v[0] - p[0], dy = v[1] - p[1], d = std::hypot(dx, dy);
  if (!(d > 0.0)) return {};
  // The wedge's edges point into the body along −n1 and −n2; p's direction
  // from the vertex is (−dx, −dy)/d. The weight is its angle from −n1 over
  // the wedge's opening.
  const auto inward = [](const Face& f) {
    const double tx = f.b[0] - f.a[0], ty = f.b[1] - f.a[1], l = std::hypot(tx, ty);
    return Point2{{-ty / l, tx / l}};
  };
  const Point2 e1 = inward(first), e2 = inward(second), u{{-dx / d, -dy / d}};
  const double opening = std::atan2(std::abs(e1[0] * e2[1] - e1[1] * e2[0]), e1[0] * e2[0] + e1[1] * e2[1]);
  const double from1 = std::atan2(std::abs(e1[0] * u[1] - e1[1] * u[0]), e1[0] * u[0] + e1[1] * u[1]);
  const double weight = opening > 0.0 ? std::min(1.0, from1 / opening) : 0.0;
  return {true, -d, {{dx / d, dy / d}}, weight};
}

}  // namespace cs::fem
