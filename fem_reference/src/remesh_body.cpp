// One remesh of one body (remesh.cpp says when and how): the region to
// remesh, its size field, gmsh's mesh of it, the transfer of its state, and
// the solver's arrays rebuilt on the new mesh.
//
// The region (remesh_region, remesh.cpp) is a patch round the body's poor
// elements: the rest keeps its mesh, so its waves are not smeared by a
// transfer and the substrate's graded far field is not meshed again. The
// patch's edges inside the body keep their nodes, which the elements
// outside share. Where the patch cannot be meshed (more than one boundary
// loop, or gmsh could pair its triangles only by splitting its edges) the
// whole body is.
#include "solver_state.hpp"

#include "cs/fem/field_transfer.hpp"
#include "cs/fem/quad_mesher.hpp"
#include "cs/fem/remesh_geometry.hpp"
#include "q1_element.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace cs::fem {

using internal::kind_axis;
using internal::kind_base;
using internal::kind_contact;
using internal::kind_side;
using internal::q1;

namespace {

// The point fields the transfer carries: the point's state (solver_state.hpp)
// and the element's heat of plastic and viscous work per unit mass (erosion
// books it, erosion.cpp).
constexpr int n_fields = internal::n_point_fields + 1;
constexpr int heat_field = internal::n_point_fields;

// The size field in a thin part: elements across its thickness, the
// smallest size as a share of the base size, and how fast the size grows
// away from it (per unit distance).
constexpr double kAcrossThin = 2.0;
constexpr double kMinSize = 0.25;
constexpr double kSizeGrading = 0.5;

// The most the kinetic-energy restoration scales the new nodes' velocities
// about their mean by.
constexpr double kMaxRestore = 0.1;

}  // namespace

