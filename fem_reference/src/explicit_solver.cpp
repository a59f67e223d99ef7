// Explicit updated-Lagrangian dynamics on the flat arrays of the mesh.
//
// The program follows the structure of a deal.II tutorial: the constructor
// does setup_system() (mesh, DoFs, lumped mass, material states, boundary
// conditions, contact surfaces, the first stable step), and step() is one
// explicit step of
//
//   1. integrate():       v^{n+½} = v^n + ½Δt a^n,  x^{n+1} = x^n + Δt v^{n+½}
//   2. check_geometry():  det J > 0 at every Gauss point of x^{n+1}; else the
//                         step is retried from x^n with Δt/2 (up to
//                         max_step_retries times), then the run stops with a
//                         diagnosis (or, with erosion on, the element goes and
//                         the step is taken again).
//                         An element going concave also shrinks its stable
//                         step (characteristic_length()); a step that falls
//                         below 1e-3 of the initial one stops the run with the
//                         same "element distortion at t = …" diagnosis.
//                         (time_step.cpp)
//   3. internal_forces(): strain and spin increments at x^{n+½}, the shared
//                         material update, mean-dilatation pressure and bulk
//                         viscosity, f_int at x^{n+1}; the next stable Δt
//                         (element_kernel.cpp)
//   4. contact_forces():  two-pass penalty node-to-segment (frictionless,
//                         ε = f_s K/h per pass, force ε g × tributary area),
//                         mixed-mode cohesive bonds (cs/mat/cohesive_law.hpp)
//                         on the particle-node → substrate-segment pairs of
//                         pass 1: a node that touched carries a bond that pulls
//                         with σc × its tributary area while 0 < g < δc
//                         (contact.cpp)
//   5. finish_step():     a^{n+1} = (f_c − f_int)/m, v^{n+1} = v^{n+½} + ½Δt a^{n+1};
//      absorb():          the substrate's absorbing layer damps v^{n+1} there
//                         (cs/impact/absorbing_layer.hpp, the SPH's layer;
//                         absorbing_layer.cpp)
//   6. erode_elements():  with [fem] erosion on, the elements that meet the
//                         criterion of cs/fem/erosion.hpp (a folding corner, a
//                         collapsed stable step) leave the model: their share
//                         of the nodal masses goes with them (a node left with
//                         none is an orphan and drops out), their internal
//                         energy and the kinetic energy of that mass are booked
//                         as the "eroded" sink of the energy balance, and the
//                         contact surfaces are rebuilt from the remaining
//                         elements. A pair on a newly exposed face that starts
//                         overlapped is penalised only for penetration beyond
//                         the overlap it was created with (LS-DYNA's IGNORE = 1),
//                         otherwise its penalty spring would start loaded and
//                         inject energy. (erosion.cpp)
//   7. rezone():          with [fem.experimental] rezone, every rezone_interval steps, the
//                         interior nodes of crushed elements move towards the
//                         mean of their neighbours and the state is remapped
//                         conservatively onto the moved mesh (rezone.cpp)
//   8. remesh():          with [fem.experimental] remesh, a body whose mesh has
//                         crushed gets a new one of its current shape (gmsh)
//                         and its state is transferred onto it (remesh.cpp)
//
// The energy ledger is energies.cpp, the output (field frames, the material
// points of the outcome layer) solver_output.cpp; the data all of them share
// are declared in solver_state.hpp.
//
// Velocity Verlet is the central-difference method written at integer steps;
// it is second-order accurate and, with a lumped mass, conserves energy to
// O(Δt²) (Belytschko, Liu & Moran, Nonlinear Finite Elements, 2000, §6.2).
//
// Element: bilinear quadrilateral (FE_Q(1)), 2×2 Gauss points, the volumetric
// part of the strain rate replaced by its element mean (mean dilatation /
// B-bar; Nagtegaal, Parks & Rice 1974; Hughes 1980), so that nearly
// incompressible plastic flow does not lock. In axisymmetry (x = r, y = z)
// the hoop strain rate is v_r/r and volumes carry 2πr.
#include "solver_state.hpp"

#include "q1_element.hpp"

#include <omp.h>

#include <limits>
#include <stdexcept>

