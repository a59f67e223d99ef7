// Mie–Grüneisen equation of state with a linear Us–up Hugoniot (seed Eqs. 7–9).
//
//   p(ρ, e) = (1 − Γη/2) pH(η) + Γ ρ e,          η = ρ/ρ0 − 1,
//   pH(η)   = a0 η + b0 η² + c0 η³   (η > 0),    a0 η   (η ≤ 0, tension branch),
//   a0 = ρ0 c², b0 = a0 (2S − 1), c0 = a0 (3S² − 4S + 1).
//
// b0 and c0 are the Taylor coefficients of the exact Us = c + S up Hugoniot
// ρ0 c² χ/(1 − Sχ)², χ = η/(1 + η); on that Hugoniot e = pH η/(2ρ), so the
// Γ terms cancel and p = pH exactly (used by hugoniot.cpp).
// e is the specific internal energy [J/kg] measured from the reference state.
#pragma once

#include "cs/mat/material_params.hpp"

#include <algorithm>

namespace cs::mat {

class MieGruneisen {
public:
  MieGruneisen() = default;
  MieGruneisen(const MieGruneisenParams& p, double rho0)
      : rho0_(rho0), gamma_(p.gamma0), c0_(p.c0), a0_(rho0 * p.c0 * p.c0),
        b0_(a0_ * (1.0 + 2.0 * (p.S - 1.0))),
        c3_(a0_ * (2.0 * (p.S - 1.0) + 3.0 * (p.S - 1.0) * (p.S - 1.0))) {}

  /// Hugoniot reference pressure pH(η), seed Eq. 8 [Pa].
  double hugoniot_pressure(double eta) const {
    return eta > 0.0 ? eta * (a0_ + eta * (b0_ + eta * c3_)) : a0_ * eta;
  }

  /// The energy-independent part A(ρ) = (1 − Γη/2) pH(η), so that p = A + Γ ρ e.
  double cold_pressure(double rho) const {
    const double eta = rho / rho0_ - 1.0;
    return (1.0 - 0.5 * gamma_ * eta) * hugoniot_pressure(eta);
  }

  /// Pressure p(ρ, e), seed Eq. 7 [Pa].
  double pressure(double rho, double e) const { return cold_pressure(rho) + gamma_ * rho * e; }

  /// Isentropic bulk sound speed squared, c² = ∂p/∂ρ|e + (p/ρ²) ∂p/∂e|ρ [m²/s²];
  /// equals c0² at the reference state.
  double bulk_sound_speed_sq(double rho, double e) const {
    const double eta = rho / rho0_ - 1.0;
    const double pH = hugoniot_pressure(eta);
    const double dpH = eta > 0.0 ? a0_ + eta * (2.0 * b0_ + 3.0 * eta * c3_) : a0_;
    const double dA_drho = (-0.5 * gamma_ * pH + (1.0 - 0.5 * gamma_ * eta) * dpH) / rho0_;
    const double p = pressure(rho, e);
    // The floor only guards the time step in extreme expansion; it is never
    // reached in the states of a metal impact (c² ≈ c0²(1 − Γη) + … there).
    return std::max(dA_drho + gamma_ * e + gamma_ * p / rho, 1.0e-6 * c0_ * c0_);
  }

  double gamma() const { return gamma_; }
  double rho0() const { return rho0_; }
  double c0() const { return c0_; }

private:
  double rho0_ = 1.0, gamma_ = 0.0, c0_ = 0.0, a0_ = 0.0, b0_ = 0.0, c3_ = 0.0;
};

}  // namespace cs::mat
