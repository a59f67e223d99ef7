// The energy budget of a run, in the terms both methods book [J per metre of
// depth in plane strain, J in axisymmetry]. Each solver fills it; the budget
// error, the series columns and the record's energies are computed from it
// here, once.
#pragma once

#include "cs/io/result_record.hpp"

#include <cmath>

namespace cs::impact {

/// The record's energy terms (io::EnergyBudget: kinetic, internal, plastic,
/// thermal, viscous, contact, cohesive; viscous is SPH's artificial viscosity
/// and stress or FEM's bulk viscosity), and the sinks and external work that
/// close the budget. Its total_error_rel is left to record().
struct EnergyLedger : io::EnergyBudget {
  double absorbed = 0.0;   ///< taken out by an absorbing layer (SPH), cumulative
  double eroded = 0.0;     ///< carried out by eroded elements (FEM), cumulative
  double external = 0.0;   ///< work done on the model by held supports, cumulative
  /// The energy in the model now: kinetic + Σ m e_int (stored, plastic and
  /// viscous heat) + contact + cohesive.
  double in_model = 0.0;

  /// |E(t) + absorbed + eroded − E(0) − W_ext| / E(0): the sinks and the
  /// external work closed, what is left is the scheme's error.
  double error_rel(double e0) const {
    return e0 > 0.0 ? std::abs(in_model + absorbed + eroded - e0 - external) / e0 : 0.0;
  }

  /// The record's energies, with the budget error against E0 = e0.
  io::EnergyBudget record(double e0) const {
    io::EnergyBudget b = *this;
    b.total_error_rel = error_rel(e0);
    return b;
  }
};

}  // namespace cs::impact
