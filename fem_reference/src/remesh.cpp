// The global remesh ([fem.experimental] remesh; cs/fem/remesh.hpp): when a
// body's mesh has crushed, a region of it gets a new mesh of its current
// shape and its state is carried onto it, as large-deformation Lagrangian
// codes for forming and impact do (DEFORM, FORGE; Abaqus/Standard adaptive
// remeshing). This file says when and draws the region's boundary;
// remesh_body.cpp makes the mesh and the transfer.
//
//   1. When (remesh_due): checked every step, at most every remesh_interval
//      steps per body: an element's shape quality (cs/fem/rezone.hpp) fell
//      below remesh_quality × its quality when its mesh was made (a graded
//      mesh's long elements are not crushed), or its stable step below
//      remesh_dt_ratio × the body's smallest when its mesh was made (a thin
//      jet's new elements are born with a small step; the trigger is their
//      crushing, not their size).
//   2. The region (remesh_body.cpp): a patch round the poor elements, or the
//      whole body where the patch cannot be meshed.
//   3. The boundary (remesh_skeleton): the region's boundary loop, each edge
//      of the kind it is (contact surface, axis, base, side, or inside the
//      body: the patch's edge, which the elements outside share and which
//      stays as it is), cut into pieces at its corners (the kind changes, or
//      it turns by more than 30°). The old boundary's nodes stay nodes,
//      except where short edges meet in a straight line (kDropLength,
//      kDropDeviation; never a point of the substrate's undeformed top, which
//      the crater depth and the validity verdict read); an edge longer than
//      1.5 × the size wanted is split evenly; one more split makes the count
//      even. So the new boundary is the old one to within kDropDeviation of
//      an element: the contact surfaces keep their shape.
//   4. The mesh (cs/fem/quad_mesher.hpp): gmsh's quadrilaterals at the size
//      of the initial mesh at the material's reference position (repeated
//      remeshes do not drift finer or coarser), finer where the body is
//      thinner than two elements (a jet, a rim), down to a quarter.
//   5. The transfer (cs/fem/field_transfer.hpp): every Gauss-point field by
//      overlaps, second order and conservative; velocity and reference
//      position by the old Q1 field. The body's mass is kept exactly; its
//      momentum by one uniform shift of the new nodes' free velocity
//      components (in RZ the axial one: a uniform radial velocity is not a
//      rigid motion); its kinetic energy, with remesh_restore_kinetic, by
//      one scaling of their velocities about their mean (remesh_body.cpp).
//   6. The solver's arrays are rebuilt on the new mesh (both bodies
//      renumbered, the state outside the region copied), forces and contact
//      at the new positions. The energy the transfer changed (kinetic,
//      internal, the penalty springs') is booked as the `remap` sink.
#include "solver_state.hpp"

#include "cs/fem/field_transfer.hpp"
#include "cs/fem/quad_mesher.hpp"
#include "cs/fem/remesh_geometry.hpp"
#include "q1_element.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <cmath>
#include <map>
#include <stdexcept>

namespace cs::fem {

using internal::kind_axis;
using internal::kind_base;
using internal::kind_contact;
using internal::kind_interior;
using internal::kind_other;
using internal::kind_side;

namespace {

// A boundary node between two short edges goes when the edge that replaces
// them is shorter than kDropLength × the size and the node lies within
// kDropDeviation × the size of it (the volume it cuts off is rescaled,
// field_transfer.hpp).
constexpr double kDropLength = 1.0;
constexpr double kDropDeviation = 0.02;

// The patch: the elements within kZoneMargin particle diameters of a poor
// one (its shape quality below kPoorShare of its own when made, or its
// stable step below kPoorShare of the body's then).
constexpr double kZoneMargin = 0.25;
constexpr double kPoorShare = 0.6;

double turning_angle(const Point2& a, const Point2& b, const Point2& c) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - b[0], vy = c[1] - b[1];
  return std::abs(std::atan2(ux * vy - uy * vx, ux * vx + uy * vy));
}

}  // namespace

