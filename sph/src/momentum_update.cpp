// Accelerations from the symmetric SPH momentum equation with Monaghan
// artificial viscosity and artificial stress, the contact forces, and the
// heating by the artificial terms (the second half of the particle dynamics).
#include "cs/sph/solver.hpp"
#include "cs/sph/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cs::sph {

bool Solver::update_acceleration(double dt, double* next_rate) {
  // The default n = 4 as f² · f², which the pair loop runs in SIMD lanes; any
  // other n through std::pow (scalar). Without artificial stress R = 0 and f
  // does not matter.
  const bool simd_exponent = !opt_.artificial_stress || opt_.as_exponent == 4.0;
  const bool limited = !vgrad_.empty();
  if (axisymmetric_) {
    if (limited)
      return simd_exponent ? accelerate<true, true, true>(dt, next_rate)
                           : accelerate<false, true, true>(dt, next_rate);
    return simd_exponent ? accelerate<true, true, false>(dt, next_rate)
                         : accelerate<false, true, false>(dt, next_rate);
  }
  if (limited)
    return simd_exponent ? accelerate<true, false, true>(dt, next_rate)
                         : accelerate<false, false, true>(dt, next_rate);
  return simd_exponent ? accelerate<true, false, false>(dt, next_rate)
                       : accelerate<false, false, false>(dt, next_rate);
}

