// Fourier heat conduction inside each body ([simulation] heat_conduction):
// ρ c_p ∂T/∂t = ∇·(k ∇T), advanced explicitly after the material update of
// every step (an operator split: the step's plastic and viscous heat first,
// then its conduction).
//
// The temperature lives at the Gauss points, in the material state; the
// Galerkin conduction term needs a continuous field. So each step:
//   1. nodal temperatures by the lumped projection
//        T_a = Σ_q m_q N_a(ξ_q) T_q / M_a,   M_a = Σ_q m_q N_a(ξ_q)
//      over the node's live elements (M_a is the row-sum lumped mass);
//   2. nodal heat flows Q_a = −Σ_e Σ_q k ∇N_a · ∇T_h dV_q at x^{n+1}
//      (dV carries 2πr in axisymmetry, so the ring's conduction is exact for
//      the bilinear field), gathered through the node → element adjacency;
//   3. the nodal rate Ṫ_a = Q_a / (c_p M_a), interpolated back to the points:
//        Δe_q = c_p Δt Σ_a N_a(ξ_q) Ṫ_a   (MaterialModel::deposit_heat).
// Then Σ_q m_q Δe_q = Δt Σ_a Q_a = 0 because Σ_a ∇N_a = 0: the heat is
// conserved to round-off; and a uniform rate reaches every point unchanged.
// The bodies exchange no heat: their meshes share no node, so the contact
// interface is adiabatic, as in the SPH (sph/src/heat_conduction.cpp).
//
// Forward Euler on the lumped Q1 system is stable for Δt ≤ 3h²/(4α) on a
// square of side h (the checkerboard mode: λ_max = 8α/(3h²)), that is 1.5 l²/α
// with the element length l = h/√2 of the stable step (q1_element.hpp); each
// element asks for l²/(2α), a third of that, against distortion.
#include "solver_state.hpp"

#include "q1_element.hpp"

#include <algorithm>
#include <limits>

namespace cs::fem {

using internal::ElementGeometry;
using internal::q1;

void ExplicitSolver::Impl::setup_heat_conduction() {
  conducting = false;
  for (const auto& m : models) conducting = conducting || m.params().thermal_conductivity > 0.0;
  if (!conducting) return;
  node_T.assign(n_nodes, 0.0);
  node_capacity.assign(n_nodes, 0.0);
  node_T_rate.assign(n_nodes, 0.0);
  el_heat_flow.assign(n_el, {0.0, 0.0, 0.0, 0.0});
}

double ExplicitSolver::Impl::conduct_heat() {
  if (!conducting) return std::numeric_limits<double>::max();
  const double dt = clock.dt;
  // 1. Each element's share of its nodes' T-weighted and plain lumped masses.
  std::vector<std::array<double, 8>>& share = el_projection;
  share.resize(n_el);
#pragma omp parallel for schedule(static) if (parallel)
  for (std::size_t e = 0; e < n_el; ++e) {
    share[e].fill(0.0);
    if (eroded[e]) continue;
    for (int q = 0; q < 4; ++q) {
      const double mq = qp_mass[4 * e + q], T = state[4 * e + q].T;
      for (int kk = 0; kk < 4; ++kk) {
        share[e][kk] += mq * q1.N[q][kk] * T;
        share[e][4 + kk] += mq * q1.N[q][kk];
      }
    }
  }
#pragma omp parallel for schedule(static) if (parallel)
  for (std::size_t n = 0; n < n_nodes; ++n) {
    double mT = 0.0, m = 0.0;
    for (unsigned k = adj_start[n]; k < adj_start[n + 1]; ++k) {
      const unsigned item = adj_item[k];
      mT += share[item / 4][item % 4];
      m += share[item / 4][4 + item % 4];
    }
    node_capacity[n] = m;
    node_T[n] = m > 0.0 ? mT / m : 0.0;
  }
  // 2. Element heat flows into its nodes, and the element's stable step.
  double dt_min = std::numeric_limits<double>::max();
#pragma omp parallel for schedule(static) if (parallel) reduction(min : dt_min)
  for (std::size_t e = 0; e < n_el; ++e) {
    el_heat_flow[e].fill(0.0);
    const double k = models[el_body[e]].params().thermal_conductivity;
    if (eroded[e] || k <= 0.0) continue;
    double ex[4], ey[4];
    gather(e, x, ex, ey);
    const ElementGeometry g = internal::element_geometry(ex, ey, axi);
    double vol = 0.0;
    for (int q = 0; q < 4; ++q) {
      double gTx = 0.0, gTy = 0.0;
      for (int kk = 0; kk < 4; ++kk) {
        const double Ta = node_T[conn[e][kk]];
        gTx += Ta * g.gx[q][kk];
        gTy += Ta * g.gy[q][kk];
      }
      for (int kk = 0; kk < 4; ++kk)
        el_heat_flow[e][kk] -= k * (g.gx[q][kk] * gTx + g.gy[q][kk] * gTy) * g.dV[q];
      vol += g.dV[q];
    }
    const double l = internal::characteristic_length(ex, ey, g.min_det);
    const double alpha = k * vol / (el_mass[e] * models[el_body[e]].params().specific_heat);
    dt_min = std::min(dt_min, 0.5 * l * l / alpha);
  }
  // 3. Nodal rates, interpolated back to the points.
#pragma omp parallel for schedule(static) if (parallel)
  for (std::size_t n = 0; n < n_nodes; ++n) {
    double Q = 0.0;
    for (unsigned k = adj_start[n]; k < adj_start[n + 1]; ++k) {
      const unsigned item = adj_item[k];
      Q += el_heat_flow[item / 4][item % 4];
    }
    const double c = models[node_body[n]].params().specific_heat;
    node_T_rate[n] = node_capacity[n] > 0.0 ? Q / (c * node_capacity[n]) : 0.0;
  }
#pragma omp parallel for schedule(static) if (parallel)
  for (std::size_t e = 0; e < n_el; ++e) {
    if (eroded[e]) continue;
    const mat::MaterialModel& model = models[el_body[e]];
    if (model.params().thermal_conductivity <= 0.0) continue;
    const double c = model.params().specific_heat;
    for (int q = 0; q < 4; ++q) {
      double rate = 0.0;
      for (int kk = 0; kk < 4; ++kk) rate += q1.N[q][kk] * node_T_rate[conn[e][kk]];
      model.deposit_heat(state[4 * e + q], c * dt * rate);
    }
  }
  return dt_min;
}

}  // namespace cs::fem
