// The bilinear quadrilateral (FE_Q(1)) on the flat arrays: shape functions at
// the 2×2 Gauss points, the geometry of one element at one configuration,
// the characteristic length of the stable step and the element's edges.
// Private to src/ (the element kernel, the time-step control, erosion and
// contact share it).
#pragma once

#include "cs/fem/point2.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace cs::fem::internal {

constexpr double two_pi = 2.0 * M_PI;
constexpr double g_pt = 0.57735026918962576451;  // 1/√3

/// Natural coordinates of the nodes (deal.II lexicographic order) and of the
/// 2×2 Gauss points (weights 1).
constexpr double node_xi[4] = {-1.0, 1.0, -1.0, 1.0};
constexpr double node_eta[4] = {-1.0, -1.0, 1.0, 1.0};
constexpr double qp_xi[4] = {-g_pt, g_pt, -g_pt, g_pt};
constexpr double qp_eta[4] = {-g_pt, -g_pt, g_pt, g_pt};

/// Shape functions and their natural derivatives at the Gauss points.
struct Q1Table {
  double N[4][4], dxi[4][4], deta[4][4];  // [qp][node]
  Q1Table() {
    for (int q = 0; q < 4; ++q)
      for (int a = 0; a < 4; ++a) {
        N[q][a] = 0.25 * (1 + node_xi[a] * qp_xi[q]) * (1 + node_eta[a] * qp_eta[q]);
        dxi[q][a] = 0.25 * node_xi[a] * (1 + node_eta[a] * qp_eta[q]);
        deta[q][a] = 0.25 * node_eta[a] * (1 + node_xi[a] * qp_xi[q]);
      }
  }
};
inline const Q1Table q1;

/// Geometry of one element at one configuration: shape-function gradients,
/// radius and volume weight of each Gauss point.
struct ElementGeometry {
  double gx[4][4], gy[4][4];  // [qp][node] ∂N/∂x, ∂N/∂y
  double r[4];                // radius of the point (axisymmetry)
  double dV[4];               // det J (× 2πr in axisymmetry)
  double min_det, max_det;
};

inline ElementGeometry element_geometry(const double (&ex)[4], const double (&ey)[4], bool axi) {
  ElementGeometry g;
  g.min_det = std::numeric_limits<double>::max();
  g.max_det = -std::numeric_limits<double>::max();
  for (int q = 0; q < 4; ++q) {
    double x_xi = 0, x_eta = 0, y_xi = 0, y_eta = 0, r = 0;
    for (int a = 0; a < 4; ++a) {
      x_xi += ex[a] * q1.dxi[q][a];
      x_eta += ex[a] * q1.deta[q][a];
      y_xi += ey[a] * q1.dxi[q][a];
      y_eta += ey[a] * q1.deta[q][a];
      r += ex[a] * q1.N[q][a];
    }
    const double det = x_xi * y_eta - x_eta * y_xi;
    g.min_det = std::min(g.min_det, det);
    g.max_det = std::max(g.max_det, det);
    const double inv = 1.0 / det;
    for (int a = 0; a < 4; ++a) {
      g.gx[q][a] = (y_eta * q1.dxi[q][a] - y_xi * q1.deta[q][a]) * inv;
      g.gy[q][a] = (-x_eta * q1.dxi[q][a] + x_xi * q1.deta[q][a]) * inv;
    }
    g.r[q] = r;
    g.dV[q] = axi ? det * two_pi * r : det;
  }
  return g;
}

/// The smallest Gauss-point det J (the inversion check, without the gradients).
inline double min_det_j(const double (&ex)[4], const double (&ey)[4]) {
  double m = std::numeric_limits<double>::max();
  for (int q = 0; q < 4; ++q) {
    double x_xi = 0, x_eta = 0, y_xi = 0, y_eta = 0;
    for (int a = 0; a < 4; ++a) {
      x_xi += ex[a] * q1.dxi[q][a];
      x_eta += ex[a] * q1.deta[q][a];
      y_xi += ey[a] * q1.dxi[q][a];
      y_eta += ey[a] * q1.deta[q][a];
    }
    m = std::min(m, x_xi * y_eta - x_eta * y_xi);
  }
  return m;
}

/// Characteristic length for the stable step: area over the longer diagonal
/// (exact h/√2 for a square, the Q1 lumped-mass limit; cf. LS-DYNA), with the
/// area taken as 4 × the smallest Gauss-point det J, so that an element going
/// concave (one corner's det J → 0 while its area stays finite) shows up as a
/// shrinking length, hence a shrinking stable step, before it inverts.
inline double characteristic_length(const double (&ex)[4], const double (&ey)[4], double min_det) {
  // Lexicographic order: the diagonals are 0–3 and 1–2.
  const double d1 = std::hypot(ex[3] - ex[0], ey[3] - ey[0]);
  const double d2 = std::hypot(ex[2] - ex[1], ey[2] - ey[1]);
  return 4.0 * std::max(min_det, 0.0) / std::max(d1, d2);
}

/// The edges of a Q1 element (lexicographic vertex order), and an edge's
/// orientation-free key.
constexpr int q1_edges[4][2] = {{0, 1}, {1, 3}, {3, 2}, {2, 0}};
/// Each vertex's neighbours round the element's boundary (0 → 1 → 3 → 2).
constexpr int q1_next_vertex[4] = {1, 3, 0, 2};
constexpr int q1_prev_vertex[4] = {2, 0, 3, 1};
/// The vertices of a lexicographic element in the order round its boundary.
inline std::array<Point2, 4> q1_boundary_cycle(const std::array<Point2, 4>& x) { return {x[0], x[1], x[3], x[2]}; }
/// The faces of the Gauss points' subcells inside an element (heat
/// conduction, rezone): from the centre to the midpoint of the edge (a, b),
/// between the subcells of the points at a and b.
constexpr int q1_inner_faces[4][2] = {{0, 1}, {0, 2}, {1, 3}, {2, 3}};
inline Point2 midpoint(const Point2& a, const Point2& b) { return {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])}; }
inline std::pair<unsigned, unsigned> edge_key(unsigned p, unsigned q) {
  return {std::min(p, q), std::max(p, q)};
}

}  // namespace cs::fem::internal
