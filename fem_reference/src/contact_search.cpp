// The contact search: which face of the other body a surface node is behind
// (or in front of), and by how much. contact.cpp turns the answer into the
// penalty and cohesive forces.
//
// A node behind a face is pushed out along the face's normal by its depth g:
// the closest point of the face is the foot of the perpendicular, while the
// node projects inside the face (0 ≤ ξ ≤ 1). Behind a concave vertex of the
// master surface (a crater's floor seen from the particle, the jet's root
// seen from the substrate) there is a wedge that projects inside neither of
// the vertex's two faces. A node there felt no force: it sank unopposed and
// its spring came back deeper, with energy no work had paid for, when it
// left the wedge. With [fem.experimental] vertex_contact (the default) the closest point
// there is the vertex itself, and the node is pushed towards it by its
// distance d = |x − x_v| (g = −d). On the wedge's edges, the perpendiculars of
// the two faces at the vertex, d is the depth behind that face and the pushing
// direction is its normal, so the spring's energy ½ ε g² A stays continuous
// across them (Wriggers, Computational Contact Mechanics, 2nd ed. 2006,
// §4.1.1 and §9.1: the closest-point projection onto a polygonal surface). In
// axisymmetry the axis vertex of a surface has its mirror image as the other
// face. Measured (RZ, no cohesion): springs lost in the wedges and found
// again deeper put +0.02 % of E0 into the model at r = 12, 500 m/s without
// erosion (as Δt → 0; FemEnergy.ConservativePenaltyDoesNoNetWorkOverTheContact)
// and +0.4 to +0.7 % at r = 20, 500 and 700 m/s with heat conduction, most of
// the FEM's contact non-conservation there (results/README.md item 18). The
// geometry is cs/fem/contact_geometry.hpp (FemContactGeometry tests).
// Likewise a node beyond a face's end and in front of its line has the end
// vertex as that face's closest point: round a convex vertex of the master,
// a node nearer to the vertex than to a face it is behind is outside (that
// face is the far side of a thin part), as one nearer to a face in front is.
#include "solver_state.hpp"

#include "cs/fem/contact_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cs::fem {

// A node on more than two faces (where an erosion pinched a surface into two
// loops) keeps its first and its last; its wedge test may then pair faces of
// different loops, which only decides whether that one node is pushed.
void ExplicitSolver::Impl::index_vertices() {
  for (int b = 0; b < 2; ++b) {
    auto& by_node = contact.vertex_segments[b];
    by_node.assign(n_nodes, {-1, -1});
    for (std::size_t j = 0; j < contact.segments[b].size(); ++j)
      for (unsigned nd : contact.segments[b][j]) {
        auto& two = by_node[nd];
        (two[0] < 0 ? two[0] : two[1]) = static_cast<long>(j);
      }
  }
}

/// The vertex where segment j ends on the side ξ (< 0 or > 1) of the node
/// (px, py), which is behind j's line: a hit at that vertex (ξ = 0 or 1, gap
/// −d, normal towards the vertex, the penalty length blended round the
/// wedge) when the node is in the vertex's wedge (cs/fem/contact_geometry.hpp);
/// else none. In axisymmetry an axis vertex's other face is j's mirror image.
internal::SegmentHit ExplicitSolver::Impl::vertex_hit(int master, std::size_t j, double xi, double px,
                                                      double py) const {
  const auto& segs = contact.segments[master];
  const auto& h0s = contact.segment_h0[master];
  const auto& s = segs[j];
  const bool at_b = xi > 1.0;
  const unsigned vtx = at_b ? s[1] : s[0];
  const auto& two = contact.vertex_segments[master][vtx];
  const long k = two[0] == static_cast<long>(j) ? two[1] : two[0];
  const Face face{x[s[0]], x[s[1]]};
  Face other;
  double h_other = h0s[j];
  if (k >= 0) {
    const auto& o = segs[static_cast<std::size_t>(k)];
    if (orphan[o[0]] || orphan[o[1]]) return {};
    other = {x[o[0]], x[o[1]]};
    h_other = h0s[static_cast<std::size_t>(k)];
  } else if (axi && x[vtx][0] <= 1e-9 * h0s[j]) {
    other = mirror_across_axis(face.a, face.b);
  } else {
    return {};  // the surface's end
  }
  // `first` must be the face whose end at the vertex is its b.
  const VertexPush push = at_b ? concave_vertex_push({px, py}, face, true, other)
                               : concave_vertex_push({px, py}, other, true, face);
  if (!push.in_wedge) return {};
  const double w_face = at_b ? 1.0 - push.weight : push.weight;  // j's share of the blend
  const double inverse_length = w_face / h0s[j] + (1.0 - w_face) / h_other;
  return {static_cast<long>(j), push.gap, at_b ? 1.0 : 0.0, push.normal[0], push.normal[1],
          1.0 / inverse_length, true};
}