// ---- 1. when ------------------------------------------------------------

bool ExplicitSolver::Impl::crushed(std::size_t e, double dt_share, double quality_share) const {
  return el_dt[e] < dt_share * remesh_state.dt_born[el_body[e]] ||
         shape_quality(element_points(e, x)) < quality_share * el_quality0[e];
}

bool ExplicitSolver::Impl::remesh_due(int b) const {
  if (clock.steps - remesh_state.last_step[b] < problem.options.remesh_interval) return false;
  for (std::size_t e = 0; e < n_el; ++e)
    if (!eroded[e] && el_body[e] == b && crushed(e, problem.options.remesh_dt_ratio, problem.options.remesh_quality))
      return true;
  return false;
}

bool ExplicitSolver::Impl::remesh(double& dt_stable) {
  bool any = false;
  for (int b = 0; b < 2; ++b) {
    if (!remesh_due(b)) continue;
    // A patch round the poor elements first (the rest keeps its mesh and its
    // waves); all of the body when the patch cannot be meshed. Everything
    // that can fail does before the solver's arrays change.
    std::string why;
    try {
      remesh_body(b, true);
    } catch (const std::exception&) {
      try {
        remesh_body(b, false);
      } catch (const std::exception& e) {
        why = e.what();
      }
    }
    if (!why.empty()) {
      clock.failure = "remesh of the " + std::string(b == 0 ? "particle" : "substrate") + " failed at t = " +
                      std::to_string(clock.t * 1e9) + " ns: " + why;
      return false;
    }
    any = true;
  }
  if (any) dt_stable = *std::min_element(el_dt.begin(), el_dt.end());
  return true;
}

/// The initial mesh of each body, for the size field.
void ExplicitSolver::Impl::setup_remesh() {
  if (!problem.options.remesh) return;
  if (problem.cohesion)
    throw std::invalid_argument("[fem.experimental] remesh does not carry cohesive bonds: run it without cohesion");
  const internal::FlatMesh& m = mesh_io.mesh();
  el_quality0.resize(n_el);
  for (std::size_t e = 0; e < n_el; ++e) el_quality0[e] = shape_quality(element_points(e, x));
  for (int b = 0; b < 2; ++b) {
    RemapMesh& initial = remesh_state.initial[b];
    std::vector<long> local(n_nodes, -1);
    double sum = 0.0;
    for (std::size_t e = 0; e < n_el; ++e) {
      if (el_body[e] != b) continue;
      std::array<unsigned, 4> c{};
      for (int k = 0; k < 4; ++k) {
        const unsigned nd = conn[e][k];
        if (local[nd] < 0) local[nd] = static_cast<long>(initial.x.size()), initial.x.push_back(m.x[nd]);
        c[k] = static_cast<unsigned>(local[nd]);
      }
      initial.cells.push_back(c);
      const std::array<Point2, 4> cycle{m.x[conn[e][0]], m.x[conn[e][1]], m.x[conn[e][3]], m.x[conn[e][2]]};
      const double s = std::sqrt(std::abs(polygon_moments(cycle.data(), 4, false).volume));
      remesh_state.initial_cell_size[b].push_back(s);
      sum += s;
    }
    remesh_state.initial_size[b] = initial.cells.empty() ? 0.0 : sum / static_cast<double>(initial.cells.size());
    remesh_state.dt_born[b] = clock.dt_stable0;
  }
}

bool ExplicitSolver::remesh_now(int body) {
  Impl& m = *impl_;
  if (!m.problem.options.remesh) throw std::logic_error("remesh_now needs [fem.experimental] remesh on");
  try {
    m.remesh_body(body, false);
  } catch (const std::exception& e) {
    m.clock.failure = std::string("remesh failed: ") + e.what();
    return false;
  }
  return m.choose_next_step(*std::min_element(m.el_dt.begin(), m.el_dt.end()));
}

