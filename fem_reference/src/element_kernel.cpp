// The element kernel: internal forces of the Q1 element with mean dilatation
// (B-bar), the material update at its Gauss points and the bulk viscosity.
//
// For each element, from the nodal velocities v^{n+½} and positions x^{n+1}:
//   1. the velocity gradient L = ∇v at the Gauss points of the mid-step
//      configuration x^{n+½} = x^{n+1} − ½Δt v^{n+½} (the rates are those of
//      the step, Belytschko, Liu & Moran 2000, §4.9), with the hoop rate v_r/r
//      in axisymmetry;
//   2. the B-bar correction: the volumetric rate tr D at each point replaced
//      by its element mean tr D̄ = ∫ tr D dV / ∫ dV (Nagtegaal, Parks & Rice
//      1974; Hughes 1980), so that isochoric plastic flow does not lock;
//   3. the shared material update (cs/mat/material_model.hpp) with the strain
//      increment D Δt and spin increment W Δt;
//   4. the bulk viscosity on compression (tr D̄ < 0), von Neumann–Richtmyer
//      quadratic + linear (Wilkins 1980): q = ρ l (C0 l tr D̄² − C1 c tr D̄); its
//      work −q tr D̄ Δt heats the points;
//   5. the nodal forces f_a = ∫ s ∇N_a dV (+ hoop) − p̄ ∫ div N_a dV at x^{n+1},
//      with p̄ the element mean of the EOS pressure plus q;
//   6. the element's stable step with the viscosity's share,
//      Δt_e = l / (Q + sqrt(Q² + c²)), Q = C1 c + C0 l |tr D̄|.
// The element forces are then gathered to the nodes through the node →
// element adjacency, which is race-free and gives the same sum order for any
// number of threads.
#include "solver_state.hpp"

#include "q1_element.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cs::fem {

using internal::ElementGeometry;
using internal::q1;

namespace {

/// The velocity gradient at the Gauss points of the mid-step configuration
/// and the element means of the volumetric rate (steps 1–2).
struct ElementRates {
  double L[4][2][2];  // [qp] ∂v_i/∂x_j
  double hoop[4];     // v_r / r (axisymmetry), else 0
  double tr[4];       // tr D at the point
  double tr_mean;     // ∫ tr D dV / ∫ dV at x^{n+½}
  double vol_mid;     // ∫ dV at x^{n+½}
  double vol;         // ∫ dV at x^{n+1}
};

ElementRates element_rates(const ElementGeometry& gm, const ElementGeometry& g, const double (&vx)[4],
                           const double (&vy)[4], bool axi) {
  ElementRates R;
  R.vol_mid = 0.0, R.tr_mean = 0.0, R.vol = 0.0;
  for (int q = 0; q < 4; ++q) {
    double l00 = 0, l01 = 0, l10 = 0, l11 = 0, vr = 0;
    for (int k = 0; k < 4; ++k) {
      l00 += vx[k] * gm.gx[q][k];
      l01 += vx[k] * gm.gy[q][k];
      l10 += vy[k] * gm.gx[q][k];
      l11 += vy[k] * gm.gy[q][k];
      vr += vx[k] * q1.N[q][k];
    }
    R.L[q][0][0] = l00, R.L[q][0][1] = l01, R.L[q][1][0] = l10, R.L[q][1][1] = l11;
    R.hoop[q] = axi ? vr / gm.r[q] : 0.0;
    R.tr[q] = l00 + l11 + R.hoop[q];
    R.tr_mean += R.tr[q] * gm.dV[q];
    R.vol_mid += gm.dV[q];
    R.vol += g.dV[q];
  }
  R.tr_mean /= R.vol_mid;
  return R;
}

/// Step 5: f_a = ∫ s ∇N_a dV (+ hoop) − p̄ ∫ div N_a dV (the B-bar form), with
/// the deviatoric stress s (xx, yy, xy, zz) at the points.
void bbar_forces(const ElementGeometry& g, const double (&s_loc)[4][4], double p_bar, bool axi,
                 std::array<double, 8>& fe) {
  fe.fill(0.0);
  for (int q = 0; q < 4; ++q) {
    const double dv = g.dV[q];
    for (int k = 0; k < 4; ++k) {
      const double gx = g.gx[q][k], gy = g.gy[q][k];
      const double h = axi ? q1.N[q][k] / g.r[q] : 0.0;
      fe[2 * k] += dv * (s_loc[q][0] * gx + s_loc[q][2] * gy + s_loc[q][3] * h - p_bar * (gx + h));
      fe[2 * k + 1] += dv * (s_loc[q][2] * gx + s_loc[q][1] * gy - p_bar * gy);
    }
  }
}

}  // namespace

