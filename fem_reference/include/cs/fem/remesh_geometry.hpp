// The geometry of the FEM's global remesh (src/remesh.cpp): the moments of
// polygons, the overlap of an element with a convex one, the inverse of the
// Q1 map, a bin grid that finds the elements near a point, and each body's
// boundary as closed loops. deal.II- and gmsh-free, so that the tests check
// it directly.
#pragma once

#include "cs/fem/point2.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace cs::fem {

/// ∫ dV, ∫ x dV and ∫ y dV over a simple polygon, signed (positive when it
/// runs counter-clockwise). Plane: dV = dA. Axisymmetric (x = r): dV = 2π r dA.
/// Green's theorem on each edge (c = x_i y_{i+1} − x_{i+1} y_i):
///   ∫ dA = Σ c/2, ∫ x dA = Σ (x_i + x_{i+1}) c/6,
///   ∫ x² dA = Σ (x_i² + x_i x_{i+1} + x_{i+1}²) c/12,
///   ∫ x y dA = Σ (x_i y_{i+1} + 2 x_i y_i + 2 x_{i+1} y_{i+1} + x_{i+1} y_i) c/24.
struct PolygonMoments {
  double volume = 0.0;
  double mx = 0.0, my = 0.0;  ///< ∫ x dV, ∫ y dV
};
PolygonMoments polygon_moments(const Point2* p, std::size_t n, bool axisymmetric);

/// The part of polygon `subject` (any simple polygon, counter-clockwise)
/// inside the convex counter-clockwise polygon `clip`: Sutherland–Hodgman
/// (1974). For a non-convex subject the result may carry degenerate
/// edges along the clip's boundary; they enclose no area, so its moments
/// are right.
std::vector<Point2> clip_to_convex(const std::vector<Point2>& subject, const std::vector<Point2>& clip);

/// The natural coordinates (ξ, η) of the point x in the Q1 element with
/// vertices v (deal.II lexicographic order), by Newton's method from the
/// centre. False when it does not converge (a folded element).
bool q1_inverse_map(const std::array<Point2, 4>& v, const Point2& x, double& xi, double& eta);

/// The Q1 shape functions at (ξ, η), lexicographic order.
std::array<double, 4> q1_shape(double xi, double eta);

/// Elements binned by their bounding boxes on a uniform grid: the elements
/// whose box holds a point, or meets a box.
class ElementBins {
public:
  /// `boxes[e]` = {xmin, ymin, xmax, ymax}; `cell` the grid's spacing.
  ElementBins(const std::vector<std::array<double, 4>>& boxes, double cell);
  /// Candidates whose box meets {xmin, ymin, xmax, ymax}, each once, ascending.
  void query(const std::array<double, 4>& box, std::vector<std::size_t>& out) const;

private:
  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  long nx_ = 1, ny_ = 1;
  std::vector<std::array<double, 4>> boxes_;
  std::vector<std::vector<std::size_t>> bins_;
  mutable std::vector<char> seen_;
};

/// The boundary of a set of Q1 elements (the edges that one element of the
/// set holds) as closed loops of node indices, each oriented with the set
/// on its left (counter-clockwise round an outer boundary), starting at
/// its smallest node index. Elements are counter-clockwise (positive det J).
/// Throws std::runtime_error where two loops touch at a node.
std::vector<std::vector<unsigned>> boundary_loops(const std::vector<std::array<unsigned, 4>>& conn,
                                                  const std::vector<std::size_t>& elements);

/// The first pair of non-adjacent edges of a closed polygon that cross, as
/// {i, j} (edge i runs from point i to i + 1), or {−1, −1} when it is simple.
std::array<long, 2> first_crossing(const std::vector<Point2>& loop);

/// The local thickness of the region inside a closed counter-clockwise
/// polygon at each of its vertices: from the middle of each edge, the
/// distance along the inward normal to the first other edge it meets (the
/// other side of a jet, or the far side of a body); a vertex takes the
/// smaller of its two edges'. Infinite where the ray meets nothing.
std::vector<double> boundary_thickness(const std::vector<Point2>& loop);

}  // namespace cs::fem