RemeshSummary ExplicitSolver::remesh_summary() const { return impl_->remesh_state.summary; }

// ---- 2. the region --------------------------------------------------------

std::vector<std::size_t> ExplicitSolver::Impl::remesh_region(int b, bool patch) const {
  std::vector<std::size_t> all, poor;
  for (std::size_t e = 0; e < n_el; ++e) {
    if (eroded[e] || el_body[e] != b) continue;
    all.push_back(e);
    if (crushed(e, kPoorShare, kPoorShare)) poor.push_back(e);
  }
  if (!patch || poor.empty()) return all;
  // The elements within kZoneMargin particle diameters of a poor one.
  std::vector<Point2> at;
  for (std::size_t e : poor) at.push_back(centroid(e));
  const double reach = kZoneMargin * problem.particle_diameter;
  std::vector<std::size_t> region;
  for (std::size_t e : all) {
    const auto c = centroid(e);
    for (const auto& p : at)
      if (std::hypot(c[0] - p[0], c[1] - p[1]) <= reach) {
        region.push_back(e);
        break;
      }
  }
  return region;
}

// ---- 2. the boundary ----------------------------------------------------

internal::RemeshSkeleton ExplicitSolver::Impl::remesh_skeleton(
    int b, const std::vector<unsigned>& loop, const std::function<double(double, double)>& size) const {
  const std::size_t m = loop.size();
  // The kind of each edge loop[i] → loop[i + 1].
  const internal::FlatMesh& mesh = mesh_io.mesh();
  std::vector<unsigned char> flag(n_nodes, 0);  // 1 axis, 2 base, 4 side
  for (unsigned nd : mesh.axis_nodes) flag[nd] |= 1;
  for (unsigned nd : mesh.base_nodes) flag[nd] |= 2;
  for (unsigned nd : mesh.side_nodes) flag[nd] |= 4;
  std::set<std::pair<unsigned, unsigned>> on_contact;
  for (const auto& s : contact.segments[b]) on_contact.insert(internal::edge_key(s[0], s[1]));
  // Edges of the patch that other elements of the body share: inside it.
  std::map<std::pair<unsigned, unsigned>, int> uses;
  for (std::size_t e = 0; e < n_el; ++e)
    if (!eroded[e] && el_body[e] == b)
      for (const auto& ed : internal::q1_edges) ++uses[internal::edge_key(conn[e][ed[0]], conn[e][ed[1]])];
  std::vector<int> kind(m);
  for (std::size_t i = 0; i < m; ++i) {
    const unsigned p = loop[i], q = loop[(i + 1) % m];
    const unsigned both = flag[p] & flag[q];
    kind[i] = uses[internal::edge_key(p, q)] > 1                ? kind_interior
              : on_contact.count(internal::edge_key(p, q)) ? kind_contact
              : (both & 1)                               ? kind_axis
              : (both & 2)                               ? kind_base
              : (both & 4)                               ? kind_side
                                                         : kind_other;
  }
  // Corners: where the kind changes or the boundary turns by more than 30°.
  // Each piece between two corners gets an even number of edges, so that a
  // mesh made from every second point (the subdivision, quad_mesher.hpp)
  // has the corners among its points.
  constexpr double corner_angle = M_PI / 6.0;
  std::vector<char> corner(m, 0);
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t prev = (i + m - 1) % m;
    corner[i] = kind[prev] != kind[i] || turning_angle(x[loop[prev]], x[loop[i]], x[loop[(i + 1) % m]]) > corner_angle;
  }
  std::size_t start = 0;
  while (start < m && !corner[start]) ++start;
  if (start == m) start = 0, corner[0] = 1;  // a smooth closed boundary: any node will do
  internal::RemeshSkeleton sk;
  std::size_t i = start;
  do {
    // One piece: its old nodes from this corner to the next.
    std::vector<unsigned> nodes{loop[i]};
    std::size_t j = i;
    do {
      j = (j + 1) % m;
      nodes.push_back(loop[j]);
    } while (!corner[j]);
    // Nodes of short edges dropped where the boundary is straight (within
    // kDropDeviation of the size), but never a point of the substrate's
    // undeformed top (the crater depth and the validity verdict read them),
    // nor a node of the patch's edge inside the body (the mesh outside keeps it).
    const bool inside = kind[i] == kind_interior;
    std::vector<unsigned> kept{nodes.front()};
    for (std::size_t k = 1; k + 1 < nodes.size(); ++k) {
      if (inside) {
        kept.push_back(nodes[k]);
        continue;
      }
      const Point2& pa = x[kept.back()];
      const Point2& p = x[nodes[k]];
      const Point2& pc = x[nodes[k + 1]];
      const double chord = std::hypot(pc[0] - pa[0], pc[1] - pa[1]);
      const double s = size(p[0], p[1]);
      const double off =
          chord > 0.0 ? std::abs((pc[0] - pa[0]) * (p[1] - pa[1]) - (pc[1] - pa[1]) * (p[0] - pa[0])) / chord : 0.0;
      const bool top = b == 1 && mesh.x[nodes[k]][1] == 0.0;
      if (!top && chord < kDropLength * s && off < kDropDeviation * s) continue;
      kept.push_back(nodes[k]);
    }
    kept.push_back(nodes.back());
    // Long edges split evenly.
    std::vector<Point2> pts;
    std::vector<long> old;
    for (std::size_t k = 0; k + 1 < kept.size(); ++k) {
      const Point2& p0 = x[kept[k]];
      const Point2& p1 = x[kept[k + 1]];
      const double len = std::hypot(p1[0] - p0[0], p1[1] - p0[1]);
      const double s = size(0.5 * (p0[0] + p1[0]), 0.5 * (p0[1] + p1[1]));
      const long parts = !inside && len > 1.5 * s ? std::lround(len / s) : 1;
      for (long p = 0; p < parts; ++p) {
        const double t = static_cast<double>(p) / static_cast<double>(parts);
        pts.push_back({p0[0] + t * (p1[0] - p0[0]), p0[1] + t * (p1[1] - p0[1])});
        old.push_back(p == 0 ? static_cast<long>(kept[k]) : -1);
      }
    }
    for (std::size_t e = 0; e < pts.size(); ++e) {
      sk.loop.push_back(pts[e]);
      sk.loop_old.push_back(old[e]);
      sk.kind.push_back(kind[i]);
    }
    i = j;
  } while (i != start);
  // An even number of edges, for the triangles to pair into quadrilaterals:
  // else the longest edge not inside the body is split once more.
  if (sk.loop.size() % 2 == 1) {
    const std::size_t n = sk.loop.size();
    std::size_t longest = n;
    double best = -1.0;
    for (std::size_t e = 0; e < n; ++e) {
      if (sk.kind[e] == kind_interior) continue;
      const Point2& p0 = sk.loop[e];
      const Point2& p1 = sk.loop[(e + 1) % n];
      const double l = std::hypot(p1[0] - p0[0], p1[1] - p0[1]);
      if (l > best) best = l, longest = e;
    }
    if (longest == n) throw std::runtime_error("a patch of an odd number of edges, all inside the body");
    const Point2 p0 = sk.loop[longest], p1 = sk.loop[(longest + 1) % n];
    const auto at = static_cast<long>(longest) + 1;
    sk.loop.insert(sk.loop.begin() + at, Point2{0.5 * (p0[0] + p1[0]), 0.5 * (p0[1] + p1[1])});
    sk.loop_old.insert(sk.loop_old.begin() + at, -1);
    sk.kind.insert(sk.kind.begin() + at, sk.kind[longest]);
  }
  return sk;
}

}  // namespace cs::fem
