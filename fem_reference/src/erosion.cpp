// Element erosion: the criterion and the ledger (see cs/fem/erosion.hpp for
// the criterion and its sources), and step 6 of the explicit solver, which
// applies them to the state after a step (explicit_solver.cpp).
#include "cs/fem/erosion.hpp"

#include "solver_state.hpp"

#include "q1_element.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace cs::fem {

const char* to_string(ErosionCause cause) {
  switch (cause) {
    case ErosionCause::none: return "none";
    case ErosionCause::distortion: return "distortion";
    case ErosionCause::time_step: return "time step";
    case ErosionCause::inversion: return "inversion";
    case ErosionCause::strain: return "plastic strain";
    case ErosionCause::damage: return "damage";
  }
  return "?";
}

ErosionCause erosion_cause(const ErosionCriterion& c, double jacobian_ratio, double dt_ratio,
                           double mean_eqps, double mean_damage) {
  // The order only names the cause when several hold at once.
  if (jacobian_ratio < c.min_jacobian_ratio) return ErosionCause::distortion;
  if (dt_ratio < c.min_dt_ratio) return ErosionCause::time_step;
  if (c.max_eqps > 0.0 && mean_eqps > c.max_eqps) return ErosionCause::strain;
  if (c.damage && mean_damage >= 1.0) return ErosionCause::damage;
  return ErosionCause::none;
}

std::array<int, 2> outward_edge(const std::array<std::array<double, 2>, 4>& x0, int k) {
  // The edges run round the cycle 0 → 1 → 3 → 2. Twice the signed area over
  // it is positive when that is counter-clockwise, and then the interior lies
  // left of each edge.
  double twice_area = 0.0;
  for (const auto& ed : internal::q1_edges) {
    const auto& a = x0[ed[0]];
    const auto& b = x0[ed[1]];
    twice_area += a[0] * b[1] - b[0] * a[1];
  }
  const int a = internal::q1_edges[k][0], b = internal::q1_edges[k][1];
  return twice_area > 0.0 ? std::array<int, 2>{a, b} : std::array<int, 2>{b, a};
}

std::string ErosionLedger::summary(const std::array<double, 2>& body_masses, double E0) const {
  std::string causes;
  for (int k = 1; k < n_erosion_causes; ++k)
    if (by_cause[k] > 0) {
      if (!causes.empty()) causes += ", ";
      causes += std::string(to_string(static_cast<ErosionCause>(k))) + " " + std::to_string(by_cause[k]);
    }
  const auto pct = [](double part, double whole) { return whole > 0.0 ? 100.0 * part / whole : 0.0; };
  char b[200];
  std::snprintf(b, sizeof b,
                "%zu elements%s%s%s, %.3g %% of the particle's mass, %.3g %% of the substrate's, "
                "%.3g %% of E0",
                elements, causes.empty() ? "" : " (", causes.c_str(), causes.empty() ? "" : ")",
                pct(body_mass[0], body_masses[0]), pct(body_mass[1], body_masses[1]),
                pct(energy(), E0));
  return b;
}

// ---- step 6 of the explicit solver ------------------------------------------

/// Removes element e (its stress, its share of the nodal masses) and books
/// its internal energy and the kinetic energy of that mass. Called between
/// steps (v = v^n, a = a^n): the accelerations of its nodes are recomputed
/// without its force and with their new masses, so the next half-step
/// velocity is that of the model without it. A node left without an element
/// (an orphan) has no mass left and drops out of the model and the contact.
void ExplicitSolver::Impl::erode(std::size_t e, ErosionCause cause) {
  if (eroded[e]) return;
  eroded[e] = 1;
  double ke = 0.0, ei = 0.0;
  for (int q = 0; q < 4; ++q) ei += qp_mass[4 * e + q] * state[4 * e + q].e_int;
  for (int k = 0; k < 4; ++k) {
    const unsigned n = conn[e][k];
    const double v2 = v[n][0] * v[n][0] + v[n][1] * v[n][1];
    if (--active_elements[n] == 0) {
      ke += 0.5 * mass[n] * v2;
      orphan[n] = 1;
      break_bond(n);  // its bond goes with it (contact.cpp: why not passed on)
      mass[n] = 0.0;
      v[n] = a[n] = f_int[n] = {0.0, 0.0};
      continue;
    }
    ke += 0.5 * el_node_mass[e][k] * v2;
    mass[n] -= el_node_mass[e][k];
    for (int c = 0; c < 2; ++c) {
      f_int[n][c] -= f_el[e][2 * k + c];
      if (!fixed[n][c]) a[n][c] = (f_con[n][c] - f_int[n][c]) / mass[n];
    }
  }
  f_el[e].fill(0.0);
  ledger.book(cause, el_body[e], el_mass[e], ke, ei, el_heat[e]);
  el_dt[e] = std::numeric_limits<double>::max();
  for (int q = 0; q < 4; ++q) sigma[4 * e + q] = {0.0, 0.0, 0.0, 0.0};
}

/// Erodes the elements that meet the criterion in the state after the step;
/// recomputes the stable step of what remains and rebuilds the contact
/// surfaces (contact.cpp).
void ExplicitSolver::Impl::erode_elements(double& dt_stable) {
  bool any = false;
  for (std::size_t e = 0; e < n_el; ++e) {
    if (eroded[e]) continue;
    double d = 0.0, ep = 0.0;
    for (int q = 0; q < 4; ++q) {
      d += 0.25 * state[4 * e + q].damage;
      ep += 0.25 * state[4 * e + q].eqps;
    }
    // The geometric stable step l/c_L0: without the bulk viscosity, whose
    // share spikes for a step where a contact impulse first hits an element.
    const double dt_geo =
        el_length[e] / problem.bodies[el_body[e]].material.longitudinal_wave_speed();
    const ErosionCause cause =
        erosion_cause(erosion_criterion, el_jratio[e], dt_geo / clock.dt_stable0, ep, d);
    if (cause != ErosionCause::none) {
      erode(e, cause);
      any = true;
    }
  }
  if (any) {
    dt_stable = *std::min_element(el_dt.begin(), el_dt.end());
    rebuild_surfaces();
  }
}

// ---- what erosion has removed, as the outcome layer reads it ----------------

std::size_t ExplicitSolver::n_eroded() const { return impl_->ledger.elements; }
double ExplicitSolver::eroded_mass() const { return impl_->ledger.mass; }
double ExplicitSolver::eroded_mass(int body) const { return impl_->ledger.body_mass[body == 0 ? 0 : 1]; }
double ExplicitSolver::initial_body_mass(int body) const {
  double m = 0.0;
  for (std::size_t e = 0; e < impl_->n_el; ++e)
    if (impl_->el_body[e] == body) m += impl_->el_mass[e];
  return m;
}
std::string ExplicitSolver::erosion_summary(double E0) const {
  return impl_->ledger.summary({initial_body_mass(0), initial_body_mass(1)}, E0);
}

}  // namespace cs::fem
