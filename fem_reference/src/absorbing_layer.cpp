// The substrate's absorbing layer in the FEM reference: the same layer as the
// SPH's (cs/impact/absorbing_layer.hpp), so that both methods see one
// semi-infinite substrate. The damping rate of a substrate node comes from its
// initial position against the substrate block's base and sides
// (x ∈ [−W/2, W/2], or [0, W/2] in axisymmetry, above y = −depth); each step
// then multiplies the node's free velocity components by exp(−k Δt) and
// books the kinetic energy they lose as the `absorbed` sink (energies.cpp).
// Applied to v^{n+1} after the velocity-Verlet update, as the SPH applies it
// after its second kick.
#include "solver_state.hpp"

#include <cmath>

namespace cs::fem {

void ExplicitSolver::Impl::setup_absorbing_layer() {
  damping_rate.assign(n_nodes, 0.0);
  node_absorbed.assign(n_nodes, 0.0);
  const impact::AbsorbingLayer& layer = problem.absorbing;
  if (!layer.enabled() || !layout.blocks.empty()) return;  // the verification blocks: none
  const double c_L = models[1].params().longitudinal_wave_speed();
  const double half = 0.5 * problem.substrate_width;
  const double left = axi ? 0.0 : -half, right = half, bottom = -problem.substrate_depth;
  const NodeVectors& x0 = mesh_io.mesh().x;  // the reference positions (a remesh keeps them)
  for (std::size_t i = 0; i < n_nodes; ++i) {
    if (node_body[i] != 1 || (fixed[i][0] && fixed[i][1])) continue;
    const double d = impact::AbsorbingLayer::to_boundary(x0[i][0], x0[i][1], left, right, bottom, axi);
    damping_rate[i] = layer.rate(d, c_L);
  }
}

// 5b. v ← v exp(−k Δt) on the free components; ½ m Σ v_c² (1 − exp(−2kΔt)) booked.
void ExplicitSolver::Impl::absorb() {
  if (!problem.absorbing.enabled()) return;
  const double dt = clock.dt;
#pragma omp parallel for schedule(static) if (parallel)
  for (std::size_t i = 0; i < n_nodes; ++i) {
    if (damping_rate[i] <= 0.0 || orphan[i]) continue;
    const double f = std::exp(-damping_rate[i] * dt);
    for (int c = 0; c < 2; ++c) {
      if (fixed[i][c]) continue;
      node_absorbed[i] += 0.5 * mass[i] * v[i][c] * v[i][c] * (1.0 - f * f);
      v[i][c] *= f;
    }
  }
}

}  // namespace cs::fem
