// The geometry of the FEM's rezone ([fem.experimental] rezone, src/rezone.cpp): the
// volumes of polygons and of the regions a moving face sweeps, and the shape
// quality of a Q1 element. deal.II-free, so that the tests
// check it directly.
//
// Why a rezone: at the interface the particle's and the substrate's elements
// crush into sheets thinner than the penalty's depth (results/README.md
// item 20), and a finer mesh crushes them more. The rezone moves the
// interior nodes of such elements towards the mean of their neighbours and
// carries the state across by the volumes the moving faces sweep (a
// first-order donor-cell remap, Benson 1992, Comput. Methods Appl. Mech.
// Engrg. 99, §4.3), so that mass, momentum and Σ m e_int are conserved.
#pragma once

#include "cs/fem/point2.hpp"

#include <array>

namespace cs::fem {

/// ∫ dV over a simple polygon of n vertices, signed (positive for a
/// counter-clockwise polygon): its area, or in axisymmetry (x = r) the
/// volume 2π ∫ r dA it sweeps round the axis (Pappus); polygon_moments'
/// volume (cs/fem/remesh_geometry.hpp).
double polygon_volume(const Point2* p, int n, bool axisymmetric);

/// The signed volume the face a → b sweeps as it moves to a1 → b1: what the
/// region on the face's left (counter-clockwise side) gains. Over the edges
/// of a counter-clockwise polygon these add up exactly to the change of its
/// volume, for any motion of its vertices.
double swept_volume(const Point2& a, const Point2& b, const Point2& a1, const Point2& b1,
                    bool axisymmetric);

/// The shape quality of a Q1 element with vertices x (deal.II lexicographic
/// order): the smallest corner's cross product of its two edges over the
/// longest edge squared, with the element's orientation.
/// 1 for a square, about the aspect ratio for a thin rectangle (a 0.05 × 1
/// sheet: 0.05), sin θ for a rhombus of angle θ, ≤ 0 once a corner folds.
double shape_quality(const std::array<Point2, 4>& x);

/// Its area over its longest edge: the element's thickness across its long
/// side (h for an h × h square, t for a sheet of thickness t).
double element_thickness(const std::array<Point2, 4>& x);

/// What the rezones of a run did (ExplicitSolver::rezone_summary()).
struct RezoneSummary {
  long long passes = 0;       ///< rezones that moved at least one node
  long long node_moves = 0;   ///< node moves, summed over the passes
  double max_move = 0.0;      ///< the largest move of a node in one pass [m]
  /// What the remap changed, cumulative [J(/m)]: the kinetic energy (either
  /// sign: the central momentum flux is not monotone in energy) and
  /// Σ m_q e_int (conserved: round-off only). Neither is booked in the
  /// energy ledger: the kinetic change shows in the budget's error.
  double kinetic_change = 0.0;
  double internal_change = 0.0;
  /// The change of the elastic shear energy Σ m s:s/(4 G ρ) of the remapped
  /// points (mixing stresses lowers it, ≤ 0): elastic energy the remap turned
  /// into heat, inside Σ m e_int. Cumulative [J(/m)].
  double shear_elastic_change = 0.0;
};

}  // namespace cs::fem