// 3. Internal forces; returns the stable step of the new configuration.
double ExplicitSolver::Impl::internal_forces() {
  const double step_dt = clock.dt;
  double dt_min = std::numeric_limits<double>::max();
  // One parallel region for the element loop and the nodal gather: each
  // region's fork and join costs, most on a loaded machine. The element loop
  // is split into one contiguous part per thread, the same from step to step
  // and cut by cost (cs/parallel/balanced_split.hpp): the plastic elements
  // (Newton returns) and the eroded ones (skipped) crowd in the particle and
  // under it, which an equal split gives to one thread, and a dynamic split
  // moves half the elements' point state to the other core every step. Each
  // element writes only its own forces and works, so the split changes no
  // result.
  if (parallel) {
    // Estimated cost: an element whose points stayed elastic in the last step
    // 4, one with plastic work 16 (the Newton returns and their pow calls took
    // about 55 % of a step at r = 20, 780 m/s, 1 thread), an eroded one 1.
    element_split.rebuild(static_cast<long long>(n_el), omp_get_max_threads(), [&](long long ee) {
      const auto e = static_cast<std::size_t>(ee);
      return eroded[e] ? 1 : el_work[e][0] > 0.0 ? 16 : 4;
    });
  }
#pragma omp parallel if (parallel) reduction(min : dt_min)
  {
    const auto [begin, end] = element_split.mine(static_cast<long long>(n_el));
    const double start = omp_get_wtime();
    for (auto e = static_cast<std::size_t>(begin); e < static_cast<std::size_t>(end); ++e) {
      el_work[e] = {0.0, 0.0};
      if (eroded[e]) {
        f_el[e].fill(0.0);
        continue;
      }
      dt_min = std::min(dt_min, element_forces(e, step_dt, el_work[e][0], el_work[e][1]));
    }
    element_split.record(begin, end, omp_get_wtime() - start);
#pragma omp barrier  // the gather reads every element's forces
    // Gather element forces to the nodes.
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n_nodes; ++i) f_int[i] = gathered_force(i);
  }  // omp parallel
  // The works summed in element order, not by an OpenMP reduction (whose
  // association depends on the thread count): the same bits for any count.
  // The minimum is exact in any order.
  double w_plastic = 0.0, w_visc = 0.0;
  for (const auto& w : el_work) w_plastic += w[0], w_visc += w[1];
  work.plastic += w_plastic;
  work.viscous += w_visc;
  return dt_min;
}

