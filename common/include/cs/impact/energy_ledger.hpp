// The energy budget of a run, in the terms both methods book [J per metre of
// depth in plane strain, J in axisymmetry]. Each solver fills it; the budget
// error, the series columns and the record's energies are computed from it
// here, once.
#pragma once

#include <cmath>

namespace cs::impact {

struct EnergyLedger {
  double kinetic = 0.0;
  double internal = 0.0;   ///< stored elastic + volumetric (EOS) energy
  double plastic = 0.0;    ///< plastic work, cumulative
  double thermal = 0.0;    ///< Taylor–Quinney share of the plastic work
  double viscous = 0.0;    ///< numerical dissipation (SPH AV + artificial stress, FEM bulk viscosity), cumulative
  double contact = 0.0;    ///< energy stored in the penalty springs now
  double cohesive = 0.0;   ///< work against the cohesive tractions, cumulative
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
};

}  // namespace cs::impact
