// Accelerations from the symmetric SPH momentum equation with Monaghan
// artificial viscosity and artificial stress, the contact forces, and the
// heating by the artificial terms (the second half of the particle dynamics).
#include "cs/sph/solver.hpp"
#include "cs/sph/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cs::sph {

bool Solver::update_acceleration(double dt) {
  ParticleData& p = sys_.particles;
  const long long n = static_cast<long long>(p.size());
  const std::size_t stride = static_cast<std::size_t>(nbr_.stride());
  const bool av = opt_.artificial_viscosity;
  const double alpha = opt_.av_alpha, beta = opt_.av_beta;
  const double eta2h2 = opt_.av_eta * opt_.av_eta * h_ * h_;
  const bool as = opt_.artificial_stress;
  const double inv_w_dp = 1.0 / kernel_.value(dx_);  // f_ij = (W(r)/W(Δp))^n
  const double as_n = opt_.as_exponent;
  const bool as_n_is_4 = as_n == 4.0;
  long long bad = n;

#pragma omp parallel for schedule(static) if (worth_parallel(n)) reduction(min : bad)
  for (long long ii = 0; ii < n; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const double xi = p.x[i], yi = p.y[i], vxi = p.vx[i], vyi = p.vy[i];
    const double axx_i = axx_[i], axy_i = axy_[i], ayx_i = ayx_[i], ayy_i = ayy_[i];
    const double rxx_i = rxx_[i], rxy_i = rxy_[i], ryy_i = ryy_[i];
    const double ci = p.sound_speed[i], rhoi = p.rho[i], balsara_i = balsara_[i];
    double ax = 0.0, ay = 0.0, heat = 0.0, mu_max = 0.0;
    const std::size_t base = i * stride;
    const int count = pair_count_[i];
    for (int k = 0; k < count; ++k) {
      const std::size_t slot = base + static_cast<std::size_t>(k);
      const std::size_t j = static_cast<std::size_t>(pair_j_[slot]);
      const double dx = xi - p.x[j], dy = yi - p.y[j];
      const double r2 = dx * dx + dy * dy;
      const double F = pair_f_[slot];
      const double gx = F * dx, gy = F * dy;  // ∇_i W_ij
      const double vxij = vxi - p.vx[j], vyij = vyi - p.vy[j];
      // Artificial part S_ij = −Π_ij I + (R_i + R_j) f_ij^n.
      double sxx = 0.0, sxy = 0.0, syy = 0.0;
      if (av) {
        const double vr = vxij * dx + vyij * dy;
        if (vr < 0.0) {
          const double mu = h_ * vr / (r2 + eta2h2);  // Monaghan (1992) Eq. 4.2
          const double pi = 0.5 * (balsara_i + balsara_[j]) *
                            (-alpha * 0.5 * (ci + p.sound_speed[j]) * mu + beta * mu * mu) /
                            (0.5 * (rhoi + p.rho[j]));
          sxx = syy = -pi;
          mu_max = std::max(mu_max, -mu);
        }
      }
      if (as) {
        const double rxx = rxx_i + rxx_[j], rxy = rxy_i + rxy_[j], ryy = ryy_i + ryy_[j];
        if (rxx != 0.0 || rxy != 0.0 || ryy != 0.0) {  // R = 0 unless a principal stress is tensile
          const double f1 = pair_w_[slot] * inv_w_dp;
          const double f2 = f1 * f1;
          const double f = as_n_is_4 ? f2 * f2 : std::pow(f1, as_n);
          sxx += rxx * f;
          sxy += rxy * f;
          syy += ryy * f;
        }
      }
      const double mj = p.mass[j];
      const double txx = axx_i + axx_[j] + sxx, txy = axy_i + axy_[j] + sxy;
      const double tyx = ayx_i + ayx_[j] + sxy, tyy = ayy_i + ayy_[j] + syy;
      ax += mj * (txx * gx + txy * gy);
      ay += mj * (tyx * gx + tyy * gy);
      // de_i/dt = −½ Σ_j m_j v_ij · S_ij ∇_i W_ij
      heat -= 0.5 * mj * (vxij * (sxx * gx + sxy * gy) + vyij * (sxy * gx + syy * gy));
    }
    if (has_contact_) {
      double fx = 0.0, fy = 0.0;
      contact_.gather(i, p.body[i], fx, fy);
      ax += fx / p.mass[i];
      ay += fy / p.mass[i];
    }
    p.ax[i] = ax;
    p.ay[i] = ay;
    mu_max_[i] = mu_max;
    p.state[i].e_int += heat * dt;
    p.viscous_work[i] += p.mass[i] * heat * dt;
    if (!std::isfinite(ax) || !std::isfinite(ay) || !std::isfinite(heat)) bad = std::min(bad, ii);
  }
  if (bad < n) {
    const std::size_t i = static_cast<std::size_t>(bad);
    std::ostringstream m;
    m << where(i) << ": non-finite acceleration (" << p.ax[i] << ", " << p.ay[i] << ") m/s2";
    return fail(m.str());
  }
  return true;
}

}  // namespace cs::sph