namespace cs::fem {

using internal::characteristic_length;
using internal::element_geometry;
using internal::ElementGeometry;
using internal::q1;

ExplicitSolver::Impl::Impl(const Problem& p, const BlockLayout& blocks)
    : problem(p), layout(blocks), axi(p.geometry == deck::Geometry::axisymmetric), mesh_io(p, blocks),
      models{mat::MaterialModel(p.bodies[0].material, p.model),
             mat::MaterialModel(p.bodies[1].material, p.model)} {
  if (p.threads > 0) omp_set_num_threads(p.threads);
  setup_system();
}

// ---- setup ---------------------------------------------------------------

void ExplicitSolver::Impl::setup_system() {
  const internal::FlatMesh& m = mesh_io.mesh();
  n_nodes = m.x.size();
  n_el = m.cells.size();
  allocate_arrays();
  x = m.x;
  conn = m.cells;
  el_body = m.cell_body;

  setup_masses_and_states();
  setup_adjacency();
  setup_boundary_conditions();
  setup_contact();  // contact.cpp
  erosion_criterion.min_jacobian_ratio = problem.options.erosion_jacobian_ratio;
  erosion_criterion.min_dt_ratio = problem.options.erosion_dt_ratio;
  erosion_criterion.max_eqps = problem.options.erosion_eqps;
  erosion_criterion.damage = problem.model.damage_mode == mat::DamageMode::degrade;
  setup_heat_conduction();
  if (conducting || problem.options.rezone) setup_edge_neighbors();
  setup_time_step();  // time_step.cpp
  setup_absorbing_layer();
  setup_remesh();  // remesh.cpp
}

void ExplicitSolver::Impl::allocate_arrays() {
  x.assign(n_nodes, {0.0, 0.0});
  v = a = f_int = f_con = x;
  mass.assign(n_nodes, 0.0);
  node_body.assign(n_nodes, 0);
  fixed.assign(n_nodes, {0, 0});
  v_fixed.assign(n_nodes, {0.0, 0.0});
  node_work_ext.assign(n_nodes, 0.0);
  conn.assign(n_el, {0u, 0u, 0u, 0u});
  el_body.assign(n_el, 0);
  el_mass.assign(n_el, 0.0);
  el_length.assign(n_el, 0.0);
  el_dt.assign(n_el, std::numeric_limits<double>::max());
  el_node_mass.assign(n_el, {0.0, 0.0, 0.0, 0.0});
  el_heat.assign(n_el, 0.0);
  el_reweighted.assign(n_el, 0.0);
  el_work.assign(n_el, {0.0, 0.0});
  el_jratio.assign(n_el, 1.0);
  eroded.assign(n_el, 0);
  f_el.assign(n_el, {});
  sigma.assign(4 * n_el, {0.0, 0.0, 0.0, 0.0});
  qp_mass.assign(4 * n_el, 0.0);
  state.assign(4 * n_el, mat::PointState{});
  parallel = n_el >= 1000 && omp_get_max_threads() > 1;
}

/// Lumped (row-sum) mass, element masses, point masses, initial states:
/// m_a = Σ_q ρ0 N_a(ξ_q) dV_q.
void ExplicitSolver::Impl::setup_masses_and_states() {
  for (std::size_t e = 0; e < n_el; ++e) {
    const int b = el_body[e];
    const double rho0 = problem.bodies[b].material.rho0;
    double ex[4], ey[4];
    gather(e, x, ex, ey);
    const ElementGeometry g = element_geometry(ex, ey, axi);
    if (g.min_det <= 0.0) throw std::logic_error("fem: inverted element in the initial mesh");
    for (int q = 0; q < 4; ++q) {
      const double mq = rho0 * g.dV[q];
      qp_mass[4 * e + q] = mq;
      el_mass[e] += mq;
      double xq = 0.0, yq = 0.0;
      for (int k = 0; k < 4; ++k) {
        el_node_mass[e][k] += mq * q1.N[q][k];
        xq += q1.N[q][k] * ex[k];
        yq += q1.N[q][k] * ey[k];
      }
      const double T0 = layout.temperature ? layout.temperature(xq, yq) : problem.bodies[b].temperature;
      state[4 * e + q] = models[b].initial_state(T0);
    }
    for (int k = 0; k < 4; ++k) {
      mass[conn[e][k]] += el_node_mass[e][k];
      node_body[conn[e][k]] = b;
    }
    el_length[e] = characteristic_length(ex, ey, g.min_det);
  }
}

/// Node → element adjacency (for a race-free, deterministic force gather),
/// and each node's count of live elements (none is eroded yet: no orphan).
void ExplicitSolver::Impl::setup_adjacency() {
  adj_start.assign(n_nodes + 1, 0);
  for (const auto& c : conn)
    for (unsigned n : c) ++adj_start[n + 1];
  for (std::size_t i = 0; i < n_nodes; ++i) adj_start[i + 1] += adj_start[i];
  adj_item.resize(adj_start.back());
  std::vector<unsigned> fill(adj_start.begin(), adj_start.end() - 1);
  for (std::size_t e = 0; e < n_el; ++e)
    for (unsigned k = 0; k < 4; ++k) adj_item[fill[conn[e][k]]++] = static_cast<unsigned>(4 * e + k);
  active_elements.assign(n_nodes, 0);
  for (const auto& c : conn)
    for (unsigned n : c) ++active_elements[n];
  orphan.assign(n_nodes, 0);
}

/// Initial velocities and boundary conditions: the impact's particle moving
/// at −v, its substrate held at the base (and sides); or the blocks' own
/// velocities, uniaxial strain and a driven left end.
void ExplicitSolver::Impl::setup_boundary_conditions() {
  if (layout.blocks.empty()) {
    for (std::size_t i = 0; i < n_nodes; ++i)
      if (node_body[i] == 0) v[i] = {0.0, -problem.impact_velocity};
  } else {
    // Each block's velocity on its nodes (blocks do not share nodes).
    for (std::size_t i = 0; i < n_nodes; ++i)
      for (const Block& blk : layout.blocks) {
        const double eps = 1e-9 * (blk.x1 - blk.x0);
        if (node_body[i] == blk.body && x[i][0] >= blk.x0 - eps && x[i][0] <= blk.x1 + eps &&
            x[i][1] >= blk.y0 - eps && x[i][1] <= blk.y1 + eps)
          v[i] = {blk.vx, blk.vy};
      }
  }
  hold_supports();
  for (std::size_t i = 0; i < n_nodes; ++i)
    for (int c = 0; c < 2; ++c)
      if (fixed[i][c]) v[i][c] = v_fixed[i][c];
}

/// The held components: the substrate's base (and sides, or all of it when
/// rigid), the blocks' uniaxial strain and driven end, the axis.
void ExplicitSolver::Impl::hold_supports() {
  const internal::FlatMesh& m = mesh_io.mesh();
  if (layout.blocks.empty()) {
    if (problem.fix_base)
      for (unsigned n : m.base_nodes) hold(n, 0, 0.0), hold(n, 1, 0.0);
    if (problem.fix_sides)
      for (unsigned n : m.side_nodes) hold(n, 0, 0.0);
    if (problem.rigid_substrate)
      for (std::size_t i = 0; i < n_nodes; ++i)
        if (node_body[i] == 1) hold(static_cast<unsigned>(i), 0, 0.0), hold(static_cast<unsigned>(i), 1, 0.0);
  } else {
    if (layout.uniaxial_x)
      for (std::size_t i = 0; i < n_nodes; ++i) hold(static_cast<unsigned>(i), 1, 0.0);
    if (layout.drive_left)
      for (unsigned n : m.left_nodes) hold(n, 0, layout.drive_velocity);
  }
  if (axi)
    for (unsigned n : m.axis_nodes) hold(n, 0, 0.0);
}

// ---- one step --------------------------------------------------------------

bool ExplicitSolver::Impl::step() {
  if (!clock.failure.empty()) return false;
  if (!take_trial_positions()) return false;  // 1.–2.
  double dt_stable = internal_forces();       // 3.
  const double dt_heat = conduct_heat();      // 3b.
  contact_forces();                           // 4.
  finish_step();                              // 5.
  absorb();                                   // 5b.
  clock.t += clock.dt;
  ++clock.steps;
  if (problem.options.erosion) erode_elements(dt_stable);  // 6.
  if (problem.options.rezone && clock.steps % problem.options.rezone_interval == 0)
    rezone(dt_stable);  // 7.
  if (problem.options.remesh && !remesh(dt_stable)) return false;  // 8.
  dt_stable = std::min(dt_stable, dt_heat);
  if (!state_is_finite(dt_stable)) return false;
  return choose_next_step(dt_stable);
}

// 1. Half-step velocity and new positions.
void ExplicitSolver::Impl::integrate() {
  const double dt = clock.dt;
  const double h = 0.5 * dt;
#pragma omp parallel for schedule(static) if (parallel)
  for (std::size_t i = 0; i < n_nodes; ++i)
    for (int c = 0; c < 2; ++c) {
      v[i][c] = fixed[i][c] ? v_fixed[i][c] : v[i][c] + h * a[i][c];
      x[i][c] += dt * v[i][c];
    }
}

// 5. New accelerations and the velocity at the end of the step.
void ExplicitSolver::Impl::finish_step() {
  const double dt = clock.dt;
  const double h = 0.5 * dt;
#pragma omp parallel for schedule(static) if (parallel)
  for (std::size_t i = 0; i < n_nodes; ++i) {
    double w_ext = 0.0;
    for (int c = 0; c < 2; ++c) {
      if (fixed[i][c]) {
        // The support supplies f_int − f_con; its power with the held velocity.
        w_ext += (f_int[i][c] - f_con[i][c]) * v_fixed[i][c] * dt;
        a[i][c] = 0.0;
        v[i][c] = v_fixed[i][c];
      } else if (orphan[i]) {
        a[i][c] = v[i][c] = 0.0;  // no mass left: out of the model
      } else {
        a[i][c] = (f_con[i][c] - f_int[i][c]) / mass[i];
        v[i][c] += h * a[i][c];
      }
    }
    node_work_ext[i] = w_ext;
  }
  // Summed in node order, not by an OpenMP reduction: the same bits for any
  // thread count.
  for (double w : node_work_ext) work.external += w;
}

}  // namespace cs::fem
