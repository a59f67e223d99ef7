// Contact between the two bodies: the contact surfaces (from the mesh, and
// rebuilt after erosion), frictionless penalty node-to-segment contact in two
// passes, and mixed-mode cohesive bonds.
//
// Each pass takes one body's surface nodes as slaves against the other's
// segments (pass 1: particle nodes on substrate segments; pass 2 the other
// way, [fem.experimental] two_pass). A node behind a segment by g < 0 is pushed out by
// f = −ε g A along the segment's normal, ε = f_s K/h (the master's bulk
// modulus over its segment's initial length, f_s = [fem] contact_penalty;
// Belytschko, Liu & Moran 2000, §10.3; LS-DYNA's SOFT = 0), A the node's
// tributary area; the reaction goes to the segment's nodes by the linear
// shape functions. Which segment (or, in the wedge behind a concave vertex,
// which vertex) is the search's answer (contact_search.cpp). The spring's
// energy ½ ε g² A is the ledger's "contact". That force is its gradient with
// A held fixed; A moves with the node's surface neighbours (and, in RZ, with
// its radius), so over a contact whose surface stretches the spring gives
// back more than it took (RZ, r = 12, 500 m/s, no erosion: +0.25 % of E0,
// about three times the rebound energy COR² E0;
// FemEnergy.ConservativePenaltyDoesNoNetWorkOverTheContact). With
// [fem.experimental] conservative_penalty the force also carries −½ ε g² ∂A/∂x on the node
// and its surface neighbours (area_gradient_forces), and is the exact gradient.
// With cohesion, a particle node that touched carries a bond
// (cs/mat/cohesive_law.hpp, the deck's law). Under pressure it is welded
// where it touches: anchored at the material point ξ of the substrate face
// it penetrates, so no shear opening builds up in compression. Once in
// front of the substrate its normal opening is the gap g to the nearest
// face, its tangential opening δt = (x − X_anchor)·t its slide from the
// anchor along the anchor face's tangent t (both move with the material, so
// a rigid rotation opens nothing); it pulls with −A (Tn n + Tt t), the
// reactions go to the faces' nodes by ξ. The work against it is booked from
// the law's energy (a state function of the openings and δmax) times the
// node's tributary area A, step by step since A changes.
//
// Erosion: a bond whose node is orphaned, or whose anchor face is no longer
// substrate surface, is booked as broken, with the work done on it so far,
// not passed to the faces newly exposed. An eroded element has
// failed (its strain passed the erosion limit), and the faces it exposes
// were never pressed onto the other body, so no weld formed on them; a
// passed bond would be a bond without a weld.
#include "solver_state.hpp"

#include "q1_element.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace cs::fem {

using internal::edge_key;
using internal::q1_edges;
using internal::two_pi;

void ExplicitSolver::Impl::setup_contact() {
  const internal::FlatMesh& m = mesh_io.mesh();
  internal::ContactState& C = contact;
  // The segments' lengths now: the initial ones, or a new mesh's (remesh.cpp).
  for (int b = 0; b < 2; ++b) {
    C.segments[b] = m.segments[b];
    C.segment_h0[b].clear(), C.surface_nodes[b].clear();
    std::vector<char> on(n_nodes, 0);
    for (const auto& s : C.segments[b]) {
      on[s[0]] = on[s[1]] = 1;
      C.segment_h0[b].push_back(std::hypot(x[s[1]][0] - x[s[0]][0], x[s[1]][1] - x[s[0]][1]));
    }
    for (std::size_t i = 0; i < n_nodes; ++i)
      if (on[i]) C.surface_nodes[b].push_back(static_cast<unsigned>(i));
    C.bulk_modulus[b] = problem.bodies[b].material.bulk_modulus();
  }
  // The outer edges that are not contact surface: edges of one element only.
  std::map<std::pair<unsigned, unsigned>, int> count;
  C.outer_edges.clear();
  for (const auto& c : conn)
    for (const auto& ed : q1_edges) ++count[edge_key(c[ed[0]], c[ed[1]])];
  std::set<std::pair<unsigned, unsigned>> on_contact;
  for (int b = 0; b < 2; ++b)
    for (const auto& sg : C.segments[b]) on_contact.insert(edge_key(sg[0], sg[1]));
  for (const auto& [key, k] : count)
    if (k == 1 && !on_contact.count(key)) C.outer_edges.insert(key);
  C.bonds.assign(n_nodes, internal::Bond{});
  for (int pass = 0; pass < 2; ++pass) {
    C.penetrating[pass].assign(n_nodes, 0);
    C.pen_offset[pass].assign(n_nodes, 0.0);
    C.pen_last[pass].assign(n_nodes, 0.0);
    C.fresh_segment[pass].assign(C.segments[pass].size(), 0);
  }
  C.fresh_node.assign(n_nodes, 0);
  index_vertices();  // contact_search.cpp
}

