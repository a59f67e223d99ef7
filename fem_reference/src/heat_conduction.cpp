// Fourier heat conduction inside each body ([simulation] heat_conduction):
// ρ c_p ∂T/∂t = ∇·(k ∇T), advanced explicitly after the material update of
// every step (an operator split: the step's plastic and viscous heat first,
// then its conduction).
//
// The temperature lives at the Gauss points, in the material state, and it is
// conducted there: each element is cut along ξ = 0 and η = 0 into four
// subcells, one per Gauss point (the quarter at node q holds point q), and
// heat flows between neighbouring subcells by a two-point flux,
//   Q_ij = k A_ij (T_j − T_i) / |x_j − x_i|,
// A_ij the length of the segment the two subcells share (× 2π r at its middle
// in axisymmetry), x the Gauss points at x^{n+1}. Inside an element four
// segments join the centre to the edge midpoints; across an edge shared with
// another element of the body, each half of it joins two subcells. Then
//   m_q c_p ΔT_q = Δt Σ_j Q_qj   (MaterialModel::deposit_heat).
// Why subcells and not the Galerkin form on a nodal field: four point values
// per element against about one node, so a nodal projection passes most
// patterns of the point temperatures by (a single hot Gauss point, an element
// checkerboard); they would never conduct, and the jet's hot points are such
// patterns. The two-point flux has no such null space (only a uniform field
// does not flow), every flux enters two points with opposite signs (heat is
// conserved to round-off), and it is an M-matrix: no new extrema.
// On a uniform mesh it is exact for quadratic fields in each direction.
// The bodies exchange no heat: their meshes share no node, so the contact
// interface is adiabatic, as in the SPH (sph/src/heat_conduction.cpp).
//
// Forward Euler is stable (Gershgorin) for Δt ≤ min_q m_q c_p / Σ_j k A_qj/d_qj;
// a step takes at most 0.95 of it.
#include "solver_state.hpp"

#include "q1_element.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace cs::fem {

using internal::q1;

namespace {

using internal::midpoint;

Point2 gauss_point(const double (&ex)[4], const double (&ey)[4], int q) {
  Point2 p{0.0, 0.0};
  for (int k = 0; k < 4; ++k) p[0] += q1.N[q][k] * ex[k], p[1] += q1.N[q][k] * ey[k];
  return p;
}

/// k A / d of the segment (s0, s1) between points at p and p' (× 2π r in axisymmetry).
double transmissibility(double k, const Point2& s0, const Point2& s1, const Point2& p, const Point2& pp,
                        bool axi) {
  const double length = std::hypot(s1[0] - s0[0], s1[1] - s0[1]);
  const double area = axi ? length * internal::two_pi * 0.5 * (s0[0] + s1[0]) : length;
  const double d = std::hypot(pp[0] - p[0], pp[1] - p[1]);
  return d > 0.0 ? k * area / d : 0.0;
}

}  // namespace

void ExplicitSolver::Impl::setup_heat_conduction() {
  conducting = false;
  for (const auto& m : models) conducting = conducting || m.conductivity() > 0.0;
  if (!conducting) return;
  qp_heat_rate.assign(4 * n_el, 0.0);
}

void ExplicitSolver::Impl::setup_edge_neighbors() {
  // Each element's neighbour across each of its edges (same body), −1 on the
  // boundary, and the neighbour's local indices of the edge's two nodes.
  el_edge_neighbor.assign(n_el, {-1, -1, -1, -1});
  el_edge_neighbor_local.assign(n_el, {});
  auto local_of = [&](std::size_t e, unsigned node) {
    for (int k = 0; k < 4; ++k)
      if (conn[e][k] == node) return static_cast<unsigned char>(k);
    throw std::logic_error("fem: an edge's node is not in the element sharing it");
  };
  auto link = [&](std::size_t e, int ed, std::size_t n) {
    el_edge_neighbor[e][ed] = static_cast<long>(n);
    for (int s = 0; s < 2; ++s)
      el_edge_neighbor_local[e][ed][s] = local_of(n, conn[e][internal::q1_edges[ed][s]]);
  };
  std::map<std::pair<unsigned, unsigned>, std::pair<long, int>> first;  // edge → (element, edge)
  for (std::size_t e = 0; e < n_el; ++e)
    for (int ed = 0; ed < 4; ++ed) {
      const auto key = internal::edge_key(conn[e][internal::q1_edges[ed][0]],
                                          conn[e][internal::q1_edges[ed][1]]);
      const auto it = first.find(key);
      if (it == first.end()) {
        first[key] = {static_cast<long>(e), ed};
      } else if (el_body[static_cast<std::size_t>(it->second.first)] == el_body[e]) {
        const auto other = static_cast<std::size_t>(it->second.first);
        link(e, ed, other);
        link(other, it->second.second, e);
      }
    }
}