/// One live element: its forces into f_el[e], its points' states and stresses
/// updated, its plastic and viscous work of the step added to w_plastic and
/// w_visc; returns its stable step.
double ExplicitSolver::Impl::element_forces(std::size_t e, double step_dt, double& w_plastic,
                                            double& w_visc) {
  const double C0 = problem.options.q_quadratic, C1 = problem.options.q_linear;
  const mat::MaterialModel& model = models[el_body[e]];
  double ex[4], ey[4], mx[4], my[4], vx[4], vy[4];
  for (int k = 0; k < 4; ++k) {
    const unsigned n = conn[e][k];
    ex[k] = x[n][0];
    ey[k] = x[n][1];
    vx[k] = v[n][0];
    vy[k] = v[n][1];
    mx[k] = ex[k] - 0.5 * step_dt * vx[k];
    my[k] = ey[k] - 0.5 * step_dt * vy[k];
  }
  const ElementGeometry gm = internal::element_geometry(mx, my, axi);  // x^{n+½}: rates
  const ElementGeometry g = internal::element_geometry(ex, ey, axi);   // x^{n+1}: forces

  // 1.–2. Velocity gradient at the points; mean dilatation over the element.
  const ElementRates R = element_rates(gm, g, vx, vy, axi);
  const double tr_mean = R.tr_mean;
  const double rho = el_mass[e] / R.vol;

  // 3. The shared material update at each Gauss point.
  double c_max = 0.0, p_dV = 0.0;
  double s_loc[4][4];  // deviatoric xx, yy, xy, zz
  for (int q = 0; q < 4; ++q) {
    mat::PointIncrement inc;
    const double corr = (tr_mean - R.tr[q]) / 3.0;
    const auto& L = R.L[q];
    inc.dD << L[0][0] + corr, 0.5 * (L[0][1] + L[1][0]), 0.0, 0.5 * (L[0][1] + L[1][0]),
        L[1][1] + corr, 0.0, 0.0, 0.0, R.hoop[q] + corr;
    inc.dD *= step_dt;
    const double w = 0.5 * (L[0][1] - L[1][0]) * step_dt;
    inc.dW << 0.0, w, 0.0, -w, 0.0, 0.0, 0.0, 0.0, 0.0;
    inc.dt = step_dt;
    inc.rho = rho;
    mat::PointState& st = state[4 * e + q];
    const mat::PointResponse r = model.update(inc, st);
    const mat::Mat3& sg = r.sigma;
    const double p = -sg.trace() / 3.0;
    s_loc[q][0] = sg(0, 0) + p;
    s_loc[q][1] = sg(1, 1) + p;
    s_loc[q][2] = sg(0, 1);
    s_loc[q][3] = sg(2, 2) + p;
    sigma[4 * e + q] = {sg(0, 0), sg(1, 1), sg(0, 1), sg(2, 2)};
    p_dV += p * g.dV[q];
    c_max = std::max(c_max, r.sound_speed);
    const double mq = rho * g.dV[q];
    el_reweighted[e] += (mq - qp_mass[4 * e + q]) * st.e_int;  // not work: a shift of weights
    qp_mass[4 * e + q] = mq;
    w_plastic += mq * r.plastic_work;
    el_heat[e] += mq * r.plastic_work;
  }
  el_jratio[e] = g.max_det > 0.0 ? g.min_det / g.max_det : 0.0;

  // 4. Bulk viscosity on compression only; its work q ε̇v heats the points
  // (MaterialModel::deposit_heat, the heat path of SPH's artificial viscosity).
  const double l = internal::characteristic_length(ex, ey, g.min_det);
  el_length[e] = l;
  double qv = 0.0;
  if (tr_mean < 0.0) {
    qv = rho * l * (C0 * l * tr_mean * tr_mean - C1 * c_max * tr_mean);
    const double de = -qv * tr_mean * step_dt / rho;
    for (int q = 0; q < 4; ++q) {
      mat::PointState& st = state[4 * e + q];
      models[el_body[e]].deposit_heat(st, de);
      sigma[4 * e + q][0] -= qv;
      sigma[4 * e + q][1] -= qv;
      sigma[4 * e + q][3] -= qv;
    }
    w_visc += -qv * tr_mean * step_dt * R.vol_mid;
    el_heat[e] += -qv * tr_mean * step_dt * R.vol_mid;
  }
  const double p_bar = p_dV / R.vol + qv;

  // 5. The B-bar nodal forces.
  bbar_forces(g, s_loc, p_bar, axi, f_el[e]);

  // 6. Stable step with the viscosity's effect (Δt = l / (Q + sqrt(Q² + c²))).
  const double Q = tr_mean < 0.0 ? C1 * c_max + C0 * l * (-tr_mean) : 0.0;
  el_dt[e] = l / (Q + std::sqrt(Q * Q + c_max * c_max));
  return el_dt[e];
}

/// After a rezone (rezone.cpp): the forces of the remapped stresses at the
/// moved nodes, with the element mean of the points' pressure (which holds
/// the step's bulk viscosity) as in step 5.
void ExplicitSolver::Impl::stress_forces(std::size_t e) {
  double ex[4], ey[4];
  gather(e, x, ex, ey);
  const ElementGeometry g = internal::element_geometry(ex, ey, axi);
  double s_loc[4][4], p_dV = 0.0, vol = 0.0;
  for (int q = 0; q < 4; ++q) {
    const auto& sg = sigma[4 * e + q];  // xx, yy, xy, zz
    const double p = -(sg[0] + sg[1] + sg[3]) / 3.0;
    s_loc[q][0] = sg[0] + p;
    s_loc[q][1] = sg[1] + p;
    s_loc[q][2] = sg[2];
    s_loc[q][3] = sg[3] + p;
    p_dV += p * g.dV[q];
    vol += g.dV[q];
  }
  bbar_forces(g, s_loc, p_dV / vol, axi, f_el[e]);
  const double l = internal::characteristic_length(ex, ey, g.min_det);
  if (el_length[e] > 0.0) el_dt[e] *= l / el_length[e];  // the sound speed of the last step
  el_length[e] = l;
  el_jratio[e] = g.max_det > 0.0 ? g.min_det / g.max_det : 0.0;
}

}  // namespace cs::fem