// 4. Contact: penalty node-to-segment, both bodies as slave in turn.
void ExplicitSolver::Impl::contact_forces() {
  internal::ContactState& C = contact;
  work.contact += 0.5 * contact_force_dot_displacement();  // the last step's forces over Δx
  for (auto& f : f_con) f = {0.0, 0.0};
  C.energy = 0.0;
  C.n_compression = 0;
  C.bonded_length = 0.0;
  C.bonded_area = 0.0;
  const mat::CohesiveLaw& law = cohesive_law();
  if (C.segments[0].empty() || C.segments[1].empty()) return;
  // Tributary areas (half of the adjacent segments, × 2πr in axisymmetry).
  std::array<std::vector<double>, 2> area, length;
  for (int b = 0; b < 2; ++b) {
    area[b].assign(n_nodes, 0.0);  // indexed by node; only surface nodes non-zero
    length[b].assign(n_nodes, 0.0);
    for (const auto& s : C.segments[b]) {
      const double len = std::hypot(x[s[1]][0] - x[s[0]][0], x[s[1]][1] - x[s[0]][1]);
      for (unsigned n : s) {
        area[b][n] += 0.5 * len * (axi ? two_pi * std::max(x[n][0], 0.25 * len) : 1.0);
        length[b][n] += 0.5 * len;
      }
    }
  }
  const int passes = problem.options.two_pass ? 2 : 1;
  const bool conservative = problem.options.conservative_penalty;
  std::vector<double> spring_energy_density;  // ½ ε g² per slave node (per unit area)
  for (int pass = 0; pass < passes; ++pass) {
    const int slave = pass == 0 ? 0 : 1, master = 1 - slave;
    const double K = C.bulk_modulus[master];
    if (conservative) spring_energy_density.assign(n_nodes, 0.0);
    if (observer) observer->begin_pass(pass, n_nodes);
    for (std::size_t si = 0; si < C.surface_nodes[slave].size(); ++si) {
      const unsigned n = C.surface_nodes[slave][si];
      if (orphan[n]) continue;
      const internal::SegmentHit hit = nearest_segment(master, x[n][0], x[n][1]);
      internal::Bond* bond = (pass == 0 && problem.cohesion) ? &C.bonds[n] : nullptr;
      char& was_in = C.penetrating[pass][n];
      double& offset = C.pen_offset[pass][n];
      if (hit.segment < 0) {
        if (bond) break_bond(n);  // slid off
        continue;  // was_in and offset kept: off a segment's end for a step, not out
      }
      const auto best = static_cast<std::size_t>(hit.segment);
      const double best_g = hit.gap;
      const auto& s = C.segments[master][best];
      const double A = area[slave][n];
      // With erosion, a pair whose penalised penetration deepens in one step
      // by more than any approach explains, 0.1 h (|v| Δt < 0.1 h at the
      // Courant limit and 1000 m/s) and twice the node's normal displacement
      // towards the face, Δt (v_node − v_face)·(−n) at v^{n+½}, was found
      // with an overlap: it is forgiven as an offset that shrinks as the
      // overlap does (LS-DYNA *CONTACT IGNORE = 1). So is all the overlap of
      // a pair on a face (or of a node) exposed by the last erosion. Such
      // jumps come where the jet folds: a node that was outside, or behind a
      // shallower face, finds itself 0.22–0.25 h behind a face (FEM, RZ,
      // r = 12, 700 and 1000 m/s). A full penalty stored ½ ε g² A that no
      // work paid for: 3 % and 40 % of E0 at once, and before this rule
      // covered the node behind a shallower face, a run reported COR 0.076
      // with an energy error of 5e7 (results/agreement.md).
      double g_pen = best_g;
      double& last = C.pen_last[pass][n];
      if (best_g < 0.0 && (problem.options.erosion || problem.options.remesh)) {
        const bool fresh = C.fresh_pending && (C.fresh_node[n] || C.fresh_segment[master][best]);
        if (!was_in) offset = fresh ? best_g : 0.0;
        const double xi = hit.xi;
        const double vx = v[n][0] - (1.0 - xi) * v[s[0]][0] - xi * v[s[1]][0];
        const double vy = v[n][1] - (1.0 - xi) * v[s[0]][1] - xi * v[s[1]][1];
        const double reach = std::max(0.1 * C.segment_h0[master][best],
                                      2.0 * std::max(0.0, -(vx * hit.nx + vy * hit.ny)) * clock.dt);
        offset = std::max(offset, best_g);  // never more than the overlap now
        if (last - (best_g - offset) > reach) offset = best_g - last;
        g_pen = best_g - offset;
      }
      was_in = best_g < 0.0 ? 1 : 0;
      // The depth to measure the next step's deepening from: this one's, or
      // while in front (or taken as outside, the side of a thin part it
      // may be behind for a step) the last one less the clearance.
      last = best_g < 0.0 ? std::min(g_pen, 0.0) : std::min(0.0, last + best_g);
      if (best_g >= 0.0) offset = 0.0;
      double fn = 0.0;  // force on the slave along +n
      if (best_g < 0.0) {
        if (g_pen < 0.0) {
          const double eps = problem.options.contact_penalty * K / hit.penalty_length;
          fn = -eps * g_pen * A;
          C.energy += 0.5 * eps * g_pen * g_pen * A;
          if (observer)
            observer->pair(pass, {n, hit.at_vertex, s[0], s[1], hit.xi, fn, hit.nx, hit.ny,
                                  0.5 * eps * g_pen * g_pen * A, g_pen, hit.penalty_length});
          if (conservative) spring_energy_density[n] = 0.5 * eps * g_pen * g_pen;
        }
        if (bond && !bond->state.broken) {  // welded here, under pressure
          bond->created = true;
          bond->anchor_face = {s[0], s[1]};
          bond->anchor_xi = hit.xi;
          const double e = law.energy(best_g, 0.0, bond->state);
          C.cohesive_work += A * (e - bond->last_energy);
          bond->last_energy = e;
        }
      } else if (bond && bond->created && !bond->state.broken) {
        const auto [p0, p1] = bond->anchor_face;
        const double xi = bond->anchor_xi;
        double slide = 0.0, tx = 0.0, ty = 0.0;  // along the anchor face's t
        if (law.shear_weight() > 0.0) {
          const double len = std::hypot(x[p1][0] - x[p0][0], x[p1][1] - x[p0][1]);
          tx = (x[p1][0] - x[p0][0]) / len;
          ty = (x[p1][1] - x[p0][1]) / len;
          slide = (x[n][0] - (1.0 - xi) * x[p0][0] - xi * x[p1][0]) * tx +
                  (x[n][1] - (1.0 - xi) * x[p0][1] - xi * x[p1][1]) * ty;
        }
        const mat::CohesiveTraction T = law.traction(best_g, slide, bond->state);
        fn = -T.normal * A;
        if (const double ft = -T.tangential * A; ft != 0.0) {  // shear pull, reaction at the anchor
          f_con[n][0] += ft * tx;
          f_con[n][1] += ft * ty;
          f_con[p0][0] -= (1.0 - xi) * ft * tx;
          f_con[p0][1] -= (1.0 - xi) * ft * ty;
          f_con[p1][0] -= xi * ft * tx;
          f_con[p1][1] -= xi * ft * ty;
        }
        const double e = law.energy(best_g, slide, bond->state);
        C.cohesive_work += A * (e - bond->last_energy);
        bond->last_energy = e;
      }
      if (bond && bond->created && !bond->state.broken) {
        C.bonded_length += length[slave][n];
        C.bonded_area += A;
      }
      // Only a force makes contact: a forgiven overlap alone holds nothing.
      if (fn == 0.0) continue;
      if (fn > 0.0) ++C.n_compression;  // the penalty pushes; a bond pulls (fn < 0)
      const double fx = fn * hit.nx, fy = fn * hit.ny;
      f_con[n][0] += fx;
      f_con[n][1] += fy;
      f_con[s[0]][0] -= (1.0 - hit.xi) * fx;
      f_con[s[0]][1] -= (1.0 - hit.xi) * fy;
      f_con[s[1]][0] -= hit.xi * fx;
      f_con[s[1]][1] -= hit.xi * fy;
    }
    if (conservative) area_gradient_forces(slave, spring_energy_density);
    if (observer) observer->end_pass({pass, &x, &clock.x_save, clock.t, C.fresh_pending});
  }
  work.contact += 0.5 * contact_force_dot_displacement();  // and this step's
  if (C.fresh_pending) {
    C.fresh_pending = false;
    std::fill(C.fresh_node.begin(), C.fresh_node.end(), 0);
  }
}

