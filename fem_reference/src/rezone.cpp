// The rezone ([fem.experimental] rezone, cs/fem/rezone.hpp): every rezone_interval steps,
// the interior nodes of the elements whose shape quality fell below
// rezone_quality move towards the mean of their neighbours, and the state is
// carried across by the volumes the moving faces sweep.
//
//   1. Which nodes move: the corners of poor live elements that lie on no
//      boundary edge (a contact surface, an eroded neighbour, the base, sides
//      or axis) and are held in no component. The surfaces do not move, so
//      the contact pairs, their offsets and the bonds are untouched.
//   2. Smoothing (Laplacian, one Gauss–Seidel sweep in node order, so the
//      same for any thread count): x ← x + ω (x̄ − x), ω = 1/2, x̄ the mean of
//      the node's edge neighbours; the move is capped at 0.3 of the thinnest
//      adjacent element and halved until no adjacent element inverts or gets
//      a worse quality than its worst before (else the node stays).
//   3. Remap (first-order donor cell on the subcells of the Gauss points,
//      Benson 1992, CMAME 99, §4.3): each element is cut into the quarters
//      that hold its Gauss points (as heat_conduction.cpp does); a subcell
//      face that moves sweeps a volume ΔV out of the subcell behind it, which
//      takes ρ ΔV of mass (ρ the element's: the kernel's density is the
//      element mean, B-bar, so a uniform density stays exactly uniform) and
//      ρ ΔV φ of every point quantity φ (deviatoric
//      stress, pressure, the stress array, εp, T, D, e_int) with it. The sums
//      over the faces are exact (cs/fem/rezone.hpp), so Σ m_q and Σ m_q e_int
//      are conserved to round-off. The element's heat of plastic work moves
//      with its mass. The lumped nodal masses follow their Gauss points'.
//   4. Momentum: the faces inside an element are the boundaries of the
//      nodes' dual cells, so the mass a flux across one moves carries
//      momentum from the donor's node to the receiver's: ΔM v_face, v_face
//      the Q1 field at the face's middle limited to the two nodes' range
//      (central, so second order; the donor node's own velocity, first
//      order, smoothed away 1.4–1.7 % of E0 of kinetic energy at RZ r = 20,
//      700 and 900 m/s, more than the rebound's 0.3–0.7 %; the Q1 field at a
//      moved node's new place, 0.26–0.45 %; this, 0.02–0.05 %). The node's
//      velocity is then (m v + ΣΔM v_face)/(m + ΣΔM): a uniform velocity stays
//      uniform. The lumped masses weigh the points by N_a, not by the dual
//      cells, so the momentum left over (second order in the move) is
//      restored by one uniform shift per body over the nodes whose mass
//      changed: momentum is conserved exactly. The kinetic energy the remap
//      changes is reported (RezoneSummary), not booked: it shows in the
//      budget's error.
//   5. The moved elements' forces are rebuilt from their remapped stresses
//      at the new positions, and their accelerations from those, so that
//      the next half step starts from the rezoned state.
#include "cs/fem/rezone.hpp"

#include "cs/fem/remesh_geometry.hpp"

#include "solver_state.hpp"

#include "q1_element.hpp"

#include <algorithm>
#include <cmath>

namespace cs::fem {

using internal::q1;

// ---- geometry ---------------------------------------------------------------

double polygon_volume(const Point2* p, int n, bool axisymmetric) {
  return polygon_moments(p, static_cast<std::size_t>(n), axisymmetric).volume;
}

double swept_volume(const Point2& a, const Point2& b, const Point2& a1, const Point2& b1,
                    bool axisymmetric) {
  const Point2 region[4] = {a, a1, b1, b};
  return polygon_volume(region, 4, axisymmetric);
}

namespace {

using internal::midpoint;
using internal::q1_boundary_cycle;

Point2 centre(const std::array<Point2, 4>& x) {
  return {0.25 * (x[0][0] + x[1][0] + x[2][0] + x[3][0]), 0.25 * (x[0][1] + x[1][1] + x[2][1] + x[3][1])};
}
double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// The point quantities the remap carries (solver_state.hpp).
constexpr int n_fields = internal::n_point_fields;
using Fields = std::array<double, n_fields>;

Fields pack(const mat::PointState& s, const std::array<double, 4>& sigma) {
  Fields f;
  internal::pack_point(s, sigma, f.data());
  return f;
}

void unpack(const Fields& f, mat::PointState& s, std::array<double, 4>& sigma) { internal::unpack_point(f.data(), s, sigma); }

// The smoothing's relaxation and the cap of one move (× the thinnest
// adjacent element): the swept regions then stay inside the subcells they
// leave, which the first-order remap assumes.
constexpr double relaxation = 0.5;
constexpr double max_move_of_thickness = 0.3;
constexpr int move_halvings = 3;

}  // namespace

double element_thickness(const std::array<Point2, 4>& x) {
  const std::array<Point2, 4> cycle = q1_boundary_cycle(x);
  double longest = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Point2& a = cycle[i];
    const Point2& b = cycle[(i + 1) % 4];
    longest = std::max(longest, std::hypot(b[0] - a[0], b[1] - a[1]));
  }
  return longest > 0.0 ? std::abs(polygon_volume(cycle.data(), 4, false)) / longest : 0.0;
}

