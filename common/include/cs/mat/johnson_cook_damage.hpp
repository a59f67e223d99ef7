// Johnson–Cook damage (seed Eqs. 11–12; Johnson & Cook 1985).
//
//   εf = [d1 + d2 exp(d3 σ*)] [1 + d4 ln ε̇*] [1 + d5 T*],   ΔD = Δεp / εf,
//
// σ* = −p/σeq is the stress triaxiality (mean stress over von Mises stress),
// ε̇* = max(ε̇p/ε̇0, 1) and T* the homologous temperature of the flow model.
// D ≥ 1 marks failure.
#pragma once

#include "cs/mat/material_params.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cs::mat {

/// Failure strain εf of seed Eq. 12 at triaxiality σ*, rate ratio ε̇p/ε̇0 and
/// homologous temperature T*. Never below a tiny positive floor, so that
/// ΔD = Δεp/εf stays finite for parameter sets with d1 < 0.
inline double jc_failure_strain(const JohnsonCookDamageParams& d, double triaxiality,
                                double rate_ratio, double T_star) {
  const double rate_term = 1.0 + d.d4 * std::log(std::max(rate_ratio, 1.0));
  const double eps_f =
      (d.d1 + d.d2 * std::exp(d.d3 * triaxiality)) * rate_term * (1.0 + d.d5 * T_star);
  return std::max(eps_f, 1.0e-12);
}

/// Stress triaxiality σ* = −p/σeq; zero where the deviatoric stress vanishes.
inline double stress_triaxiality(double pressure, double von_mises_stress) {
  return von_mises_stress > 0.0 ? -pressure / von_mises_stress : 0.0;
}

}  // namespace cs::mat