/// f_con · (x^{n+1} − x^n) over the surface nodes, the ones contact forces act
/// on, summed in list order (the same bits for any thread count). Called with
/// the forces before and after the update, it gives the trapezoid rule's two
/// halves of the contact forces' work over the step. A node an erosion has
/// just taken off the surfaces drops its last force's half: an orphan has not
/// moved, and one left only on an outer edge (the axis) is rare.
double ExplicitSolver::Impl::contact_force_dot_displacement() const {
  double w = 0.0;
  for (const auto& nodes : contact.surface_nodes)
    for (unsigned i : nodes)
      w += f_con[i][0] * (x[i][0] - clock.x_save[i][0]) + f_con[i][1] * (x[i][1] - clock.x_save[i][1]);
  return w;
}

/// The rest of the penalty's gradient: −e_n ∂A_n/∂x for each slave node n
/// with a loaded spring (e_n = ½ ε g², its energy per unit area), A_n =
/// Σ over its two surface segments of ½ L × (2π max(r_n, L/4) in RZ, else 1),
/// exactly as contact_forces() sums it. ∂L/∂x_q = u = −∂L/∂x_p along a
/// segment p → q; in RZ the node's own radius enters too. In plane strain the
/// terms sum to zero (A does not change under a translation), so momentum is
/// kept; in RZ the axial momentum is.
void ExplicitSolver::Impl::area_gradient_forces(int slave, const std::vector<double>& energy_density) {
  for (const auto& s : contact.segments[slave]) {
    const unsigned p = s[0], q = s[1];
    const double ux = x[q][0] - x[p][0], uy = x[q][1] - x[p][1];
    const double len = std::hypot(ux, uy);
    if (len <= 0.0) continue;
    const double tx = ux / len, ty = uy / len;
    for (unsigned n : s) {
      const double e = energy_density[n];
      if (e == 0.0) continue;
      // This segment's share of A_n is T = ½ L w: dT/dL along ±t, and dT/dr_n.
      double dT_dL = 0.5, dT_dr = 0.0;
      if (axi) {
        if (x[n][0] >= 0.25 * len) {
          dT_dL = 0.5 * two_pi * x[n][0];  // T = π L r_n
          dT_dr = 0.5 * two_pi * len;
        } else {
          dT_dL = 0.25 * two_pi * len;  // T = π L² / 4
        }
      }
      f_con[q][0] -= e * dT_dL * tx;
      f_con[q][1] -= e * dT_dL * ty;
      f_con[p][0] += e * dT_dL * tx;
      f_con[p][1] += e * dT_dL * ty;
      f_con[n][0] -= e * dT_dr;
    }
  }
}

