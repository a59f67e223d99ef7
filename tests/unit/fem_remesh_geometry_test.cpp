// The pieces of the FEM's global remesh (cs/fem/remesh_geometry.hpp,
// cs/fem/field_transfer.hpp, cs/fem/quad_mesher.hpp), on meshes built here:
// moments of polygons against their closed forms, the clip of an overlap,
// the inverse Q1 map, boundary loops and thicknesses, the transfer's exactness
// for linear fields and its conservation, and gmsh's quadrilaterals.
#include "cs/fem/field_transfer.hpp"
#include "cs/fem/quad_mesher.hpp"
#include "cs/fem/remesh_geometry.hpp"
#include "cs/fem/rezone.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

// deal.II's flags, which come with cs_fem, turn -Wmissing-braces on after
// the tests' -Wno-missing-braces; the points below are written {x, y}.
#pragma GCC diagnostic ignored "-Wmissing-braces"

namespace {

using cs::fem::Point2;

double area_of(const std::vector<Point2>& p) { return cs::fem::polygon_moments(p.data(), p.size(), false).volume; }

TEST(FemRemeshGeometry, PolygonMomentsMatchClosedForms) {
  // Plane: the unit square at (1, 0): A = 1, ∫x dA = 1.5, ∫y dA = 0.5.
  const std::vector<Point2> sq{{1, 0}, {2, 0}, {2, 1}, {1, 1}};
  const auto m = cs::fem::polygon_moments(sq.data(), 4, false);
  EXPECT_NEAR(m.volume, 1.0, 1e-15);
  EXPECT_NEAR(m.mx, 1.5, 1e-15);
  EXPECT_NEAR(m.my, 0.5, 1e-15);
  // Axisymmetric (Pappus): V = 2π ∫ r dA = 3π, ∫ r dV = 2π ∫ r² dA = 14π/3,
  // ∫ z dV = 2π ∫ r z dA = 2π · 1.5 · 0.5 = 1.5π.
  const auto a = cs::fem::polygon_moments(sq.data(), 4, true);
  EXPECT_NEAR(a.volume, 3.0 * M_PI, 1e-14);
  EXPECT_NEAR(a.mx, 14.0 * M_PI / 3.0, 1e-14);
  EXPECT_NEAR(a.my, 1.5 * M_PI, 1e-14);
  // Clockwise: the sign turns.
  const std::vector<Point2> cw{{1, 0}, {1, 1}, {2, 1}, {2, 0}};
  EXPECT_NEAR(area_of(cw), -1.0, 1e-15);
}

TEST(FemRemeshGeometry, ClipsAnyPolygonToAConvexOne) {
  const std::vector<Point2> clip{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  // A square half over it: a quarter... of its own area, 0.25.
  const std::vector<Point2> shifted{{0.5, 0.5}, {1.5, 0.5}, {1.5, 1.5}, {0.5, 1.5}};
  EXPECT_NEAR(area_of(cs::fem::clip_to_convex(shifted, clip)), 0.25, 1e-15);
  // A non-convex L (area 3 of a 2 × 2 square less a unit corner) over the
  // unit square at (0.5, 0.5): the overlap is the L's part inside, 0.75.
  const std::vector<Point2> L{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const std::vector<Point2> box{{0.5, 0.5}, {1.5, 0.5}, {1.5, 1.5}, {0.5, 1.5}};
  EXPECT_NEAR(area_of(cs::fem::clip_to_convex(L, box)), 0.75, 1e-15);
  // Disjoint: nothing.
  const std::vector<Point2> far{{3, 3}, {4, 3}, {4, 4}, {3, 4}};
  EXPECT_LT(std::abs(area_of(cs::fem::clip_to_convex(far, clip))), 1e-15);
}

TEST(FemRemeshGeometry, InvertsTheBilinearMap) {
  const std::array<Point2, 4> v{{{0.0, 0.0}, {2.0, 0.3}, {0.4, 1.5}, {2.5, 2.0}}};  // lexicographic
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const double xi = u(rng), eta = u(rng);
    const auto N = cs::fem::q1_shape(xi, eta);
    Point2 p{0.0, 0.0};
    for (int a = 0; a < 4; ++a) p[0] += N[a] * v[a][0], p[1] += N[a] * v[a][1];
    double x1, y1;
    ASSERT_TRUE(cs::fem::q1_inverse_map(v, p, x1, y1));
    EXPECT_NEAR(x1, xi, 1e-12);
    EXPECT_NEAR(y1, eta, 1e-12);
  }
}

/// A structured mesh of [0, W] × [0, H], nx × ny cells, its interior nodes
/// moved by `wobble` × the spacing (a smooth, invertible distortion).
cs::fem::RemapMesh grid(int nx, int ny, double W, double H, double wobble, double x0 = 0.0) {
  cs::fem::RemapMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      double x = x0 + W * i / nx, y = H * j / ny;
      if (i > 0 && i < nx && j > 0 && j < ny) {
        x += wobble * (W / nx) * std::sin(3.1 * y / H + 0.7 * i);
        y += wobble * (H / ny) * std::cos(2.3 * x / W + 0.4 * j);
      }
      m.x.push_back({x, y});
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const auto n = [&](int a, int b) { return static_cast<unsigned>(b * (nx + 1) + a); };
      m.cells.push_back({n(i, j), n(i + 1, j), n(i, j + 1), n(i + 1, j + 1)});
    }
  return m;
}

TEST(FemRemeshGeometry, BoundaryLoopsRunCounterClockwise) {
  const auto m = grid(2, 2, 2.0, 2.0, 0.0);
  std::vector<std::size_t> all{0, 1, 2, 3};
  const auto loops = cs::fem::boundary_loops(m.cells, all);
  ASSERT_EQ(loops.size(), 1u);
  ASSERT_EQ(loops[0].size(), 8u);
  std::vector<Point2> p;
  for (unsigned n : loops[0]) p.push_back(m.x[n]);
  EXPECT_NEAR(area_of(p), 4.0, 1e-15);
  // Two cells that touch at one corner: the loops touch, refused.
  EXPECT_THROW(cs::fem::boundary_loops(m.cells, {0, 3}), std::runtime_error);
}

TEST(FemRemeshGeometry, FindsWhereABoundaryCrossesItself) {
  const std::vector<Point2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_EQ(cs::fem::first_crossing(square)[0], -1);
  const std::vector<Point2> bowtie{{0, 0}, {1, 1}, {1, 0}, {0, 1}};  // edges 0 and 2 cross at (0.5, 0.5)
  const auto c = cs::fem::first_crossing(bowtie);
  EXPECT_EQ(c[0], 0);
  EXPECT_EQ(c[1], 2);
}

TEST(FemRemeshGeometry, ThicknessOfAThinStrip) {
  // A strip 10 × 0.1, its long sides in 10 edges each.
  std::vector<Point2> loop;
  for (int i = 0; i <= 10; ++i) loop.push_back({1.0 * i, 0.0});
  for (int i = 10; i >= 0; --i) loop.push_back({1.0 * i, 0.1});
  const auto t = cs::fem::boundary_thickness(loop);
  for (std::size_t i = 1; i < 10; ++i) EXPECT_NEAR(t[i], 0.1, 1e-12) << i;       // the bottom
  for (std::size_t i = 12; i < 21; ++i) EXPECT_NEAR(t[i], 0.1, 1e-12) << i;      // the top
}

/// Fields on `m`: φ_k = a_k + b_k x + c_k y at the Gauss points, and two
/// nodal fields, linear too; cell masses ρ V.
cs::fem::RemapFields linear_fields(const cs::fem::RemapMesh& m, bool axi, double rho) {
  cs::fem::RemapFields f;
  f.n_point = 3, f.n_node = 2;
  f.nonnegative = {0, 1, 0};
  for (std::size_t c = 0; c < m.cells.size(); ++c) {
    const auto P = cs::fem::cell_points(m, c, axi);
    double V = 0.0;
    for (int q = 0; q < 4; ++q) {
      V += P.dV[q];
      const double x = P.x[q][0], y = P.x[q][1];
      f.point.insert(f.point.end(), {1.0 + 2.0 * x - 0.5 * y, 3.0 + x + y, -2.0 + 0.25 * x + 4.0 * y});
    }
    f.cell_mass.push_back(rho * V);
  }
  for (const auto& p : m.x) f.node.insert(f.node.end(), {5.0 - p[0] + 2.0 * p[1], 0.5 * p[0]});
  return f;
}

void check_linear_transfer(bool axi) {
  // Both meshes cover [1, 3] × [0, 2] (off the axis in RZ): the old one
  // distorted, the new one of another count.
  const auto from = grid(7, 6, 2.0, 2.0, 0.2, 1.0);
  const auto to = grid(5, 8, 2.0, 2.0, 0.15, 1.0);
  const double rho = 2700.0;
  const auto ff = linear_fields(from, axi, rho);
  cs::fem::RemapReport rep;
  const auto tf = cs::fem::remap_fields(from, ff, to, axi, &rep);
  // Mass, and every Σ m φ, kept to round-off.
  double m0 = 0.0, m1 = 0.0;
  for (double m : ff.cell_mass) m0 += m;
  for (double m : tf.cell_mass) m1 += m;
  EXPECT_NEAR(m1, m0, 1e-13 * m0);
  EXPECT_NEAR(rep.mass_overlapped, m0, 1e-12 * m0);
  for (int k = 0; k < 3; ++k) {
    double s0 = 0.0, s1 = 0.0;
    for (std::size_t c = 0; c < from.cells.size(); ++c) {
      const auto P = cs::fem::cell_points(from, c, axi);
      double V = 0.0;
      for (double d : P.dV) V += d;
      for (int q = 0; q < 4; ++q) s0 += ff.cell_mass[c] * P.dV[q] / V * ff.point[(4 * c + q) * 3 + k];
    }
    for (std::size_t c = 0; c < to.cells.size(); ++c) {
      const auto P = cs::fem::cell_points(to, c, axi);
      double V = 0.0;
      for (double d : P.dV) V += d;
      for (int q = 0; q < 4; ++q) s1 += tf.cell_mass[c] * P.dV[q] / V * tf.point[(4 * c + q) * 3 + k];
    }
    EXPECT_NEAR(s1, s0, 1e-12 * std::abs(s0)) << "field " << k;
  }
  // A linear field is carried exactly: at the new Gauss points, and at the new nodes.
  double worst = 0.0;
  for (std::size_t c = 0; c < to.cells.size(); ++c) {
    const auto P = cs::fem::cell_points(to, c, axi);
    for (int q = 0; q < 4; ++q) {
      const double x = P.x[q][0], y = P.x[q][1];
      const double want[3] = {1.0 + 2.0 * x - 0.5 * y, 3.0 + x + y, -2.0 + 0.25 * x + 4.0 * y};
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(tf.point[(4 * c + q) * 3 + k] - want[k]));
    }
  }
  EXPECT_LT(worst, 1e-11);
  double worst_node = 0.0;
  for (std::size_t n = 0; n < to.x.size(); ++n) {
    const auto& p = to.x[n];
    worst_node = std::max({worst_node, std::abs(tf.node[2 * n] - (5.0 - p[0] + 2.0 * p[1])),
                           std::abs(tf.node[2 * n + 1] - 0.5 * p[0])});
  }
  EXPECT_LT(worst_node, 1e-12);
  EXPECT_EQ(rep.limited_points, 0u);
}

