// Johnson–Cook flow stress (seed Eq. 10) and its radial return.
//
//   σY(εp, ε̇p, T) = [A + B εp^n] [1 + C ln ε̇*] [1 − T*^m],
//   ε̇* = max(ε̇p/ε̇0, 1),   T* = clamp((T − T0)/(Tm − T0), 0, 1).
//
// The clamps are the usual ones (Johnson & Cook 1983; LS-DYNA *MAT_015): below
// the reference rate the rate term is 1 rather than negative, below room
// temperature there is no thermal hardening, at T ≥ Tm there is no strength.
#pragma once

#include "cs/mat/material_params.hpp"

#include <algorithm>
#include <cmath>

namespace cs::mat {

/// Result of the scalar J2 return: the plastic strain increment that puts the
/// updated von Mises stress q = q_trial − 3G Δεp on the yield surface.
struct ReturnMapping {
  double delta_eqps = 0.0;    ///< Δεp [-]
  double yield_stress = 0.0;  ///< σY at (εp + Δεp, Δεp/dt, T) [Pa]
  int iterations = 0;         ///< Newton (with bisection safeguard) iterations
};

class JohnsonCookFlow {
public:
  JohnsonCookFlow() = default;
  JohnsonCookFlow(const JohnsonCookParams& p, double T_ref, double T_melt)
      : p_(p), T_ref_(T_ref), T_melt_(T_melt) {}

  /// Homologous temperature T*, clamped to [0, 1].
  double homologous_temperature(double T) const {
    return std::clamp((T - T_ref_) / (T_melt_ - T_ref_), 0.0, 1.0);
  }

  /// Thermal factor 1 − T*^m.
  double thermal_factor(double T) const {
    const double ts = homologous_temperature(T);
    return ts > 0.0 ? 1.0 - std::pow(ts, p_.m) : 1.0;
  }

  /// Rate factor 1 + C ln(max(ε̇p/ε̇0, 1)).
  double rate_factor(double eqps_rate) const {
    const double ratio = eqps_rate / p_.eps_dot0;
    return ratio > 1.0 ? 1.0 + p_.C * std::log(ratio) : 1.0;
  }

  /// Strain-hardening factor A + B εp^n.
  double hardening_factor(double eqps) const {
    return p_.A + (eqps > 0.0 ? p_.B * std::pow(eqps, p_.n) : 0.0);
  }

  /// A floor under σY(εp, 0, T) for every εp ≥ 0 that needs no pow: with
  /// B ≥ 0 the hardening factor is ≥ A, and on T* ∈ [0, 1] the thermal factor
  /// 1 − T*^m ≥ min(m, 1) (1 − T*) (T*^m ≤ T* for m ≥ 1; for 0 < m < 1 T*^m
  /// lies under its tangent 1 + m (T* − 1), Bernoulli). Shrunk by 1e-12 against
  /// the rounding of pow; 0 where B < 0 or m ≤ 0. A trial stress at or under it
  /// is elastic without evaluating σY: the same decision as the full test.
  double yield_floor(double T) const {
    if (p_.B < 0.0 || !(p_.m > 0.0)) return 0.0;
    return (1.0 - 1e-12) * p_.A * std::min(p_.m, 1.0) * (1.0 - homologous_temperature(T));
  }
  /// Flow stress σY(εp, ε̇p, T), seed Eq. 10 [Pa].
  double yield_stress(double eqps, double eqps_rate, double T) const {
    return hardening_factor(eqps) * rate_factor(eqps_rate) * thermal_factor(T);
  }

  /// Solves q_trial − 3G Δεp − σY(εp + Δεp, Δεp/dt, T) = 0 for Δεp.
  /// The residual falls monotonically in Δεp and changes sign on
  /// [0, q_trial/3G], so a Newton iteration kept inside that bracket by
  /// bisection always converges, also where dσY/dεp is unbounded (εp → 0, n < 1).
  /// Call only for q_trial > σY(εp, 0, T) (a plastic step) and T < Tm.
  ReturnMapping radial_return(double q_trial, double shear_modulus, double eqps, double dt,
                              double T) const;

  const JohnsonCookParams& params() const { return p_; }
  double T_ref() const { return T_ref_; }
  double T_melt() const { return T_melt_; }

private:
  JohnsonCookParams p_;
  double T_ref_ = 300.0;
  double T_melt_ = 1.0e9;
};

}  // namespace cs::mat