/// After erosion the contact surfaces are the edges that belong to exactly
/// one remaining element of a body (the newly exposed faces join, eroded
/// ones leave), except the outer edges of the initial mesh that were not
/// contact surface (base, sides, axis). Each face is oriented out of its
/// element by the element's turning sense (outward_edge, cs/fem/erosion.hpp),
/// not by its centroid, which a re-entrant jet-root element can put outside.
void ExplicitSolver::Impl::rebuild_surfaces() {
  internal::ContactState& C = contact;
  const internal::FlatMesh& mesh = mesh_io.mesh();
  std::vector<char> was_surface(n_nodes, 0);
  for (int b = 0; b < 2; ++b)
    for (unsigned nd : C.surface_nodes[b]) was_surface[nd] = 1;
  for (int b = 0; b < 2; ++b) {
    std::set<std::pair<unsigned, unsigned>> old_segments;
    for (const auto& sg : C.segments[b]) old_segments.insert(edge_key(sg[0], sg[1]));
    C.fresh_segment[b].clear();
    // Per edge: how many live elements of the body share it, and its nodes
    // in the order that points its normal out of (the last) one of them.
    std::map<std::pair<unsigned, unsigned>, std::pair<int, std::array<unsigned, 2>>> count;
    for (std::size_t e = 0; e < n_el; ++e) {
      if (eroded[e] || el_body[e] != b) continue;
      std::array<std::array<double, 2>, 4> x0;
      for (int k = 0; k < 4; ++k) x0[k] = mesh.x[conn[e][k]];
      for (int k = 0; k < 4; ++k) {
        const std::array<int, 2> ab = outward_edge(x0, k);
        auto& c = count[edge_key(conn[e][ab[0]], conn[e][ab[1]])];
        ++c.first;
        c.second = {conn[e][ab[0]], conn[e][ab[1]]};
      }
    }
    C.segments[b].clear();
    C.segment_h0[b].clear();
    std::vector<char> on(n_nodes, 0);
    for (const auto& [key, c] : count) {
      if (c.first != 1 || C.outer_edges.count(key)) continue;
      const auto [p, q] = c.second;
      C.segments[b].push_back({p, q});
      // The edge's length in the initial mesh, as for the first surfaces: not
      // its length now, which a jet stretches to 4 × and a crushed element
      // shrinks to a tenth; a penalty length that jumps with each rebuild
      // made the springs' stiffness jump with it (results/README.md item 19).
      C.segment_h0[b].push_back(std::hypot(mesh.x[q][0] - mesh.x[p][0], mesh.x[q][1] - mesh.x[p][1]));
      C.fresh_segment[b].push_back(old_segments.count(key) ? 0 : 1);
      on[p] = on[q] = 1;
    }
    C.surface_nodes[b].clear();
    for (std::size_t i = 0; i < n_nodes; ++i)
      if (on[i]) {
        C.surface_nodes[b].push_back(static_cast<unsigned>(i));
        C.fresh_node[i] = was_surface[i] ? 0 : 1;
      }
  }
  C.fresh_pending = true;
  index_vertices();
  break_bonds_on_lost_faces();
}