/// Among the master's segments the node (px, py) projects onto: the
/// penetrated one with the shallowest penetration (with vertex_contact, a
/// concave vertex whose wedge it is in counts as one, at depth d), else the
/// nearest one in front (for the cohesive bond). A node exactly on a
/// segment's line is not inside. A node nearer to a face it is (strictly) in
/// front of than to the one it is behind is outside: below a thin part of the
/// other body (a flattened rim, a jet) it is behind that part's far face too.
/// A node on a face's line (a block's corner) is not in front of it.
internal::SegmentHit ExplicitSolver::Impl::nearest_segment(int master, double px, double py) const {
  const auto& segs = contact.segments[master];
  const auto& h0s = contact.segment_h0[master];
  const bool vertices = problem.options.vertex_contact;
  internal::SegmentHit best, front;
  // The squared distance to the nearest end vertex of a face the node is in
  // front of and beyond (a convex vertex of the surface there).
  double front_vertex2 = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < segs.size(); ++j) {
    const auto& s = segs[j];
    if (orphan[s[0]] || orphan[s[1]]) continue;
    const double ax = x[s[0]][0], ay = x[s[0]][1], bx = x[s[1]][0], by = x[s[1]][1];
    const double h0 = h0s[j];
    const double reach =
        std::max(h0, problem.cohesion ? problem.cohesive_law.breaking_opening() : 0.0) * 1.5;
    if (px < std::min(ax, bx) - reach || px > std::max(ax, bx) + reach ||
        py < std::min(ay, by) - reach || py > std::max(ay, by) + reach)
      continue;
    const double tx = bx - ax, ty = by - ay, len2 = tx * tx + ty * ty;
    if (len2 <= 0.0) continue;
    const double xi = ((px - ax) * tx + (py - ay) * ty) / len2;
    if (xi < 0.0 || xi > 1.0) {
      // Beyond the face's end: only a node behind its line (the sign of
      // t × (p − a), no root needed) can be in a concave vertex's wedge.
      const double side = (px - ax) * ty - (py - ay) * tx;
      if (vertices && side < 0.0) {
        const internal::SegmentHit corner = vertex_hit(master, j, xi, px, py);
        if (corner.segment >= 0 && corner.gap >= -0.5 * h0 && (best.segment < 0 || corner.gap > best.gap))
          best = corner;
      } else if (vertices && side > 0.0) {
        // In front of the line beyond its end: the end vertex is the face's
        // closest point, at distance d; round a convex vertex it is the
        // surface's, and the node is outside by d.
        const double vx = xi > 1.0 ? px - bx : px - ax, vy = xi > 1.0 ? py - by : py - ay;
        const double d2 = vx * vx + vy * vy;
        if (d2 <= reach * reach) front_vertex2 = std::min(front_vertex2, d2);
      }
      continue;
    }
    const double len = std::sqrt(len2);
    const double nx = ty / len, ny = -tx / len;
    const double gap = (px - ax) * nx + (py - ay) * ny;
    if (gap < -0.5 * h0 || gap > reach) continue;
    if (gap < 0.0 && (best.segment < 0 || gap > best.gap))
      best = {static_cast<long>(j), gap, xi, nx, ny, h0};
    else if (gap >= 0.0 && (front.segment < 0 || gap < front.gap))
      front = {static_cast<long>(j), gap, xi, nx, ny, h0};
  }
  // Outside, in front of a face or round a convex vertex nearer than the
  // face it is behind: that face is the far side of a thin part (a jet, a
  // lip). Measured for the vertex: a particle node sliding off a substrate
  // face's end 6 nm in front of it met, with no face in front left, the far
  // face of the jet's lip 0.24 µm behind, and its spring appeared with 1 % of
  // E0 (FEM, RZ, r = 40, 500 m/s, t = 21.3 ns; results/README.md item 19).
  // Outside, the answer is the face in front, if any (for a bond's opening).
  const bool outside_of_face =
      front.segment >= 0 && front.gap > 1e-6 * h0s[front.segment] && front.gap < -best.gap;
  const double front_vertex = std::sqrt(front_vertex2);
  const bool outside_of_vertex =
      best.segment >= 0 && front_vertex > 1e-6 * h0s[best.segment] && front_vertex < -best.gap;
  if (best.segment < 0 || outside_of_face || outside_of_vertex) return front;
  return best;
}

}  // namespace cs::fem
