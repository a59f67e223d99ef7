// The transfer of one body's state from its old mesh to a new one (the
// FEM's global remesh, src/remesh.cpp). deal.II-free, so that the tests
// check it on meshes of their own.
//
// Quadrature fields (stress, εp, T, D, e_int, …) and the mass: a
// conservative, second-order remap by overlaps (Dukowicz & Kodis, SIAM J.
// Sci. Stat. Comput. 8 (1987) 305; Margolin & Shashkov, J. Comput. Phys.
// 184 (2003) 266). In each old element a field is the linear function
// φ(x) = φ̄ + g·(x − x_c): φ̄ its mass-weighted mean over the element's Gauss
// points, x_c its centroid, g the least-squares gradient through its Gauss
// points' values. A new element gets the mass ρ̄ V and the integral ∫ ρ̄ φ dV
// of each old element over their overlap (the old element clipped by the
// new, convex one); its Gauss points then take its mean plus the overlap-
// weighted gradient, limited (Barth & Jespersen 1989) to the range of the
// old fields it overlaps. Σ m φ is kept exactly over the overlaps, and a
// linear field is carried exactly. Where the new boundary cuts the old one
// (its chords), the mass outside both is rescaled per body so that the
// body's mass is kept to round-off; the factor is reported.
//
// Nodal fields (velocity, reference position): the old Q1 field at the new
// node, exact for a linear field; a node outside the old mesh (on a chord)
// takes the nearest old element's field at its nearest point.
#pragma once

#include "cs/fem/point2.hpp"
#include "cs/fem/remesh_geometry.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace cs::fem {

/// A Q1 mesh: nodes and cells (deal.II lexicographic order, positive det J).
struct RemapMesh {
  std::vector<Point2> x;
  std::vector<std::array<unsigned, 4>> cells;
};

/// The fields of a mesh: n_point per Gauss point, n_node per node, and the
/// cells' masses (the Gauss points' masses are ρ̄ dV_q, ρ̄ = mass / V).
struct RemapFields {
  int n_point = 0, n_node = 0;
  std::vector<double> point;      ///< [(4 cell + q) n_point + k]
  std::vector<double> node;       ///< [node n_node + k]
  std::vector<double> cell_mass;  ///< [cell]
  /// The Gauss points' masses [4 cell + q], the weights of a cell's mean
  /// (the solver's, which its ledger sums); empty: ρ̄ dV_q.
  std::vector<double> point_mass;
  std::vector<char> nonnegative;  ///< per point field: kept ≥ 0 (εp, D, T)
};

struct RemapReport {
  double mass_before = 0.0;
  double mass_overlapped = 0.0;  ///< Σ over the overlaps, before the rescaling
  std::size_t nodes_outside = 0; ///< new nodes outside the old mesh
  double max_outside = 0.0;      ///< their largest distance from it [m]
  std::size_t limited_points = 0;///< new Gauss points whose gradient the limiter cut
};

/// Finds the old cell that holds a point, with its natural coordinates.
class PointLocator {
public:
  PointLocator(const RemapMesh& mesh, double typical_size);
  /// The cell holding p (the smallest index of those that do) and the
  /// weights of its four nodes that give a field there: its Q1 shape
  /// functions, or in a folded cell, where the Q1 map has no inverse, the
  /// linear ones of the triangle (half of it) that holds p. Outside every
  /// cell: the nearest point of the nearest cell's boundary, `outside` set
  /// to the distance. Both are exact for a linear field. False when no cell
  /// lies within a few sizes.
  bool locate(const Point2& p, std::size_t& cell, std::array<double, 4>& weights, double& outside) const;
  /// The cells whose bounding boxes meet {xmin, ymin, xmax, ymax}, ascending.
  void cells_meeting(const std::array<double, 4>& box, std::vector<std::size_t>& out) const;

private:
  const RemapMesh& mesh_;
  double size_;
  ElementBins bins_;
  mutable std::vector<std::size_t> candidates_;
};

/// Transfers `from_fields` on `from` to `to`; see above.
RemapFields remap_fields(const RemapMesh& from, const RemapFields& from_fields, const RemapMesh& to,
                         bool axisymmetric, RemapReport* report = nullptr);

/// The Gauss points of a cell: positions and dV_q (× 2πr in axisymmetry).
struct CellPoints {
  std::array<Point2, 4> x;
  std::array<double, 4> dV;
};
CellPoints cell_points(const RemapMesh& m, std::size_t cell, bool axisymmetric);

}  // namespace cs::fem
