// The per-point update of DESIGN.md, in the order given there.
#include "cs/mat/material_model.hpp"

#include "cs/mat/johnson_cook_damage.hpp"
#include "cs/mat/objective_rate.hpp"

#include <algorithm>
#include <cmath>

namespace cs::mat {

MaterialModel::MaterialModel(const MaterialParams& params, const ModelOptions& options)
    : params_(params), options_(options),
      flow_(params.jc, params.T_ref, params.T_melt), eos_(params.eos, params.rho0) {}

PointState MaterialModel::initial_state(double T0) const {
  PointState st;
  st.T = T0;
  return st;
}

PointResponse MaterialModel::update(const PointIncrement& inc, PointState& st) const {
  const double G = params_.shear_modulus;
  const double rho = inc.rho;

  // 1. Objective rotation of the stored deviatoric stress (Hughes–Winget).
  const Mat3 s_old = rotate_objectively(st.s, inc.dW);

  // 2. Elastic trial: s_trial = s + 2G dev(dD).
  const Mat3 dD_dev = deviator(inc.dD);
  Mat3 s = s_old + 2.0 * G * dD_dev;

  // 3. Johnson–Cook radial return (J2 flow, associated, isotropic hardening).
  double delta_eqps = 0.0, flow_stress = 0.0;
  if (options_.plasticity) {
    const double q_trial = von_mises(s);
    if (st.T >= params_.T_melt) {
      s.setZero();  // molten: no deviatoric strength
    } else if (q_trial > flow_.yield_floor(st.T) &&
               q_trial > flow_.yield_stress(st.eqps, 0.0, st.T)) {
      const ReturnMapping rm = flow_.radial_return(q_trial, G, st.eqps, inc.dt, st.T);
      delta_eqps = rm.delta_eqps;
      flow_stress = rm.yield_stress;
      s *= rm.yield_stress / q_trial;  // scale back along the trial direction
      st.eqps += delta_eqps;
    }
  }

  // 4–5. Internal energy and Mie–Grüneisen pressure, implicit in p:
  //   e⁺ = e + (s̄ : dD)/ρ − ½ (p + p⁺) tr(dD)/ρ,  p⁺ = A(ρ) + Γ ρ e⁺,
  // which is linear in e⁺ and solved in closed form.
  const double dev_work = 0.5 * double_dot(s_old + s, dD_dev) / rho;
  const double vol = inc.dD.trace();
  const double A = eos_.cold_pressure(rho);
  const double Gamma = eos_.gamma();
  st.e_int = (st.e_int + dev_work - 0.5 * (st.p + A) * vol / rho) / (1.0 + 0.5 * Gamma * vol);
  st.p = A + Gamma * rho * st.e_int;

  // 6. Adiabatic heating from plastic work (Taylor–Quinney β).
  const double plastic_work = flow_stress * delta_eqps / rho;  // J/kg
  st.T += params_.taylor_quinney * plastic_work / params_.specific_heat;

  // 7. Johnson–Cook damage, ΔD = Δεp/εf (seed Eqs. 11–12).
  if (delta_eqps > 0.0 && !st.failed) {
    const double triax = stress_triaxiality(st.p, flow_stress);
    const double rate_ratio = delta_eqps / (inc.dt * params_.jc.eps_dot0);
    const double eps_f = jc_failure_strain(params_.damage, triax, rate_ratio,
                                           flow_.homologous_temperature(st.T));
    st.damage = std::min(1.0, st.damage + delta_eqps / eps_f);
    st.failed = st.damage >= 1.0;
  }

  st.s = s;
  PointResponse out;
  double p_eff = st.p;
  Mat3 s_eff = s;
  if (options_.damage_mode == DamageMode::degrade) {
    if (st.failed) {
      s_eff.setZero();
      p_eff = std::max(p_eff, 0.0);  // a failed point carries no tension
    } else {
      s_eff *= 1.0 - st.damage;
    }
  }
  out.sigma = s_eff - p_eff * Mat3::Identity();
  const double c_bulk_sq = eos_.bulk_sound_speed_sq(rho, st.e_int);
  out.sound_speed = std::sqrt(c_bulk_sq + 4.0 * G / (3.0 * rho));
  out.plastic_work = plastic_work;
  return out;
}

void MaterialModel::update_n(std::size_t n, const PointIncrement* inc, PointState* state,
                             PointResponse* response) const {
  for (std::size_t i = 0; i < n; ++i) response[i] = update(inc[i], state[i]);
}

}  // namespace cs::mat