double shape_quality(const std::array<Point2, 4>& x) {
  const std::array<Point2, 4> cycle = q1_boundary_cycle(x);
  const double orientation = polygon_volume(cycle.data(), 4, false) >= 0.0 ? 1.0 : -1.0;
  double corner = std::numeric_limits<double>::max(), longest2 = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Point2& v = cycle[i];
    const Point2& n = cycle[(i + 1) % 4];
    const Point2& p = cycle[(i + 3) % 4];
    corner = std::min(corner, orientation * cross(v, n, p));
    longest2 = std::max(longest2, (n[0] - v[0]) * (n[0] - v[0]) + (n[1] - v[1]) * (n[1] - v[1]));
  }
  return longest2 > 0.0 ? corner / longest2 : 0.0;
}

// ---- the solver's rezone ------------------------------------------------------

std::array<Point2, 4> ExplicitSolver::Impl::element_points(std::size_t e, const NodeVectors& pos) const {
  return {pos[conn[e][0]], pos[conn[e][1]], pos[conn[e][2]], pos[conn[e][3]]};
}

/// 1.–2. The nodes that move and where to: x_new, the moved flags; returns the moves.
long long ExplicitSolver::Impl::smooth_nodes(NodeVectors& x_new, std::vector<char>& moved) {
  std::vector<char> boundary(n_nodes, 0), candidate(n_nodes, 0);
  bool any = false;
  for (std::size_t e = 0; e < n_el; ++e) {
    if (eroded[e]) continue;
    for (int ed = 0; ed < 4; ++ed) {
      const long nb = el_edge_neighbor[e][ed];
      if (nb < 0 || eroded[static_cast<std::size_t>(nb)])
        boundary[conn[e][internal::q1_edges[ed][0]]] = boundary[conn[e][internal::q1_edges[ed][1]]] = 1;
    }
  }
  for (std::size_t e = 0; e < n_el; ++e)
    if (!eroded[e] && shape_quality(element_points(e, x)) < problem.options.rezone_quality)
      for (unsigned n : conn[e])
        if (!boundary[n] && !fixed[n][0] && !fixed[n][1] && !orphan[n]) candidate[n] = 1, any = true;
  if (!any) return 0;

  x_new = x;
  moved.assign(n_nodes, 0);
  long long moves = 0;
  // The worst quality and the smallest det J of node n's live elements at x_new.
  auto worst_around = [&](std::size_t n, double& min_det) {
    double worst = std::numeric_limits<double>::max();
    min_det = std::numeric_limits<double>::max();
    for (unsigned k = adj_start[n]; k < adj_start[n + 1]; ++k) {
      const std::size_t e = adj_item[k] / 4;
      if (eroded[e]) continue;
      double ex[4], ey[4];
      gather(e, x_new, ex, ey);
      min_det = std::min(min_det, internal::min_det_j(ex, ey));
      worst = std::min(worst, shape_quality(element_points(e, x_new)));
    }
    return worst;
  };
  for (std::size_t n = 0; n < n_nodes; ++n) {
    if (!candidate[n]) continue;
    double sx = 0.0, sy = 0.0, t_min = std::numeric_limits<double>::max();
    int count = 0;
    for (unsigned k = adj_start[n]; k < adj_start[n + 1]; ++k) {
      const std::size_t e = adj_item[k] / 4;
      const int local = static_cast<int>(adj_item[k] % 4);
      if (eroded[e]) continue;
      for (int nb : {internal::q1_next_vertex[local], internal::q1_prev_vertex[local]}) {
        sx += x_new[conn[e][nb]][0];
        sy += x_new[conn[e][nb]][1];
        ++count;
      }
      t_min = std::min(t_min, element_thickness(element_points(e, x_new)));
    }
    if (count == 0) continue;
    double dx = relaxation * (sx / count - x_new[n][0]), dy = relaxation * (sy / count - x_new[n][1]);
    const double length = std::hypot(dx, dy), cap = max_move_of_thickness * t_min;
    if (!(length > 0.0)) continue;
    if (length > cap) dx *= cap / length, dy *= cap / length;
    double det_before;
    const double worst_before = worst_around(n, det_before);
    const Point2 start = x_new[n];
    for (int h = 0; h <= move_halvings; ++h, dx *= 0.5, dy *= 0.5) {
      x_new[n] = {start[0] + dx, start[1] + dy};
      double det_after;
      const double worst_after = worst_around(n, det_after);
      if (det_after > 0.0 && worst_after >= worst_before) {
        moved[n] = 1;
        ++moves;
        rezone_totals.max_move = std::max(rezone_totals.max_move, std::hypot(dx, dy));
        break;
      }
      x_new[n] = start;
    }
  }
  return moves;
}

