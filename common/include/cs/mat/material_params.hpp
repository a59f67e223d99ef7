// Parameter sets of the shared material model: Johnson–Cook flow stress
// (seed Eq. 10), Johnson–Cook damage (seed Eqs. 11–12), Mie–Grüneisen EOS
// (seed Eqs. 7–9) and the thermal and elastic constants that tie them together.
#pragma once

#include <string>

namespace cs::mat {

/// Johnson–Cook flow stress σY = [A + B εp^n][1 + C ln ε̇*][1 − T*^m]  (seed Eq. 10).
struct JohnsonCookParams {
  double A = 0.0;         ///< initial yield stress [Pa]
  double B = 0.0;         ///< hardening modulus [Pa]
  double n = 1.0;         ///< hardening exponent [-]
  double C = 0.0;         ///< strain-rate coefficient [-]
  double m = 1.0;         ///< thermal-softening exponent [-]
  double eps_dot0 = 1.0;  ///< reference strain rate ε̇0 [1/s]; not in the seed, 1 s⁻¹ (DESIGN.md)
};

/// Johnson–Cook failure strain εf = [d1 + d2 exp(d3 σ*)][1 + d4 ln ε̇*][1 + d5 T*] (seed Eq. 12).
struct JohnsonCookDamageParams {
  double d1 = 0.0, d2 = 0.0, d3 = 0.0, d4 = 0.0, d5 = 0.0;
};

/// Linear-Us–up Mie–Grüneisen EOS (seed Eqs. 7–9): Us = c0 + S up.
struct MieGruneisenParams {
  double c0 = 0.0;      ///< bulk sound speed, intercept of the Us–up line [m/s]
  double S = 0.0;       ///< slope of the Us–up line [-]
  double gamma0 = 0.0;  ///< Grüneisen parameter Γ [-]
};

/// A complete material: the one record every solver reads.
struct MaterialParams {
  std::string name;       ///< library key, e.g. "aluminium-seed"
  std::string source;     ///< literature source of the numbers
  double rho0 = 0.0;           ///< reference density [kg/m³]
  double shear_modulus = 0.0;  ///< G [Pa]
  double specific_heat = 0.0;  ///< c_p [J/(kg K)]
  double T_ref = 300.0;        ///< JC reference (room) temperature T0 in T* [K]
  double T_melt = 0.0;         ///< melting temperature Tm [K]
  double taylor_quinney = 0.9; ///< fraction β of plastic work turned into heat [-]
  /// k [W/(m K)] of Fourier conduction inside a body (the solvers' heat
  /// conduction, docs/design.md); 0: adiabatic, as in the seed.
  double thermal_conductivity = 0.0;
  JohnsonCookParams jc;
  JohnsonCookDamageParams damage;
  MieGruneisenParams eos;

  /// Bulk modulus at the reference state, K = ρ0 c0² [Pa].
  double bulk_modulus() const { return rho0 * eos.c0 * eos.c0; }
  /// Young's modulus from K and G [Pa].
  double youngs_modulus() const {
    const double K = bulk_modulus(), G = shear_modulus;
    return 9.0 * K * G / (3.0 * K + G);
  }
  /// Poisson's ratio from K and G [-].
  double poisson_ratio() const {
    const double K = bulk_modulus(), G = shear_modulus;
    return (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G));
  }
  /// Thermal diffusivity at the reference density, k/(ρ0 c_p) [m²/s].
  double thermal_diffusivity() const { return thermal_conductivity / (rho0 * specific_heat); }
  /// Longitudinal (P-wave) speed at the reference state, sqrt((K + 4G/3)/ρ0) [m/s].
  double longitudinal_wave_speed() const;
};

}  // namespace cs::mat
