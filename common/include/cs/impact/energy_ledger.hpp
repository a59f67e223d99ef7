// The energy budget of a run, in the terms both methods book [J per metre of
// depth in plane strain, J in axisymmetry]. Each solver fills it; the budget
// error, the series columns and the record's energies are computed from it
// here, once.
#pragma once

#include "cs/io/result_record.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace cs::impact {

/// The record's energy terms (io::EnergyBudget: kinetic, internal, plastic,
/// thermal, viscous, contact, cohesive; viscous is SPH's artificial viscosity
/// and stress or FEM's bulk viscosity), and the sinks and external work that
/// close the budget. Its total_error_rel is left to record().
struct EnergyLedger : io::EnergyBudget {
  double absorbed = 0.0;   ///< taken out by an absorbing layer (SPH), cumulative
  double eroded = 0.0;     ///< carried out by eroded elements (FEM), cumulative
  double remap = 0.0;      ///< taken out by the remeshes' transfers (FEM), cumulative
  double external = 0.0;   ///< work done on the model by held supports, cumulative
  /// The energy in the model now: kinetic + Σ m e_int (stored, plastic and
  /// viscous heat) + contact + cohesive.
  double in_model = 0.0;

  /// |E(t) + absorbed + eroded + remap − E(0) − W_ext| / E(0): the sinks and
  /// the external work closed, what is left is the scheme's error.
  double error_rel(double e0) const {
    return e0 > 0.0 ? std::abs(in_model + absorbed + eroded + remap - e0 - external) / e0 : 0.0;
  }

  /// The record's energies, with the budget error against E0 = e0.
  io::EnergyBudget record(double e0) const {
    io::EnergyBudget b = *this;
    b.total_error_rel = error_rel(e0);
    return b;
  }
};

/// A budget error beyond this share of E0 is a numerical blow-up, not a
/// scheme's error: the largest error of a run that completed sanely is 11 %
/// (FEM, RZ, 900 m/s, r = 20, results/mixed_mode.md), and the blow-ups seen
/// reached 57 % (an FEM substrate element at 125 ns) and 5e7.
inline constexpr double kBlowUpEnergyError = 0.2;

/// "" while the budget holds; else the diagnosis of a blow-up: the error, and
/// the term that changed most since the sample `before` (where it went).
inline std::string energy_blow_up(const EnergyLedger& now, const EnergyLedger& before, double e0) {
  const double error = now.error_rel(e0);
  if (!(error > kBlowUpEnergyError) || !(e0 > 0.0)) return "";
  const struct { const char* name; double now, before; } terms[] = {
      {"kinetic", now.kinetic, before.kinetic},    {"internal", now.internal, before.internal},
      {"plastic", now.plastic, before.plastic},    {"viscous", now.viscous, before.viscous},
      {"contact", now.contact, before.contact},    {"cohesive", now.cohesive, before.cohesive},
      {"absorbed", now.absorbed, before.absorbed}, {"eroded", now.eroded, before.eroded},
      {"remap", now.remap, before.remap},
      {"external", now.external, before.external}};
  const auto* worst = &terms[0];
  for (const auto& t : terms)
    if (std::abs(t.now - t.before) > std::abs(worst->now - worst->before)) worst = &t;
  char text[256];
  std::snprintf(text, sizeof text,
                "numerical blow-up: the energy budget is off by %.0f %% of E0 (more than %.0f %%); "
                "since the last sample the %s energy changed by %+.1f %% of E0",
                100.0 * error, 100.0 * kBlowUpEnergyError, worst->name,
                100.0 * (worst->now - worst->before) / e0);
  return text;
}

}  // namespace cs::impact
