// Radial return on the Johnson–Cook yield surface (see johnson_cook.hpp).
#include "cs/mat/johnson_cook.hpp"

#include <algorithm>
#include <cmath>

namespace cs::mat {

ReturnMapping JohnsonCookFlow::radial_return(double q_trial, double shear_modulus, double eqps,
                                             double dt, double T) const {
  const double three_G = 3.0 * shear_modulus;
  const double thermal = thermal_factor(T);
  const double ratio_per_delta = 1.0 / (dt * p_.eps_dot0);  // ε̇*/Δεp

  // Residual f(Δ) = q_trial − 3GΔ − σY(εp + Δ, Δ/dt, T), its slope, and σY.
  auto residual = [&](double delta, double& slope, double& sigma_y) {
    const double ep = eqps + delta;
    const double ep_n = ep > 0.0 ? std::pow(ep, p_.n) : 0.0;
    const double hard = p_.A + p_.B * ep_n;
    const double dhard = ep > 0.0 ? p_.B * p_.n * ep_n / ep : 0.0;  // d(Bεp^n)/dεp
    const double rate_ratio = delta * ratio_per_delta;
    const bool rate_active = rate_ratio > 1.0;
    const double rate = rate_active ? 1.0 + p_.C * std::log(rate_ratio) : 1.0;
    const double drate = rate_active ? p_.C / delta : 0.0;
    sigma_y = hard * rate * thermal;
    slope = -three_G - thermal * (dhard * rate + hard * drate);
    return q_trial - three_G * delta - sigma_y;
  };

  // f(0) > 0 for a plastic step and f(q_trial/3G) = −σY ≤ 0: a bracket.
  double lo = 0.0, hi = q_trial / three_G;
  // Start from the perfectly plastic estimate at the current flow stress.
  const double sigma_y0 = hardening_factor(eqps) * thermal;
  double delta = std::clamp((q_trial - sigma_y0) / three_G, 0.0, hi);
  ReturnMapping out;
  const double tol = 1.0e-13 * q_trial;
  for (int it = 1; it <= 200; ++it) {
    double slope = 0.0, sigma_y = 0.0;
    const double f = residual(delta, slope, sigma_y);
    out.iterations = it;
    out.delta_eqps = delta;
    out.yield_stress = sigma_y;
    if (std::abs(f) <= tol) break;
    if (f > 0.0) lo = delta; else hi = delta;
    double next = delta - f / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // bisection safeguard
    if (hi - lo <= 1.0e-15 * hi) break;  // bracket exhausted at round-off
    delta = next;
  }
  return out;
}

}  // namespace cs::mat
