// The energy ledger of the explicit solver (Energies, explicit_solver.hpp).
//
// What is held now: the kinetic energy ½ m|v|² of the lumped nodal masses,
// the internal energy Σ m_q e_int of the live Gauss points (stored elastic and
// EOS energy plus the heat of plastic work and viscosity), the elastic energy
// of the penalty springs. What has been done, cumulative: the plastic work
// (element_kernel.cpp, Σ m_q Δw_p), the bulk-viscosity work (−q tr D̄ Δt V),
// the work against the cohesive tractions (contact.cpp), the energy carried
// out by eroded elements (erosion.cpp) and the work of the prescribed
// velocities (explicit_solver.cpp, finish_step()), the kinetic energy the
// absorbing layer took (absorbing_layer.cpp). With these,
// kinetic + internal + contact + cohesive + eroded + absorbed − external is conserved
// to O(Δt²) (Belytschko, Liu & Moran 2000, §6.5 on energy balance checks).
// The contact forces' own work (work.contact, contact.cpp) is not a term of
// it: it checks the springs, being −(contact + cohesive) when the contact
// forces are the gradient of what the ledger books ([fem.experimental] conservative_penalty).
// Nor is the re-weighting of the Gauss points' masses (el_reweighted): they
// are ρ̄ dV_q with the element's mean density, so they shift between the
// points of a deforming element and Σ m_q e_int moves with no work done. RZ,
// r = 12, 500 m/s, no erosion, conservative penalty, Courant 0.15: −0.66 % of
// E0, and the budget less it closes to 0.004 % (FemEnergy.ReweightedPointMassesCloseTheRzBudget).
// The budget's error is, to 0.013 % of E0, this re-weighting plus the
// contact's non-conservation, work.contact + contact + cohesive (RZ, r = 12
// and 20, 500–900 m/s, with erosion; results/README.md item 18). That holds
// the area term (without conservative_penalty), the springs that appear or
// vanish loaded when erosion rebuilds the surfaces, and, before
// vertex_contact, the wedges behind concave vertices. The re-weighting stays
// in the ledger while the erosion's jumps are not mended: out of it alone,
// the eroding runs' errors would read larger than the scheme's.
#include "solver_state.hpp"

namespace cs::fem {

Energies ExplicitSolver::Impl::energies() const {
  Energies E;
  for (std::size_t i = 0; i < n_nodes; ++i)
    E.kinetic += 0.5 * mass[i] * (v[i][0] * v[i][0] + v[i][1] * v[i][1]);
  for (std::size_t k = 0; k < state.size(); ++k)
    if (!eroded[k / 4]) E.internal += qp_mass[k] * state[k].e_int;
  E.plastic = work.plastic;
  E.viscous = work.viscous;
  E.contact = contact.energy;
  E.cohesive = contact.cohesive_work;
  E.eroded = ledger.energy();
  E.eroded_heat = ledger.dissipated;
  E.absorbed = remesh_state.absorbed_gone;
  for (double w : node_absorbed) E.absorbed += w;  // in node order: the same bits for any thread count
  E.remap = remesh_state.summary.remap;
  return E;
}

Energies ExplicitSolver::energies() const { return impl_->energies(); }
double ExplicitSolver::external_work() const { return impl_->work.external; }
double ExplicitSolver::contact_work() const { return impl_->work.contact; }
double ExplicitSolver::reweighted_internal_energy() const {
  double r = impl_->remesh_state.reweighted_gone;
  // Eroded elements too: the "eroded" sink booked their Σ m_q e_int with the shift in it.
  for (double w : impl_->el_reweighted) r += w;  // in element order: the same bits for any thread count
  return r;
}

double ExplicitSolver::body_kinetic_energy(int body) const {
  double e = 0.0;
  for (std::size_t i = 0; i < impl_->n_nodes; ++i)
    if (impl_->node_body[i] == body)
      e += 0.5 * impl_->mass[i] * (impl_->v[i][0] * impl_->v[i][0] + impl_->v[i][1] * impl_->v[i][1]);
  return e;
}

}  // namespace cs::fem
