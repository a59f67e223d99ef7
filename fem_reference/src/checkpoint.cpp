// Run checkpoints of the explicit solver (cs/io/checkpoint.hpp): the one list
// of its state and history variables, run by the writer to save and by the
// reader to restore. What the deck and the set-up fix (connectivity, node
// bodies, materials, the cohesive law, the erosion criterion, the outer
// edges of the initial mesh) is rebuilt by the constructor instead.
#include "solver_state.hpp"

#include <string>

namespace cs::fem {

namespace {

template <class Archive>
void checkpoint_contact(Archive& ar, internal::ContactState& c) {
  ar("fem.contact.segments", c.segments), ar("fem.contact.surface_nodes", c.surface_nodes);
  ar("fem.contact.segment_h0", c.segment_h0), ar("fem.contact.bonds", c.bonds);
  ar("fem.contact.energy", c.energy), ar("fem.contact.cohesive_work", c.cohesive_work);
  ar("fem.contact.n_compression", c.n_compression);
  ar("fem.contact.bonded_length", c.bonded_length), ar("fem.contact.bonded_area", c.bonded_area);
  ar("fem.contact.penetrating", c.penetrating), ar("fem.contact.pen_offset", c.pen_offset);
  ar("fem.contact.pen_last", c.pen_last);
  ar("fem.contact.fresh_pending", c.fresh_pending), ar("fem.contact.fresh_node", c.fresh_node);
  ar("fem.contact.fresh_segment", c.fresh_segment);
}

template <class Archive>
void checkpoint_clock(Archive& ar, internal::StepControl& k) {
  ar("fem.clock.t", k.t), ar("fem.clock.dt", k.dt), ar("fem.clock.dt_initial", k.dt_initial);
  ar("fem.clock.dt_stable0", k.dt_stable0), ar("fem.clock.steps", k.steps);
  ar("fem.clock.last_inverting", k.last_inverting), ar("fem.clock.failure", k.failure);
  ar("fem.clock.x_save", k.x_save), ar("fem.clock.v_save", k.v_save);
}

template <class Archive, class Solver>  // Solver: ExplicitSolver::Impl
void checkpoint_state(Archive& ar, Solver& m) {
  // Nodes.
  ar("fem.node.x", m.x), ar("fem.node.v", m.v), ar("fem.node.a", m.a);
  ar("fem.node.f_int", m.f_int), ar("fem.node.f_con", m.f_con), ar("fem.node.mass", m.mass);
  ar("fem.node.fixed", m.fixed), ar("fem.node.v_fixed", m.v_fixed);
  ar("fem.node.active_elements", m.active_elements), ar("fem.node.orphan", m.orphan);
  ar("fem.node.absorbed", m.node_absorbed);
  // Elements and their quadrature points.
  ar("fem.element.mass", m.el_mass), ar("fem.element.length", m.el_length);
  ar("fem.element.dt", m.el_dt), ar("fem.element.node_mass", m.el_node_mass);
  ar("fem.element.heat", m.el_heat), ar("fem.element.jratio", m.el_jratio);
  ar("fem.element.reweighted", m.el_reweighted);
  ar("fem.element.eroded", m.eroded), ar("fem.element.forces", m.f_el);
  ar("fem.point.state", m.state), ar("fem.point.sigma", m.sigma), ar("fem.point.mass", m.qp_mass);
  ar("fem.adjacency.start", m.adj_start), ar("fem.adjacency.item", m.adj_item);
  checkpoint_contact(ar, m.contact);
  checkpoint_clock(ar, m.clock);
  ar("fem.work.plastic", m.work.plastic), ar("fem.work.viscous", m.work.viscous);
  ar("fem.work.external", m.work.external), ar("fem.work.contact", m.work.contact);
  ar("fem.erosion.ledger", m.ledger);
  ar("fem.rezone.passes", m.rezone_totals.passes), ar("fem.rezone.node_moves", m.rezone_totals.node_moves);
  ar("fem.rezone.max_move", m.rezone_totals.max_move);
  ar("fem.rezone.kinetic_change", m.rezone_totals.kinetic_change);
  ar("fem.rezone.internal_change", m.rezone_totals.internal_change);
  ar("fem.rezone.shear_elastic_change", m.rezone_totals.shear_elastic_change);
}

/// After a restore into a mesh of `nodes` nodes and `elements` elements:
/// empty when every index the state holds names a node, an element or a
/// segment of it; otherwise "<dataset> <what is wrong>". A checkpoint that
/// passed its checksums must still fit the run: an index out of range would
/// be read as memory.
template <class Solver>
std::string restored_fault(const Solver& m, std::size_t nodes, std::size_t elements) {
  for (std::size_t s : {m.v.size(), m.a.size(), m.f_int.size(), m.f_con.size(), m.mass.size(),
                        m.fixed.size(), m.v_fixed.size(), m.active_elements.size(), m.orphan.size()})
    if (s != nodes) return "fem.node.v and its kin do not fit the mesh's nodes";
  for (std::size_t s : {m.el_mass.size(), m.el_length.size(), m.el_dt.size(), m.el_node_mass.size(),
                        m.el_heat.size(), m.el_jratio.size(), m.el_reweighted.size(), m.f_el.size()})
    if (s != elements) return "fem.element.mass and its kin do not fit the mesh's elements";
  for (std::size_t s : {m.state.size(), m.sigma.size(), m.qp_mass.size()})
    if (s != 4 * elements) return "fem.point.state and its kin do not fit the mesh's points";
  if (m.adj_start.size() != nodes + 1 || m.adj_start.front() != 0 || m.adj_start.back() != m.adj_item.size())
    return "fem.adjacency.start does not fit the mesh";
  for (std::size_t n = 0; n < nodes; ++n)
    if (m.adj_start[n] > m.adj_start[n + 1]) return "fem.adjacency.start is out of order";
  for (unsigned item : m.adj_item)
    if (item >= 4 * elements) return "fem.adjacency.item names no element";
  const auto& c = m.contact;
  for (int b = 0; b < 2; ++b) {
    for (const auto& seg : c.segments[b])
      if (seg[0] >= nodes || seg[1] >= nodes) return "fem.contact.segments names no node";
    for (unsigned n : c.surface_nodes[b])
      if (n >= nodes) return "fem.contact.surface_nodes names no node";
    if (c.segment_h0[b].size() != c.segments[b].size() || c.fresh_segment[b].size() > c.segments[b].size())
      return "fem.contact.segment_h0 does not fit the segments";
    for (std::size_t s : {c.penetrating[b].size(), c.pen_offset[b].size(), c.pen_last[b].size()})
      if (s > nodes) return "fem.contact.penetrating does not fit the mesh";
  }
  if (c.bonds.size() > nodes || c.fresh_node.size() > nodes) return "fem.contact.bonds does not fit the mesh";
  return {};
}

}  // namespace

void ExplicitSolver::save(io::CheckpointWriter& ar) {
  checkpoint_state(ar, *impl_);
  ar("fem.frames.times", impl_->mesh_io.frame_times());
}

void ExplicitSolver::restore(io::CheckpointReader& ar, const std::filesystem::path& frames_dir) {
  Impl& m = *impl_;
  const std::size_t nodes = m.n_nodes, elements = m.n_el;
  checkpoint_state(ar, m);
  if (m.x.size() != nodes || m.eroded.size() != elements)
    ar.fail("fem.node.x", "is of a mesh of " + std::to_string(m.x.size()) + " nodes and " +
                              std::to_string(m.eroded.size()) + " elements; this deck's has " +
                              std::to_string(nodes) + " and " + std::to_string(elements));
  if (const std::string why = restored_fault(m, nodes, elements); !why.empty()) ar.fail(why);
  m.index_vertices();  // derived from the restored segments
  std::vector<double> times;
  ar("fem.frames.times", times);
  if (!frames_dir.empty()) m.mesh_io.resume_frames(frames_dir, times);
}

}  // namespace cs::fem