TEST(FemRemeshTransfer, CarriesALinearFieldExactlyAndConserves) { check_linear_transfer(false); }
TEST(FemRemeshTransfer, CarriesALinearFieldExactlyAndConservesInRz) { check_linear_transfer(true); }

TEST(FemRemeshTransfer, LimiterKeepsAJumpInItsRange) {
  // A step in φ across x = 2: no new Gauss point leaves [0, 1].
  const auto from = grid(8, 4, 2.0, 1.0, 0.0, 1.0);
  const auto to = grid(5, 3, 2.0, 1.0, 0.1, 1.0);
  cs::fem::RemapFields f;
  f.n_point = 1, f.n_node = 0, f.nonnegative = {1};
  for (std::size_t c = 0; c < from.cells.size(); ++c) {
    const auto P = cs::fem::cell_points(from, c, false);
    double V = 0.0;
    for (int q = 0; q < 4; ++q) V += P.dV[q], f.point.push_back(P.x[q][0] < 2.0 ? 0.0 : 1.0);
    f.cell_mass.push_back(V);
  }
  const auto t = cs::fem::remap_fields(from, f, to, false);
  for (double v : t.point) {
    EXPECT_GE(v, -1e-14);
    EXPECT_LE(v, 1.0 + 1e-14);
  }
}