/// The velocity a dual-cell flux across the face inside element e between
/// the subcells of its vertices ka and kb carries: the Q1 field at the face's
/// middle (central, second order), limited to the range of the two nodes'
/// velocities, so that the remap makes no new extremum.
Point2 ExplicitSolver::Impl::face_velocity(std::size_t e, int ka, int kb) const {
  const double xi = 0.25 * (internal::node_xi[ka] + internal::node_xi[kb]);
  const double eta = 0.25 * (internal::node_eta[ka] + internal::node_eta[kb]);
  Point2 vf{0.0, 0.0};
  for (int k = 0; k < 4; ++k) {
    const double N = 0.25 * (1 + internal::node_xi[k] * xi) * (1 + internal::node_eta[k] * eta);
    vf[0] += N * v[conn[e][k]][0];
    vf[1] += N * v[conn[e][k]][1];
  }
  const auto& va = v[conn[e][ka]];
  const auto& vb = v[conn[e][kb]];
  for (int c = 0; c < 2; ++c) vf[c] = std::clamp(vf[c], std::min(va[c], vb[c]), std::max(va[c], vb[c]));
  return vf;
}

void ExplicitSolver::Impl::rezone(double& dt_stable) {
  NodeVectors x_new;
  std::vector<char> moved;
  const long long moves = smooth_nodes(x_new, moved);
  if (moves == 0) return;

  // The elements with a moved node, and their slots in the flux arrays.
  std::vector<long> slot(n_el, -1);
  std::vector<std::size_t> affected;
  for (std::size_t e = 0; e < n_el; ++e) {
    if (eroded[e]) continue;
    for (unsigned n : conn[e])
      if (moved[n]) {
        slot[e] = static_cast<long>(affected.size());
        affected.push_back(e);
        break;
      }
  }
  const std::size_t na = affected.size();
  std::vector<std::array<double, 4>> d_mass(na, {0.0, 0.0, 0.0, 0.0});
  std::vector<double> density(na);
  std::vector<std::array<Fields, 4>> phi(na), d_phi(na);
  std::vector<double> d_heat(na, 0.0);
  std::vector<std::array<Point2, 4>> x_old_el(na), x_new_el(na);
  for (std::size_t i = 0; i < na; ++i) {
    const std::size_t e = affected[i];
    x_old_el[i] = element_points(e, x);
    x_new_el[i] = element_points(e, x_new);
    density[i] = el_mass[e] / std::abs(polygon_volume(q1_boundary_cycle(x_old_el[i]).data(), 4, axi));
    for (int q = 0; q < 4; ++q) {
      phi[i][q] = pack(state[4 * e + q], sigma[4 * e + q]);
      d_phi[i][q].fill(0.0);
    }
  }
  // The nodes' dual-cell mass and momentum fluxes (the faces inside an element).
  std::vector<double> d_node_mass(n_nodes, 0.0);
  NodeVectors d_node_momentum(n_nodes, {0.0, 0.0});
  // ΔV (> 0) from the donor subcell (slot i_d, point q_d) to the receiver's;
  // across a face inside an element, the velocity the mass carries is v_face
  // (unused across an edge between elements: both subcells are one node's).
  auto transfer = [&](std::size_t i_r, int q_r, std::size_t i_d, int q_d, double dV, const Point2& v_face) {
    const std::size_t e_d = affected[i_d], e_r = affected[i_r];
    const double dm = density[i_d] * dV;
    d_mass[i_r][q_r] += dm;
    d_mass[i_d][q_d] -= dm;
    for (int f = 0; f < n_fields; ++f) {
      d_phi[i_r][q_r][f] += dm * phi[i_d][q_d][f];
      d_phi[i_d][q_d][f] -= dm * phi[i_d][q_d][f];
    }
    if (e_r != e_d) {
      const double dh = dm * el_heat[e_d] / el_mass[e_d];
      d_heat[i_r] += dh;
      d_heat[i_d] -= dh;
    } else {  // a face inside the element: from the donor node's dual cell into the receiver's
      const unsigned nr = conn[e_r][q_r], nd = conn[e_d][q_d];
      d_node_mass[nr] += dm;
      d_node_mass[nd] -= dm;
      for (int c = 0; c < 2; ++c) {
        d_node_momentum[nr][c] += dm * v_face[c];
        d_node_momentum[nd][c] -= dm * v_face[c];
      }
    }
  };
  // The face p → q moved to p_to → q_to between (slot a, point qa), which lies on
  // its left when left_is_a, and (slot b, point qb).
  auto face = [&](const Point2& p, const Point2& q, const Point2& p_to, const Point2& q_to, bool left_is_a,
                  std::size_t ia, int qa, std::size_t ib, int qb, const Point2& v_face) {
    const double gained_by_left = swept_volume(p, q, p_to, q_to, axi);
    const double gained_by_a = left_is_a ? gained_by_left : -gained_by_left;
    if (gained_by_a > 0.0) transfer(ia, qa, ib, qb, gained_by_a, v_face);
    else if (gained_by_a < 0.0) transfer(ib, qb, ia, qa, -gained_by_a, v_face);
  };
  for (std::size_t i = 0; i < na; ++i) {
    const std::size_t e = affected[i];
    const auto& xo = x_old_el[i];
    const auto& xn = x_new_el[i];
    const Point2 co = centre(xo), cn = centre(xn);
    for (const auto& f : internal::q1_inner_faces) {
      const Point2 mo = midpoint(xo[f[0]], xo[f[1]]), mn = midpoint(xn[f[0]], xn[f[1]]);
      const Point2 vf = face_velocity(e, f[0], f[1]);
      face(co, mo, cn, mn, cross(co, mo, xo[f[0]]) > 0.0, i, f[0], i, f[1], vf);
    }
    for (int ed = 0; ed < 4; ++ed) {
      const long nb = el_edge_neighbor[e][ed];
      if (nb < 0 || eroded[static_cast<std::size_t>(nb)]) continue;  // a boundary edge: its nodes stay
      const auto n = static_cast<std::size_t>(nb);
      if (slot[n] < 0 || n < e) continue;  // unmoved, or counted from n
      const auto j = static_cast<std::size_t>(slot[n]);
      const int ka = internal::q1_edges[ed][0], kb = internal::q1_edges[ed][1];
      const Point2 mo = midpoint(xo[ka], xo[kb]), mn = midpoint(xn[ka], xn[kb]);
      for (int s = 0; s < 2; ++s) {  // the half edge at vertex k joins the subcells there
        const int k = s == 0 ? ka : kb, kn = el_edge_neighbor_local[e][ed][s];
        face(xo[k], mo, xn[k], mn, cross(xo[k], mo, co) > 0.0, i, k, j, kn, Point2{0.0, 0.0});
      }
    }
  }
  for (std::size_t i = 0; i < na; ++i)
    for (int q = 0; q < 4; ++q)
      if (!(qp_mass[4 * affected[i] + q] + d_mass[i][q] > 0.0)) return;  // a subcell emptied: no rezone

  // 3. Commit the point states and the masses.
  double ke_before = 0.0, ke_after = 0.0, ei_before = 0.0, ei_after = 0.0;
  double shear_before = 0.0, shear_after = 0.0;
  // The elastic shear energy m s:s/(4 G ρ) of a point: what mixing the
  // deviatoric stresses of two points lowers (Σ m e_int keeps it as heat).
  auto density_of = [&](std::size_t e) { return density[static_cast<std::size_t>(slot[e])]; };
  auto shear_energy = [&](std::size_t e, double m, const mat::Mat3& dev) {
    const double G = problem.bodies[el_body[e]].material.shear_modulus;
    return G > 0.0 ? m * (dev.array() * dev.array()).sum() / (4.0 * G * density_of(e)) : 0.0;
  };
  std::vector<char> touched(n_nodes, 0);
  for (std::size_t i = 0; i < na; ++i) {
    const std::size_t e = affected[i];
    double m_el = 0.0;
    for (int q = 0; q < 4; ++q) {
      const std::size_t p = 4 * e + q;
      ei_before += qp_mass[p] * state[p].e_int;
      const double m_new = qp_mass[p] + d_mass[i][q];
      Fields f;
      for (int k = 0; k < n_fields; ++k) f[k] = (qp_mass[p] * phi[i][q][k] + d_phi[i][q][k]) / m_new;
      shear_before += shear_energy(e, qp_mass[p], state[p].s);
      unpack(f, state[p], sigma[p]);
      shear_after += shear_energy(e, m_new, state[p].s);
      qp_mass[p] = m_new;
      ei_after += m_new * state[p].e_int;
      m_el += m_new;
      for (int k = 0; k < 4; ++k) el_node_mass[e][k] += d_mass[i][q] * q1.N[q][k];
    }
    el_mass[e] = m_el;
    el_heat[e] += d_heat[i];
    for (unsigned n : conn[e]) touched[n] = 1;
  }

  // 4. The nodes: masses, velocities, one uniform momentum shift per body.
  std::array<std::array<double, 2>, 2> p_old{}, p_new{}, m_new{};
  NodeVectors v_new = v;
  std::vector<double> mass_new = mass;
  for (std::size_t n = 0; n < n_nodes; ++n) {
    if (!touched[n] || orphan[n]) continue;
    double m = 0.0;
    for (unsigned k = adj_start[n]; k < adj_start[n + 1]; ++k) {
      const std::size_t e = adj_item[k] / 4;
      if (!eroded[e]) m += el_node_mass[e][adj_item[k] % 4];
    }
    mass_new[n] = m;
    const int b = node_body[n];
    for (int c = 0; c < 2; ++c) {
      if (fixed[n][c]) continue;
      v_new[n][c] = (mass[n] * v[n][c] + d_node_momentum[n][c]) / (mass[n] + d_node_mass[n]);
      p_old[b][c] += mass[n] * v[n][c];
      p_new[b][c] += m * v_new[n][c];
      m_new[b][c] += m;
    }
  }
  for (std::size_t n = 0; n < n_nodes; ++n) {
    if (!touched[n] || orphan[n]) continue;
    const int b = node_body[n];
    for (int c = 0; c < 2; ++c)
      if (!fixed[n][c] && m_new[b][c] > 0.0) v_new[n][c] += (p_old[b][c] - p_new[b][c]) / m_new[b][c];
    ke_before += 0.5 * mass[n] * (v[n][0] * v[n][0] + v[n][1] * v[n][1]);
    ke_after += 0.5 * mass_new[n] * (v_new[n][0] * v_new[n][0] + v_new[n][1] * v_new[n][1]);
    mass[n] = mass_new[n];
    v[n] = v_new[n];
    if (moved[n]) x[n] = x_new[n];
  }

  // 5. Forces and accelerations at the new positions.
  for (std::size_t e : affected) stress_forces(e);
  for (std::size_t n = 0; n < n_nodes; ++n) {
    if (!touched[n] || orphan[n]) continue;
    f_int[n] = gathered_force(n);
    for (int c = 0; c < 2; ++c) a[n][c] = fixed[n][c] ? 0.0 : (f_con[n][c] - f_int[n][c]) / mass[n];
  }
  dt_stable = *std::min_element(el_dt.begin(), el_dt.end());

  ++rezone_totals.passes;
  rezone_totals.node_moves += moves;
  rezone_totals.kinetic_change += ke_after - ke_before;
  rezone_totals.internal_change += ei_after - ei_before;
  rezone_totals.shear_elastic_change += shear_after - shear_before;
}

long long ExplicitSolver::rezone_now() {
  const long long before = impl_->rezone_totals.node_moves;
  double dt_stable = *std::min_element(impl_->el_dt.begin(), impl_->el_dt.end());
  impl_->rezone(dt_stable);
  impl_->choose_next_step(dt_stable);
  return impl_->rezone_totals.node_moves - before;
}

RezoneSummary ExplicitSolver::rezone_summary() const { return impl_->rezone_totals; }

}  // namespace cs::fem
