// Symmetric planar impact from the Rankine–Hugoniot conditions and the EOS.
#include "cs/mat/hugoniot.hpp"

#include "cs/mat/mie_gruneisen.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace cs::mat {

namespace {

constexpr double kMaxCompression = 0.5;  // η = ρ/ρ0 − 1 the bisection brackets

/// up² on the Hugoniot at compression η. Shocked state from rest:
/// χ = 1 − ρ0/ρ, e = ½ p χ/ρ0 (energy jump), up² = p χ/ρ0 (mass and momentum
/// jumps), with p from the EOS at the Hugoniot energy; monotone in η.
double hugoniot_up_squared(const MaterialParams& m, const MieGruneisen& eos, double eta) {
  const double rho = m.rho0 * (1.0 + eta);
  const double chi = eta / (1.0 + eta);
  // p = A + Γρ e with e = ½ p χ/ρ0 → p = A / (1 − Γ ρ χ/(2ρ0)).
  const double p = eos.cold_pressure(rho) / (1.0 - 0.5 * eos.gamma() * rho * chi / m.rho0);
  return p * chi / m.rho0;
}

}  // namespace

double max_symmetric_impact_velocity(const MaterialParams& m) {
  const MieGruneisen eos(m.eos, m.rho0);
  return 2.0 * std::sqrt(hugoniot_up_squared(m, eos, kMaxCompression));
}

ShockState symmetric_impact_shock(const MaterialParams& m, double impact_velocity) {
  if (!(impact_velocity > 0.0)) throw std::invalid_argument("impact velocity must be > 0");
  const MieGruneisen eos(m.eos, m.rho0);
  const double up = 0.5 * impact_velocity;  // symmetry: the interface stops at v/2
  auto up_sq_minus_target = [&](double eta) { return hugoniot_up_squared(m, eos, eta) - up * up; };
  double lo = 0.0, hi = kMaxCompression;
  if (up_sq_minus_target(hi) < 0.0) {
    char why[200];
    std::snprintf(why, sizeof why,
                  "impact too strong for the EOS fit of %s: %.4g m/s is above the %.0f m/s that "
                  "shock it to rho/rho0 = %.1f",
                  m.name.c_str(), impact_velocity, max_symmetric_impact_velocity(m),
                  1.0 + kMaxCompression);
    throw std::domain_error(why);
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (up_sq_minus_target(mid) > 0.0 ? hi : lo) = mid;
  }
  const double eta = 0.5 * (lo + hi);
  const double rho = m.rho0 * (1.0 + eta);
  const double chi = eta / (1.0 + eta);
  ShockState s;
  s.impact_velocity = impact_velocity;
  s.particle_velocity = up;
  s.compression = eta;
  s.density = rho;
  s.shock_velocity = up / chi;
  s.pressure = m.rho0 * s.shock_velocity * up;
  return s;
}

ShockState linear_us_up_shock(const MaterialParams& m, double impact_velocity) {
  ShockState s;
  s.impact_velocity = impact_velocity;
  s.particle_velocity = 0.5 * impact_velocity;
  s.shock_velocity = m.eos.c0 + m.eos.S * s.particle_velocity;
  s.pressure = m.rho0 * s.shock_velocity * s.particle_velocity;
  const double chi = s.particle_velocity / s.shock_velocity;
  s.density = m.rho0 / (1.0 - chi);
  s.compression = s.density / m.rho0 - 1.0;
  return s;
}

}  // namespace cs::mat