double ExplicitSolver::Impl::heat_rates() {
  double dt_min = std::numeric_limits<double>::max();
#pragma omp parallel for schedule(static) if (parallel) reduction(min : dt_min)
  for (std::size_t e = 0; e < n_el; ++e) {
    double* rate = &qp_heat_rate[4 * e];
    rate[0] = rate[1] = rate[2] = rate[3] = 0.0;
    const mat::MaterialModel& model = models[el_body[e]];
    const double k = model.conductivity();
    if (eroded[e] || k <= 0.0) continue;
    double ex[4], ey[4];
    gather(e, x, ex, ey);
    Point2 node[4], gp[4];
    for (int kk = 0; kk < 4; ++kk) node[kk] = {ex[kk], ey[kk]}, gp[kk] = gauss_point(ex, ey, kk);
    const Point2 centre = {0.25 * (ex[0] + ex[1] + ex[2] + ex[3]), 0.25 * (ey[0] + ey[1] + ey[2] + ey[3])};
    double conductance[4] = {0.0, 0.0, 0.0, 0.0};
    // A flux is computed in one canonical order (the lower point index first), so
    // that the two points it joins receive exactly opposite amounts.
    auto flow = [&](int q, std::size_t j_global, const Point2& pj, const Point2& s0, const Point2& s1) {
      const std::size_t i_global = 4 * e + static_cast<std::size_t>(q);
      const bool lower = i_global < j_global;
      const Point2& p_lo = lower ? gp[q] : pj;
      const Point2& p_hi = lower ? pj : gp[q];
      const double t = transmissibility(k, s0, s1, p_lo, p_hi, axi);
      const double T_lo = state[lower ? i_global : j_global].T, T_hi = state[lower ? j_global : i_global].T;
      const double q_lo = t * (T_hi - T_lo);  // into the lower point
      rate[q] += lower ? q_lo : -q_lo;
      conductance[q] += t;
    };
    for (const auto& f : internal::q1_inner_faces) {
      // The face from the centre to the midpoint of edge (f0, f1) separates points f0 and f1.
      const Point2 mid = midpoint(node[f[0]], node[f[1]]);
      flow(f[0], 4 * e + static_cast<std::size_t>(f[1]), gp[f[1]], centre, mid);
      flow(f[1], 4 * e + static_cast<std::size_t>(f[0]), gp[f[0]], centre, mid);
    }
    for (int ed = 0; ed < 4; ++ed) {
      const long nb = el_edge_neighbor[e][ed];
      if (nb < 0 || eroded[static_cast<std::size_t>(nb)]) continue;
      const auto n = static_cast<std::size_t>(nb);
      double nx[4], ny[4];
      gather(n, x, nx, ny);
      const int ka = internal::q1_edges[ed][0], kb = internal::q1_edges[ed][1];
      const Point2 mid = midpoint(node[ka], node[kb]);
      for (int s = 0; s < 2; ++s) {  // the half-edge at node q joins the subcells there
        const int q = s == 0 ? ka : kb, qn = el_edge_neighbor_local[e][ed][s];
        flow(q, 4 * n + static_cast<std::size_t>(qn), gauss_point(nx, ny, qn), node[q], mid);
      }
    }
    const double c = model.params().specific_heat;
    for (int q = 0; q < 4; ++q)
      if (conductance[q] > 0.0)
        dt_min = std::min(dt_min, qp_mass[4 * e + static_cast<std::size_t>(q)] * c / conductance[q]);
  }
  // The limit is not a wave's: a step may take 0.95 of it whatever the
  // Courant number, which choose_next_step applies to what this returns.
  return 0.95 * dt_min / problem.options.cfl;
}

double ExplicitSolver::Impl::conduct_heat() {
  if (!conducting) return std::numeric_limits<double>::max();
  const double dt = clock.dt;
  const double dt_stable = heat_rates();
#pragma omp parallel for schedule(static) if (parallel)
  for (std::size_t e = 0; e < n_el; ++e) {
    if (eroded[e]) continue;
    const mat::MaterialModel& model = models[el_body[e]];
    if (model.conductivity() <= 0.0) continue;
    double heat_in = 0.0;
    for (std::size_t q = 4 * e; q < 4 * e + 4; ++q) {
      const double dQ = dt * qp_heat_rate[q];
      model.deposit_heat(state[q], dQ / qp_mass[q]);
      heat_in += dQ;
    }
    el_heat[e] += heat_in;  // the heat the element holds, for the erosion ledger
  }
  return dt_stable;
}

}  // namespace cs::fem