TEST(FemRemeshMesher, QuadrilateralsOfTheLoopAtTheSizeAsked) {
  // A 4 × 2 rectangle, its boundary in edges of 0.25, size 0.25: about
  // 8 / 0.0625 = 128 quadrilaterals, every one valid, covering it exactly,
  // every boundary point a node.
  cs::fem::QuadMesherInput in;
  for (int i = 0; i < 16; ++i) in.loop.push_back({0.25 * i, 0.0});
  for (int j = 0; j < 8; ++j) in.loop.push_back({4.0, 0.25 * j});
  for (int i = 16; i > 0; --i) in.loop.push_back({0.25 * i, 2.0});
  for (int j = 8; j > 0; --j) in.loop.push_back({0.0, 0.25 * j});
  for (std::size_t i = 0; i < in.loop.size(); ++i) in.edge_tag.push_back(i < 16 ? 7 : 9);
  in.size = [](double, double) { return 0.25; };
  const cs::fem::QuadMesh m = cs::fem::mesh_quadrilaterals(in);
  double area = 0.0, worst = 1.0;
  for (const auto& c : m.cells) {
    const std::array<Point2, 4> v{m.x[c[0]], m.x[c[1]], m.x[c[2]], m.x[c[3]]};
    worst = std::min(worst, cs::fem::shape_quality(v));
    const std::vector<Point2> cyc{v[0], v[1], v[3], v[2]};
    area += area_of(cyc);
  }
  std::printf("%zu quadrilaterals, worst shape quality %.3f (%s)\n", m.cells.size(), worst,
              m.subdivided ? "subdivided" : "matched");
  EXPECT_NEAR(area, 8.0, 1e-12);
  EXPECT_GT(worst, 0.05);
  EXPECT_GT(m.cells.size(), 80u);
  EXPECT_LT(m.cells.size(), 200u);
  ASSERT_EQ(m.loop_nodes.size(), in.loop.size());
  for (std::size_t i = 0; i < in.loop.size(); ++i) {
    EXPECT_EQ(m.x[m.loop_nodes[i]][0], in.loop[i][0]);
    EXPECT_EQ(m.x[m.loop_nodes[i]][1], in.loop[i][1]);
  }
  ASSERT_EQ(m.boundary_edges.size(), in.loop.size());
  int bottom = 0;
  for (int tag : m.boundary_tag) bottom += tag == 7;
  EXPECT_EQ(bottom, 16);
}

}  // namespace