void ExplicitSolver::Impl::remesh_body(int b, bool patch) {
  const auto wall0 = std::chrono::steady_clock::now();
  const Energies before = energies();
  const internal::FlatMesh old_mesh = mesh_io.mesh();  // reference positions, lists

  // ---- the region's old mesh in its own numbering, and the fields it carries
  const std::vector<std::size_t> elements = remesh_region(b, patch);
  std::vector<char> in_region(n_el, 0);
  for (std::size_t e : elements) in_region[e] = 1;
  std::vector<long> local(n_nodes, -1);
  RemapMesh from;
  std::vector<unsigned> from_global;
  for (std::size_t e : elements)
    for (unsigned nd : conn[e])
      if (local[nd] < 0) {
        local[nd] = static_cast<long>(from.x.size());
        from.x.push_back(x[nd]);
        from_global.push_back(nd);
      }
  RemapFields ff;
  ff.n_point = n_fields, ff.n_node = 4;
  ff.nonnegative.assign(n_fields, 0);
  for (int k : {5, 6, 7, heat_field}) ff.nonnegative[k] = 1;  // εp, T, D, heat
  ff.point.resize(4 * elements.size() * n_fields);
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const std::size_t e = elements[i];
    std::array<unsigned, 4> c{};
    for (int k = 0; k < 4; ++k) c[k] = static_cast<unsigned>(local[conn[e][k]]);
    from.cells.push_back(c);
    ff.cell_mass.push_back(el_mass[e]);
    for (int q = 0; q < 4; ++q) {
      ff.point_mass.push_back(qp_mass[4 * e + q]);
      double* f = &ff.point[(4 * i + q) * n_fields];
      internal::pack_point(state[4 * e + q], sigma[4 * e + q], f);
      f[heat_field] = el_heat[e] / el_mass[e];
    }
  }
  for (unsigned nd : from_global) ff.node.insert(ff.node.end(), {v[nd][0], v[nd][1], old_mesh.x[nd][0], old_mesh.x[nd][1]});

  // ---- the size field: the initial mesh's size at the point's reference
  // position, finer where the body is thin (a jet, a rim): at a boundary
  // point of local thickness t it is t / kAcrossThin, down to kMinSize of
  // the base size, growing away from there at kSizeGrading.
  const PointLocator locate_now(from, remesh_state.initial_size[b]);
  const PointLocator locate_initial(remesh_state.initial[b], remesh_state.initial_size[b]);
  auto base_size = [&](double px, double py) {
    std::size_t c = 0;
    std::array<double, 4> N{};
    double out;
    if (!locate_now.locate({px, py}, c, N, out)) return remesh_state.initial_size[b];
    Point2 X{0.0, 0.0};
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 2; ++d) X[d] += N[k] * ff.node[from.cells[c][k] * 4 + 2 + d];
    if (!locate_initial.locate(X, c, N, out)) return remesh_state.initial_size[b];
    return remesh_state.initial_cell_size[b][c];
  };
  std::vector<std::vector<unsigned>> loops = boundary_loops(conn, elements);
  if (loops.size() != 1)
    throw std::runtime_error("the " + std::string(b == 0 ? "particle" : "substrate") + "'s region has " +
                             std::to_string(loops.size()) + " boundary loops; a remesh needs one");
  std::vector<Point2> loop_x;
  for (unsigned nd : loops[0]) loop_x.push_back(x[nd]);
  const std::vector<double> thick = boundary_thickness(loop_x);
  std::vector<Point2> thin_at;
  std::vector<double> thin_size;
  for (std::size_t i = 0; i < loop_x.size(); ++i) {
    const double s0 = base_size(loop_x[i][0], loop_x[i][1]);
    if (thick[i] / kAcrossThin < s0)
      thin_at.push_back(loop_x[i]), thin_size.push_back(std::max(kMinSize * s0, thick[i] / kAcrossThin));
  }
  auto size = [&](double px, double py) {
    double s = base_size(px, py);
    for (std::size_t i = 0; i < thin_at.size(); ++i)
      s = std::min(s, thin_size[i] + kSizeGrading * std::hypot(px - thin_at[i][0], py - thin_at[i][1]));
    return s;
  };

  // ---- the new mesh of the region (a patch may not split its inner edges)
  const internal::RemeshSkeleton sk = remesh_skeleton(b, loops[0], size);
  if (const auto cross = first_crossing(sk.loop); cross[0] >= 0) {
    const Point2& p = sk.loop[static_cast<std::size_t>(cross[0])];
    throw std::runtime_error("the boundary crosses itself near (" + std::to_string(1e6 * p[0]) + ", " +
                             std::to_string(1e6 * p[1]) + ") um (the mesh had tangled)");
  }
  QuadMesherInput in;
  in.loop = sk.loop, in.edge_tag = sk.kind, in.size = size;
  const QuadMesh qm = mesh_quadrilaterals(in);
  if (patch && qm.subdivided) throw std::runtime_error("the patch could be meshed only by splitting its edges");
  RemapMesh to;
  to.x = qm.x, to.cells = qm.cells;
  for (std::size_t c = 0; c < to.cells.size(); ++c) {
    double ex[4], ey[4];
    for (int k = 0; k < 4; ++k) ex[k] = to.x[to.cells[c][k]][0], ey[k] = to.x[to.cells[c][k]][1];
    if (!(internal::min_det_j(ex, ey) > 0.0))
      throw std::runtime_error("the new mesh has a folded element at (" + std::to_string(1e6 * ex[0]) + ", " +
                               std::to_string(1e6 * ey[0]) + ") um");
  }
  RemapReport report;
  const RemapFields tf = remap_fields(from, ff, to, axi, &report);  // checked before anything changes

  // ---- both bodies renumbered, body 0 first: the nodes and elements
  // outside the region in their old order, then the region's new ones. A
  // node of the region's edge that an element outside shares stays itself.
  std::vector<char> outside_node(n_nodes, 0);
  for (std::size_t e = 0; e < n_el; ++e)
    if (!eroded[e] && !in_region[e])
      for (unsigned nd : conn[e]) outside_node[nd] = 1;
  internal::FlatMesh mesh;
  NodeVectors x_now;
  std::vector<long> keep(n_nodes, -1);  // old node → new, for the nodes outside the region
  std::vector<long> new_of_qm(qm.x.size(), -1);
  std::vector<char> merged(qm.x.size(), 0);
  const std::size_t none = n_el;      // cell_old of a new cell
  std::vector<std::size_t> cell_old;  // per new cell: the old element, or `none`
  std::size_t first_new_cell = 0;
  for (int body = 0; body < 2; ++body) {
    for (std::size_t nd = 0; nd < n_nodes; ++nd)
      if (node_body[nd] == body && !orphan[nd] && outside_node[nd]) {
        keep[nd] = static_cast<long>(x_now.size());
        x_now.push_back(x[nd]);
      }
    for (std::size_t e = 0; e < n_el; ++e)
      if (el_body[e] == body && !eroded[e] && !in_region[e]) {
        std::array<unsigned, 4> c{};
        for (int k = 0; k < 4; ++k) c[k] = static_cast<unsigned>(keep[conn[e][k]]);
        mesh.cells.push_back(c);
        mesh.cell_body.push_back(body);
        cell_old.push_back(e);
      }
    if (body != b) continue;
    for (std::size_t i = 0; i < sk.loop.size(); ++i)
      if (const long o = sk.loop_old[i]; o >= 0 && keep[static_cast<std::size_t>(o)] >= 0)
        new_of_qm[qm.loop_nodes[i]] = keep[static_cast<std::size_t>(o)], merged[qm.loop_nodes[i]] = 1;
    for (std::size_t k = 0; k < qm.x.size(); ++k)
      if (new_of_qm[k] < 0) {
        new_of_qm[k] = static_cast<long>(x_now.size());
        x_now.push_back(qm.x[k]);
      }
    first_new_cell = mesh.cells.size();
    for (const auto& c : qm.cells) {
      std::array<unsigned, 4> g{};
      for (int k = 0; k < 4; ++k) g[k] = static_cast<unsigned>(new_of_qm[c[k]]);
      mesh.cells.push_back(g);
      mesh.cell_body.push_back(b);
      cell_old.push_back(none);
    }
  }
  const std::size_t nn = x_now.size(), ne = mesh.cells.size();
  auto qm_node = [&](std::size_t k) { return static_cast<std::size_t>(new_of_qm[k]); };

  // Surfaces and node lists: those outside the region carried over, the
  // region's from the kinds of its boundary edges.
  auto carry = [&](const std::vector<unsigned>& list, std::vector<unsigned>& to_list) {
    for (unsigned nd : list)
      if (keep[nd] >= 0) to_list.push_back(static_cast<unsigned>(keep[nd]));
  };
  carry(old_mesh.base_nodes, mesh.base_nodes), carry(old_mesh.side_nodes, mesh.side_nodes);
  carry(old_mesh.axis_nodes, mesh.axis_nodes), carry(old_mesh.left_nodes, mesh.left_nodes);
  std::set<std::pair<unsigned, unsigned>> region_edges;  // the old boundary of the region
  for (std::size_t i = 0; i < loops[0].size(); ++i)
    region_edges.insert(internal::edge_key(loops[0][i], loops[0][(i + 1) % loops[0].size()]));
  std::array<std::vector<double>, 2> kept_h0;  // the penalty lengths of the segments carried over
  for (int body = 0; body < 2; ++body)
    for (std::size_t j = 0; j < contact.segments[body].size(); ++j) {
      const auto& s = contact.segments[body][j];
      if (keep[s[0]] < 0 || keep[s[1]] < 0) continue;
      if (body == b && region_edges.count(internal::edge_key(s[0], s[1]))) continue;  // the region's: remade
      mesh.segments[body].push_back({static_cast<unsigned>(keep[s[0]]), static_cast<unsigned>(keep[s[1]])});
      kept_h0[body].push_back(contact.segment_h0[body][j]);
    }
  const std::size_t kept_segments = mesh.segments[b].size();
  // The region's boundary edges, oriented with the body on their left: the
  // outward normal (t_y, −t_x) of the segments.
  std::map<std::pair<unsigned, unsigned>, std::array<unsigned, 2>> directed;
  for (const auto& c : qm.cells) {
    constexpr int cycle[4] = {0, 1, 3, 2};
    for (int k = 0; k < 4; ++k) {
      const unsigned p = c[cycle[k]], q = c[cycle[(k + 1) % 4]];
      directed[internal::edge_key(p, q)] = {p, q};
    }
  }
  for (std::size_t k = 0; k < qm.boundary_edges.size(); ++k) {
    const auto it = directed.find(internal::edge_key(qm.boundary_edges[k][0], qm.boundary_edges[k][1]));
    if (it == directed.end()) throw std::runtime_error("gmsh's mesh does not reach its boundary (an incomplete mesh)");
    const auto [p, q] = it->second;
    const auto gp = static_cast<unsigned>(qm_node(p)), gq = static_cast<unsigned>(qm_node(q));
    switch (qm.boundary_tag[k]) {
      case kind_contact: mesh.segments[b].push_back({gp, gq}); break;
      case kind_axis: mesh.axis_nodes.push_back(gp), mesh.axis_nodes.push_back(gq); break;
      case kind_base: mesh.base_nodes.push_back(gp), mesh.base_nodes.push_back(gq); break;
      case kind_side: mesh.side_nodes.push_back(gp), mesh.side_nodes.push_back(gq); break;
      default: break;
    }
  }
  for (auto* list : {&mesh.base_nodes, &mesh.side_nodes, &mesh.axis_nodes, &mesh.left_nodes}) {
    std::sort(list->begin(), list->end());
    list->erase(std::unique(list->begin(), list->end()), list->end());
  }

  // Velocity and reference position: the transfer's at the new nodes; the
  // old boundary nodes kept take their own values exactly (the validity
  // verdict matches the undeformed top's reference positions exactly).
  NodeVectors x_ref(nn), v_new(nn, {0.0, 0.0});
  for (std::size_t k = 0; k < qm.x.size(); ++k) {
    x_ref[qm_node(k)] = {tf.node[4 * k + 2], tf.node[4 * k + 3]};
    v_new[qm_node(k)] = {tf.node[4 * k], tf.node[4 * k + 1]};
  }
  for (std::size_t i = 0; i < sk.loop.size(); ++i)
    if (const long o = sk.loop_old[i]; o >= 0) {
      x_ref[qm_node(qm.loop_nodes[i])] = old_mesh.x[static_cast<std::size_t>(o)];
      v_new[qm_node(qm.loop_nodes[i])] = v[static_cast<std::size_t>(o)];
    }
  for (std::size_t nd = 0; nd < n_nodes; ++nd)
    if (keep[nd] >= 0) x_ref[static_cast<std::size_t>(keep[nd])] = old_mesh.x[nd], v_new[static_cast<std::size_t>(keep[nd])] = v[nd];

  // ---- the new mesh as deal.II orders it
  mesh.x = x_ref;
  const std::vector<internal::CellOrigin> origin = mesh_io.replace(mesh, x_now);
  const internal::FlatMesh& fm = mesh_io.mesh();

  // What is kept, before the arrays are remade: the nodes' absorbed energy,
  // the elements outside the region, rotated as deal.II rotated their cells.
  std::vector<double> absorbed_copy(nn, 0.0);
  double absorbed_gone = 0.0;  // of the nodes replaced: kept as a sum
  for (std::size_t nd = 0; nd < n_nodes; ++nd) {
    if (keep[nd] >= 0) absorbed_copy[static_cast<std::size_t>(keep[nd])] = node_absorbed[nd];
    else absorbed_gone += node_absorbed[nd];
  }
  struct ElementCopy {
    double mass, heat, reweighted, length, dt, jratio, quality0;
    std::array<double, 4> node_mass, qp_mass;
    std::array<double, 8> f;
    std::array<mat::PointState, 4> state;
    std::array<std::array<double, 4>, 4> sigma;
  };
  std::vector<ElementCopy> el_copy(ne);
  double reweighted_gone = 0.0;
  for (std::size_t e = 0; e < n_el; ++e)
    if (in_region[e] || eroded[e]) reweighted_gone += el_reweighted[e];
  for (std::size_t c = 0; c < ne; ++c) {
    const std::size_t e = cell_old[origin[c].input];
    if (e == none) continue;  // a new one
    ElementCopy& k = el_copy[c];
    k.mass = el_mass[e], k.heat = el_heat[e], k.reweighted = el_reweighted[e];
    k.length = el_length[e], k.dt = el_dt[e], k.jratio = el_jratio[e], k.quality0 = el_quality0[e];
    for (int j = 0; j < 4; ++j) {
      const int o = origin[c].vertex[j];
      k.node_mass[j] = el_node_mass[e][o], k.qp_mass[j] = qp_mass[4 * e + o];
      k.f[2 * j] = f_el[e][2 * o], k.f[2 * j + 1] = f_el[e][2 * o + 1];
      k.state[j] = state[4 * e + o], k.sigma[j] = sigma[4 * e + o];
    }
  }
  double old_mass = 0.0;
  for (std::size_t e : elements) old_mass += el_mass[e];
  std::array<double, 2> p_old{0.0, 0.0};  // the momentum of the region's nodes
  for (unsigned nd : from_global)
    for (int c = 0; c < 2; ++c) p_old[c] += mass[nd] * v[nd][c];
  double p_outside_share[2] = {0.0, 0.0};  // of it, what the elements outside carry at the shared nodes
  for (unsigned nd : from_global) {
    if (keep[nd] < 0) continue;
    double m_out = 0.0;
    for (unsigned k = adj_start[nd]; k < adj_start[nd + 1]; ++k)
      if (!in_region[adj_item[k] / 4] && !eroded[adj_item[k] / 4]) m_out += el_node_mass[adj_item[k] / 4][adj_item[k] % 4];
    for (int c = 0; c < 2; ++c) p_outside_share[c] += m_out * v[nd][c];
  }

  // ---- the arrays on the new mesh
  n_nodes = nn, n_el = ne;
  allocate_arrays();
  x = x_now, v = v_new;
  conn = fm.cells;
  el_body = fm.cell_body;
  el_quality0.assign(ne, 1.0);
  remesh_state.reweighted_gone += reweighted_gone;
  remesh_state.absorbed_gone += absorbed_gone;
  std::vector<char> is_new(ne, 0);
  for (std::size_t e = 0; e < ne; ++e) {
    for (unsigned nd : conn[e]) node_body[nd] = el_body[e];
    is_new[e] = cell_old[origin[e].input] == none;
    if (!is_new[e]) {
      const ElementCopy& k = el_copy[e];
      el_mass[e] = k.mass, el_heat[e] = k.heat, el_reweighted[e] = k.reweighted;
      el_length[e] = k.length, el_dt[e] = k.dt, el_jratio[e] = k.jratio, el_quality0[e] = k.quality0;
      el_node_mass[e] = k.node_mass;
      for (int j = 0; j < 4; ++j) {
        qp_mass[4 * e + j] = k.qp_mass[j], state[4 * e + j] = k.state[j], sigma[4 * e + j] = k.sigma[j];
        f_el[e][2 * j] = k.f[2 * j], f_el[e][2 * j + 1] = k.f[2 * j + 1];
      }
    } else {  // transferred (deal.II's cell e is gmsh's i, rotated)
      const std::size_t i = origin[e].input - first_new_cell;
      double ex[4], ey[4];
      gather(e, x, ex, ey);
      const internal::ElementGeometry g = internal::element_geometry(ex, ey, axi);
      double vol = 0.0;
      for (int q = 0; q < 4; ++q) vol += g.dV[q];
      el_mass[e] = tf.cell_mass[i];
      const double rho = el_mass[e] / vol;
      double heat = 0.0;
      for (int q = 0; q < 4; ++q) {
        const double* f = &tf.point[(4 * i + static_cast<std::size_t>(origin[e].vertex[q])) * n_fields];
        internal::unpack_point(f, state[4 * e + q], sigma[4 * e + q]);
        qp_mass[4 * e + q] = rho * g.dV[q];
        heat += qp_mass[4 * e + q] * f[heat_field];
        for (int k = 0; k < 4; ++k) el_node_mass[e][k] += qp_mass[4 * e + q] * q1.N[q][k];
      }
      el_heat[e] = heat;
      el_quality0[e] = shape_quality(element_points(e, x));
    }
    for (int k = 0; k < 4; ++k) mass[conn[e][k]] += el_node_mass[e][k];
  }
  setup_adjacency();
  hold_supports();
  // The region's momentum: its new nodes' velocities shifted uniformly in
  // their free components (in RZ the axial one: a uniform radial velocity is
  // not a rigid motion). The shared nodes keep theirs; their new elements'
  // share of their mass is the region's.
  std::array<double, 2> p_new{p_outside_share[0], p_outside_share[1]}, m_free{0.0, 0.0};
  double new_mass = 0.0;
  for (std::size_t e = 0; e < ne; ++e)
    if (is_new[e]) new_mass += el_mass[e];
  for (std::size_t k = 0; k < qm.x.size(); ++k) {
    const std::size_t nd = qm_node(k);
    double m_region = 0.0;  // the new elements' share of the node's mass
    for (unsigned j = adj_start[nd]; j < adj_start[nd + 1]; ++j)
      if (is_new[adj_item[j] / 4]) m_region += el_node_mass[adj_item[j] / 4][adj_item[j] % 4];
    for (int c = 0; c < 2; ++c) {
      if (fixed[nd][c]) v[nd][c] = v_fixed[nd][c];
      p_new[c] += (merged[k] ? m_region : mass[nd]) * v[nd][c];
      if (!fixed[nd][c] && !merged[k]) m_free[c] += mass[nd];
    }
  }
  for (int c = axi ? 1 : 0; c < 2; ++c) {
    if (!(m_free[c] > 0.0)) continue;
    const double shift = (p_old[c] - p_new[c]) / m_free[c];
    for (std::size_t k = 0; k < qm.x.size(); ++k)
      if (!merged[k] && !fixed[qm_node(k)][c]) v[qm_node(k)][c] += shift;
  }
  // The kinetic energy: the new nodes' velocities about their mean scaled
  // by one factor α, so that the model's kinetic energy is what it was
  // (kinetic_restored; it keeps their momentum, Σ m (v − v̄) = 0). The
  // lumped masses weigh a velocity field's gradient with the elements' size
  // (Σ m_a v_a² exceeds ∫ ρ v² by O(h² |∇v|²)), so the Q1 field of a
  // crushed mesh on a new one has less of it: 0.5–3 % of the patch's kinetic
  // energy at RZ r = 12, 700 m/s. α is kept within [1 − kMaxRestore, 1 + kMaxRestore];
  // what it cannot restore stays in the remap sink.
  double ke_restored = 0.0;
  if (problem.options.remesh_restore_kinetic) {
    const double ke_before = before.kinetic;
    std::array<double, 2> mean{0.0, 0.0}, m_c{0.0, 0.0};
    for (std::size_t k = 0; k < qm.x.size(); ++k)
      for (int c = 0; c < 2; ++c)
        if (!merged[k] && !fixed[qm_node(k)][c]) mean[c] += mass[qm_node(k)] * v[qm_node(k)][c], m_c[c] += mass[qm_node(k)];
    for (int c = 0; c < 2; ++c) mean[c] = m_c[c] > 0.0 ? mean[c] / m_c[c] : 0.0;
    double ke_rest = 0.0, ke_mean = 0.0, ke_fluct = 0.0;  // the kinetic energy outside the scaled parts, of v̄, of v − v̄
    std::vector<char> scaled_node(nn, 0);
    for (std::size_t k = 0; k < qm.x.size(); ++k) scaled_node[qm_node(k)] = !merged[k];
    for (std::size_t nd = 0; nd < nn; ++nd)
      for (int c = 0; c < 2; ++c) {
        if (scaled_node[nd] && !fixed[nd][c]) {
          const double d = v[nd][c] - mean[c];
          ke_mean += 0.5 * mass[nd] * mean[c] * mean[c], ke_fluct += 0.5 * mass[nd] * d * d;
        } else {
          ke_rest += 0.5 * mass[nd] * v[nd][c] * v[nd][c];
        }
      }
    if (ke_fluct > 0.0) {
      const double want = (ke_before - ke_rest - ke_mean) / ke_fluct;
      const double alpha = std::clamp(want > 0.0 ? std::sqrt(want) : 0.0, 1.0 - kMaxRestore, 1.0 + kMaxRestore);
      for (std::size_t nd = 0; nd < nn; ++nd)
        for (int c = 0; c < 2; ++c)
          if (scaled_node[nd] && !fixed[nd][c]) v[nd][c] = mean[c] + alpha * (v[nd][c] - mean[c]);
      ke_restored = (alpha * alpha - 1.0) * ke_fluct;
    }
  }
  setup_contact();
  // The penalty lengths (ε = f_s K/h, contact.cpp): the segments carried
  // over keep theirs; the region's new ones take the size field's (the
  // initial mesh's element size), not their lengths now, which would stiffen
  // a spring whose face is short.
  for (int body = 0; body < 2; ++body)
    for (std::size_t j = 0; j < contact.segments[body].size(); ++j) {
      if (body != b || j < kept_segments) {
        contact.segment_h0[body][j] = kept_h0[body][j];
        continue;
      }
      const auto& sg = contact.segments[body][j];
      contact.segment_h0[body][j] = size(0.5 * (x[sg[0]][0] + x[sg[1]][0]), 0.5 * (x[sg[0]][1] + x[sg[1]][1]));
    }
  // The region's new surface nodes start with the overlap they have as an
  // offset, as surfaces that erosion exposes do (contact.cpp): a node put on
  // an old edge that cut into the other body would otherwise start with a
  // loaded spring.
  std::vector<char> was_node(qm.x.size(), 0);
  for (std::size_t i = 0; i < sk.loop.size(); ++i)
    if (sk.loop_old[i] >= 0) was_node[qm.loop_nodes[i]] = 1;
  for (const auto& ed : qm.boundary_edges)
    for (unsigned nd : ed)
      if (!was_node[nd]) contact.fresh_node[qm_node(nd)] = 1;
  contact.fresh_pending = true;
  setup_heat_conduction();
  if (conducting || problem.options.rezone) setup_edge_neighbors();
  setup_absorbing_layer();
  node_absorbed = absorbed_copy;

  // ---- forces, the stable step and the contact at the new positions
  double born_dt = std::numeric_limits<double>::max();
  for (std::size_t e = 0; e < ne; ++e) {
    if (!is_new[e]) continue;
    stress_forces(e);
    el_dt[e] = el_length[e] / problem.bodies[el_body[e]].material.longitudinal_wave_speed();
    born_dt = std::min(born_dt, el_dt[e]);
  }
  for (std::size_t nd = 0; nd < nn; ++nd) f_int[nd] = gathered_force(nd);
  clock.x_save = x, clock.v_save = v;  // the contact pass books no work now
  ContactObserver* watching = observer;
  observer = nullptr;
  contact_forces();
  observer = watching;
  for (std::size_t nd = 0; nd < nn; ++nd)
    for (int c = 0; c < 2; ++c) a[nd][c] = fixed[nd][c] ? 0.0 : (f_con[nd][c] - f_int[nd][c]) / mass[nd];

  // ---- the ledger: what the transfer changed is the remap sink
  const Energies after = energies();
  const double changed = (after.kinetic + after.internal + after.contact) -
                         (before.kinetic + before.internal + before.contact);
  remesh_state.last_step[b] = clock.steps;
  remesh_state.dt_born[b] = std::min(clock.dt_stable0, born_dt);
  RemeshSummary& sum = remesh_state.summary;
  ++sum.remeshes[b];
  sum.remap -= changed;
  sum.max_mass_rescale = std::max(sum.max_mass_rescale, std::abs(report.mass_overlapped / report.mass_before - 1.0));
  sum.max_mass_error = std::max(sum.max_mass_error, std::abs(new_mass / old_mass - 1.0));
  sum.wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  sum.elements[b] = to.cells.size();
  sum.limited_points += static_cast<long long>(report.limited_points);
  sum.kinetic_restored += ke_restored;
  sum.nodes_outside += static_cast<long long>(report.nodes_outside);
}

}  // namespace cs::fem