// The work done on the bond so far stays booked (now dissipated); the rest
// of its separation work is not: no force did it.
void ExplicitSolver::Impl::break_bond(unsigned n) {
  internal::Bond& b = contact.bonds[n];
  if (b.created) b.state.broken = true;
}

void ExplicitSolver::Impl::break_bonds_on_lost_faces() {
  std::set<std::pair<unsigned, unsigned>> faces;
  for (const auto& sg : contact.segments[1]) faces.insert(edge_key(sg[0], sg[1]));
  for (unsigned n : contact.surface_nodes[0]) {
    const internal::Bond& b = contact.bonds[n];
    if (b.created && !b.state.broken && !faces.count(edge_key(b.anchor_face[0], b.anchor_face[1])))
      break_bond(n);
  }
}

// ---- the contact state as the outcome layer reads it ------------------------

std::size_t ExplicitSolver::pairs_in_compression() const { return impl_->contact.n_compression; }
double ExplicitSolver::bonded_length() const { return impl_->contact.bonded_length; }
double ExplicitSolver::bonded_area() const { return impl_->contact.bonded_area; }
std::size_t ExplicitSolver::intact_bonds() const {
  std::size_t k = 0;
  for (const auto& b : impl_->contact.bonds) k += (b.created && !b.state.broken) ? 1 : 0;
  return k;
}
std::size_t ExplicitSolver::broken_bonds() const {
  std::size_t k = 0;
  for (const auto& b : impl_->contact.bonds) k += (b.created && b.state.broken) ? 1 : 0;
  return k;
}

}  // namespace cs::fem