// kRZ: the axisymmetric form (solver.hpp): list entries ≥ N are reflections
// across the axis (x, v_x and the rz components of σB/ρ² and R change sign),
// Π_ij uses the pair density η = 2π r ρ, and the hoop force −σ_θθ/(ρ r) e_r
// is added.
template <bool kExponentIs4, bool kRZ, bool kLimited>
bool Solver::accelerate(double dt, double* next_rate) {
  ParticleData& p = sys_.particles;
  const long long n = static_cast<long long>(p.size());
  const std::size_t stride = static_cast<std::size_t>(nbr_.stride());
  // Switched-off artificial viscosity is μ_ij = 0 (h_av = 0), so that the pair
  // loop has no branches; switched-off artificial stress has R = 0.
  const double h_av = opt_.artificial_viscosity ? h_ : 0.0;
  const double alpha = opt_.av_alpha, beta = opt_.av_beta;
  const double eta2h2 = opt_.av_eta * opt_.av_eta * h_ * h_;
  const double inv_w_dp = 1.0 / kernel_.value(dx_);  // f_ij = (W(r)/W(Δp))^n
  const double as_n = opt_.as_exponent;
  // av_limiter: the pair's reconstruction comes back in full as it closes in
  // below a spacing, exp(−((r − dx)/0.2 dx)²) (Frontiere et al. 2017's
  // η_crit = 1, η_fold = 0.2 in spacings).
  const double* __restrict vgrad = kLimited ? vgrad_.data() : nullptr;
  const double close_in = dx_, inv_fold = 1.0 / (0.2 * dx_);
  const double r2_max = kernel_.support() * kernel_.support();
  // The neighbours' fields from one packed array (update_stress wrote them):
  // each gathered neighbour is two cache lines and one base address.
  const NeighborState* __restrict nbs = packed_.data();
  const int n_real = static_cast<int>(n);
  long long bad = n;
  const bool close_step = next_rate != nullptr;
  double max_rate = 0.0;

#pragma omp parallel if (worth_parallel(n)) reduction(min : bad) reduction(max : max_rate)
  {
    const auto [begin, end] = momentum_split_.mine(n);
    const double start = omp_get_wtime();
    for (long long ii = begin; ii < end; ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii);
      const NeighborState& me = nbs[i];
      const double xi = me.x, yi = me.y, vxi = me.vx, vyi = me.vy;
      const double axx_i = me.axx, axy_i = me.axy, ayx_i = me.ayx, ayy_i = me.ayy;
      const double rxx_i = me.rxx, rxy_i = me.rxy, ryy_i = me.ryy;
      const double ci = me.c, rhoi = me.rho, bal_i = me.balsara;
      const double* Li = kLimited ? &vgrad[4 * i] : nullptr;
      double ax = 0.0, ay = 0.0, heat = 0.0, mu_max = 0.0;
      const double* __restrict slot_f = &pair_f_[i * stride];
      const double* __restrict slot_w = &pair_w_[i * stride];
      const int* __restrict nb = &near_[i * stride];
      const int count = near_count_[i];
      // Over the neighbours inside the support, branch-free (SIMD lanes);
      // Π_ij = 0 for receding pairs through min(v_ij·r_ij, 0).
#pragma omp simd reduction(+ : ax, ay, heat) reduction(max : mu_max)
      for (int k = 0; k < count; ++k) {
        const auto [j, s] = decode_entry<kRZ>(nb[k], n_real);  // s = −1: x, v_x, rz terms flip
        const NeighborState& o = nbs[j];
        const double dx = xi - s * o.x, dy = yi - o.y;
        const double r2 = dx * dx + dy * dy;
        const double F = slot_f[k];
        const double gx = F * dx, gy = F * dy;  // ∇_i W_ij
        const double vxij = vxi - s * o.vx, vyij = vyi - o.vy;
        // Artificial part S_ij = −Π_ij I + (R_i + R_j) f_ij^n.
        const double approach = std::min(vxij * dx + vyij * dy, 0.0);
        double vr = approach;
        if constexpr (kLimited) {
          // The velocity jump at the midpoint, v_ij − ½ φ (L_i + L_j) r_ij; a
          // reflected j's gradient has its xy and yx parts reversed.
          const double* Lj = &vgrad[4 * j];
          const double gxi = Li[0] * dx + Li[1] * dy, gyi = Li[2] * dx + Li[3] * dy;
          const double gxj = Lj[0] * dx + s * Lj[1] * dy, gyj = s * Lj[2] * dx + Lj[3] * dy;
          const double pi_ = gxi * dx + gyi * dy, pj_ = gxj * dx + gyj * dy;
          const double sum = pi_ + pj_;
          double phi = std::max(4.0 * pi_ * pj_, 0.0) / (sum * sum + 1e-300);  // van Leer, 4A/(1+A)²
          const double r = std::sqrt(r2);
          const double closer = std::min(r - close_in, 0.0) * inv_fold;
          phi *= std::exp(-closer * closer);
          const double jx = vxij - 0.5 * phi * (gxi + gxj), jy = vyij - 0.5 * phi * (gyi + gyj);
          // Only an approaching pair whose reconstructed jump approaches too.
          vr = approach < 0.0 ? std::min(jx * dx + jy * dy, 0.0) : 0.0;
        }
        const double mu = h_av * vr / (r2 + eta2h2);  // Monaghan (1992) Eq. 4.2
        const double pi = 0.5 * (bal_i + o.balsara) *
                          (-alpha * 0.5 * (ci + o.c) * mu + beta * mu * mu) /
                          (0.5 * (rhoi + o.rho));
        // The time step keeps the unlimited approach (Monaghan 1992, Eq. 4.12).
        mu_max = std::max(mu_max, r2 < r2_max ? -h_av * approach / (r2 + eta2h2) : 0.0);
        const double f1 = slot_w[k] * inv_w_dp;
        const double f2 = f1 * f1;
        const double f = kExponentIs4 ? f2 * f2 : std::pow(f1, as_n);
        const double sxx = -pi + (rxx_i + o.rxx) * f;
        const double sxy = (rxy_i + s * o.rxy) * f;
        const double syy = -pi + (ryy_i + o.ryy) * f;
        const double mj = o.mass;
        const double txx = axx_i + o.axx + sxx, txy = axy_i + s * o.axy + sxy;
        const double tyx = ayx_i + s * o.ayx + sxy, tyy = ayy_i + o.ayy + syy;
        ax += mj * (txx * gx + txy * gy);
        ay += mj * (tyx * gx + tyy * gy);
        // de_i/dt = −½ Σ_j m_j v_ij · S_ij ∇_i W_ij
        heat -= 0.5 * mj * (vxij * (sxx * gx + sxy * gy) + vyij * (sxy * gx + syy * gy));
      }
      if constexpr (kRZ) ax -= hoop_[i];  // −σ_θθ/(ρ r) e_r
      if (has_contact_) {
        double fx = 0.0, fy = 0.0;
        contact_.gather(i, p.body[i], fx, fy);
        if (has_segments_) segments_.gather(i, fx, fy);
        ax += fx / p.mass[i];
        ay += fy / p.mass[i];
      }
      if (has_wall_) {
        double fy = 0.0;
        wall_.gather(i, p.body[i], fy);
        ay += fy / p.mass[i];
      }
      p.ax[i] = ax;
      p.ay[i] = ay;
      mu_max_[i] = mu_max;
      // The heat of AV and artificial stress raises e_int and T alike (one
      // convention with the FEM bulk viscosity: MaterialModel::deposit_heat);
      // conduction moves heat, it does no work (heat_conduction.cpp).
      const double conducted = conducting_ ? conduction_rate<kRZ>(i) : 0.0;
      sys_.bodies[static_cast<std::size_t>(p.body[i])].model.deposit_heat(
          p.state[i], (heat + conducted) * dt);
      p.viscous_work[i] += p.mass[i] * heat * dt;
      if (!std::isfinite(ax) || !std::isfinite(ay) || !std::isfinite(heat)) bad = std::min(bad, ii);
      // The closing kick needs only this particle's acceleration (integration.cpp).
      if (close_step) max_rate = std::max(max_rate, close_particle_step(i, dt));
    }
    momentum_split_.record(begin, end, omp_get_wtime() - start);
  }  // omp parallel
  if (close_step) *next_rate = max_rate;
  if (bad < n) {
    const std::size_t i = static_cast<std::size_t>(bad);
    std::ostringstream m;
    m << where(i) << ": non-finite acceleration (" << p.ax[i] << ", " << p.ay[i] << ") m/s2";
    return fail(m.str());
  }
  return true;
}

}  // namespace cs::sph
