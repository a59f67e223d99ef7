// Shock state of a symmetric planar impact computed from the material's EOS.
#pragma once

#include "cs/mat/material_params.hpp"

namespace cs::mat {

struct ShockState {
  double impact_velocity = 0.0;    ///< closing speed of the two slabs [m/s]
  double particle_velocity = 0.0;  ///< up = v/2 (symmetric impact) [m/s]
  double shock_velocity = 0.0;     ///< Us from mass conservation, up/χ [m/s]
  double pressure = 0.0;           ///< shocked pressure [Pa]
  double compression = 0.0;        ///< η = ρ/ρ0 − 1 [-]
  double density = 0.0;            ///< shocked density [kg/m³]
};

/// Solves the Rankine–Hugoniot jump conditions with the Mie–Grüneisen EOS
/// (seed Eqs. 7–9) for a slab of `m` hitting an identical slab at `impact_velocity`.
ShockState symmetric_impact_shock(const MaterialParams& m, double impact_velocity);

/// Largest impact speed symmetric_impact_shock solves for: the one that
/// shocks `m` to the fit's compression limit η = 0.5 [m/s].
double max_symmetric_impact_velocity(const MaterialParams& m);

/// The linear Us–up relation itself, P = ρ0 (c + S up) up (DESIGN.md reference table).
ShockState linear_us_up_shock(const MaterialParams& m, double impact_velocity);

}  // namespace cs::mat
