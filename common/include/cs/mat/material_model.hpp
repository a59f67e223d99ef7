// The one per-point material update that both solvers call (DESIGN.md).
//
// Order inside update(): Hughes–Winget rotation of s → elastic trial →
// Johnson–Cook radial return (rate and thermal terms, Newton on Δεp) →
// internal energy → Mie–Grüneisen pressure → adiabatic heating (Taylor–Quinney)
// → Johnson–Cook damage. Artificial viscosity, contact and cohesion belong to
// the solvers; the heat of their numerical dissipation (SPH artificial
// viscosity and stress, FEM bulk viscosity) enters through deposit_heat, one
// convention for both.
#pragma once

#include "cs/mat/johnson_cook.hpp"
#include "cs/mat/material_params.hpp"
#include "cs/mat/mie_gruneisen.hpp"
#include "cs/mat/tensor.hpp"

#include <cstddef>

namespace cs::mat {

/// State carried per material point between steps.
struct PointState {
  Mat3 s = Mat3::Zero();  ///< deviatoric Cauchy stress [Pa]
  double p = 0.0;         ///< pressure, positive in compression [Pa]
  double eqps = 0.0;      ///< equivalent plastic strain εp [-]
  double T = 300.0;       ///< temperature [K]
  double damage = 0.0;    ///< JC damage D [-], ≥ 1 means failed
  double e_int = 0.0;     ///< specific internal energy from the reference state [J/kg]
  bool failed = false;    ///< D reached 1
};

/// Kinematics of one step at a point.
struct PointIncrement {
  Mat3 dD = Mat3::Zero();  ///< sym(L) Δt, strain increment
  Mat3 dW = Mat3::Zero();  ///< skew(L) Δt, spin increment
  double dt = 0.0;         ///< step [s]
  double rho = 0.0;        ///< density at the end of the step [kg/m³]
};

struct PointResponse {
  Mat3 sigma = Mat3::Zero();  ///< Cauchy stress s − p I (degraded if so configured) [Pa]
  double sound_speed = 0.0;   ///< longitudinal speed sqrt(c_bulk² + 4G/3ρ) for the time step [m/s]
  double plastic_work = 0.0;  ///< plastic work of this step per unit mass, σY Δεp/ρ [J/kg]
};

enum class DamageMode {
  indicator,  ///< D is accumulated and reported only (default, as in the seed's Fig. 4)
  degrade     ///< deviatoric stress scaled by (1 − D); failed points carry no shear and no tension
};

struct ModelOptions {
  bool plasticity = true;                        ///< false: linear elastic deviatoric response
  DamageMode damage_mode = DamageMode::indicator;
  /// The solvers conduct heat inside a body of this material (when k > 0);
  /// off: adiabatic, the seed's model (deck [simulation] heat_conduction).
  bool heat_conduction = false;
};

class MaterialModel {
public:
  explicit MaterialModel(const MaterialParams& params, const ModelOptions& options = {});

  /// Stress-free state at temperature T0 and reference density.
  PointState initial_state(double T0) const;

  /// Advances one point by one step; see the header comment for the order.
  PointResponse update(const PointIncrement& inc, PointState& state) const;

  /// Heat of numerical dissipation (artificial / bulk viscosity), de [J/kg]
  /// (SPH's pairwise split can give a point a negative share):
  /// into the internal energy and, as heat, into the temperature, dT = de/c_v.
  /// It stands for the entropy a shock makes, which a viscosity spreads over a
  /// few points but must not lose (von Neumann & Richtmyer 1950).
  void deposit_heat(PointState& state, double de) const {
    state.e_int += de;
    state.T += de / params_.specific_heat;
  }

  /// update() for n points; arrays of length n.
  void update_n(std::size_t n, const PointIncrement* inc, PointState* state,
                PointResponse* response) const;

  const MaterialParams& params() const { return params_; }
  /// The conductivity the solvers use: k when conduction is on, else 0.
  double conductivity() const {
    return options_.heat_conduction ? params_.thermal_conductivity : 0.0;
  }
  const ModelOptions& options() const { return options_; }
  const JohnsonCookFlow& flow() const { return flow_; }
  const MieGruneisen& eos() const { return eos_; }

private:
  MaterialParams params_;
  ModelOptions options_;
  JohnsonCookFlow flow_;
  MieGruneisen eos_;
};

}  // namespace cs::mat
