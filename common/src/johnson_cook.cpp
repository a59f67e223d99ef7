// Radial return on the Johnson–Cook yield surface (see johnson_cook.hpp).
#include "cs/mat/johnson_cook.hpp"

#include <cmath>

namespace cs::mat {

ReturnMapping JohnsonCookFlow::radial_return(double q_trial, double shear_modulus, double eqps,
                                             double dt, double T) const {
  const double three_G = 3.0 * shear_modulus;
  const double thermal = thermal_factor(T);
  const double ratio_per_delta = 1.0 / (dt * p_.eps_dot0);  // ε̇*/Δεp

  // Residual f(Δ) = q_trial − 3GΔ − σY(εp + Δ, Δ/dt, T) and its slope.
  auto residual = [&](double delta, double& slope) {
    const double ep = eqps + delta;
    const double hard = p_.A + (ep > 0.0 ? p_.B * std::pow(ep, p_.n) : 0.0);
    const double dhard = ep > 0.0 ? p_.B * p_.n * std::pow(ep, p_.n - 1.0) : 0.0;
    const double rate_ratio = delta * ratio_per_delta;
    const bool rate_active = rate_ratio > 1.0;
    const double rate = rate_active ? 1.0 + p_.C * std::log(rate_ratio) : 1.0;
    const double drate = rate_active ? p_.C / delta : 0.0;
    slope = -three_G - thermal * (dhard * rate + hard * drate);
    return q_trial - three_G * delta - hard * rate * thermal;
  };

  // f(0) > 0 for a plastic step and f(q_trial/3G) = −σY ≤ 0: a bracket.
  double lo = 0.0, hi = q_trial / three_G;
  // Start from the perfectly plastic estimate at the current flow stress.
  double delta = std::max(0.0, (q_trial - yield_stress(eqps, 0.0, T)) / three_G);
  delta = std::min(delta, hi);
  ReturnMapping out;
  const double tol = 1.0e-13 * q_trial;
  for (int it = 1; it <= 200; ++it) {
    double slope = 0.0;
    const double f = residual(delta, slope);
    out.iterations = it;
    if (std::abs(f) <= tol) break;
    if (f > 0.0) lo = delta; else hi = delta;
    double next = delta - f / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // bisection safeguard
    if (hi - lo <= 1.0e-16 * std::max(hi, 1.0e-300)) { delta = next; break; }
    delta = next;
  }
  out.delta_eqps = delta;
  out.yield_stress = yield_stress(eqps + delta, delta * ratio_per_delta * p_.eps_dot0, T);
  return out;
}

}  // namespace cs::mat
