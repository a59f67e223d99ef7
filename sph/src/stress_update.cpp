// Velocity gradient, density and the material update of every particle
// (the first half of the particle dynamics of one step).
#include "cs/sph/solver.hpp"
#include "cs/sph/parallel.hpp"

#include <cmath>
#include <sstream>
#include <vector>

namespace cs::sph {

namespace {
// √0.1: the bound of the earlier det M > 0.1 test for an isotropic M, now in
// every direction (see update_stress).
constexpr double kMinCorrectionEigenvalue = 0.31622776601683794;
}  // namespace

bool Solver::update_stress(double dt) {
  return axisymmetric_ ? update_stress_in<true>(dt) : update_stress_in<false>(dt);
}

// kRZ: the axisymmetric form (solver.hpp): list entries ≥ N are reflections
// across the axis (x and v_x change sign), the weights are m_j/η_i with the
// area density η = 2π r ρ, and the hoop rate v_r/r joins the rate of
// deformation as D_θθ.
template <bool kRZ>
bool Solver::update_stress_in(double dt) {
  ParticleData& p = sys_.particles;
  const int n_real = static_cast<int>(p.size());
  const long long n = static_cast<long long>(p.size());
  const bool correct = opt_.kernel_correction;
  const bool summation = opt_.density == DensityMode::summation;
  const double w0 = kernel_.value(0.0);
  const std::size_t stride = static_cast<std::size_t>(nbr_.stride());
  if (pair_f_.size() < p.size() * stride) {
    pair_f_.resize(p.size() * stride);
    pair_w_.resize(p.size() * stride);
    near_.resize(p.size() * stride);
  }
  near_count_.resize(p.size());
  yielded_.resize(p.size());
  packed_.resize(p.size());
  const NeighborMotion* __restrict nbm = motion_.data();  // packed by the drift
  long long bad = n, listed = 0, inside_total = 0;  // integer sums: exact in any order

#pragma omp parallel if (worth_parallel(n)) reduction(min : bad) reduction(+ : listed, inside_total)
  {
    // Kernel values of the whole list, before the entries inside the support
    // are kept: a buffer apart from the kept slots, so that the compaction's
    // stores never alias its loads (store-to-load forwarding stalls otherwise).
    std::vector<double> all_f(stride), all_w(stride);
    const auto [begin, end] = stress_split_.mine(n);
    const double start = omp_get_wtime();
    for (long long ii = begin; ii < end; ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii);
      const double xi = p.x[i], yi = p.y[i], vxi = p.vx[i], vyi = p.vy[i];
      // G = Σ_j (m_j/ρ_i)(v_j − v_i) ⊗ ∇W,  M = −Σ_j (m_j/ρ_i) r_ij ⊗ ∇W
      // (symmetric: ∇W ∥ r_ij).
      // The weights m_j/ρ_i make L_i the exact power conjugate of the momentum
      // equation's σ_i B_i/ρ_i² term (energy conserved in the semi-discrete
      // equations); with the correction on, 1/ρ_i cancels in L = G M⁻¹.
      double g00 = 0.0, g01 = 0.0, g10 = 0.0, g11 = 0.0;
      double m00 = 0.0, m01 = 0.0, m11 = 0.0;
      double rho_sum = p.mass[i] * w0;
      const double r_i = kRZ ? ring_radius(xi) : 1.0;
      const double inv_rho_i = 1.0 / (kRZ ? 2.0 * M_PI * r_i * p.rho[i] : p.rho[i]);
      const int* nb = nbr_.neighbors(i);
      const int count = nbr_.count(i);
      double* __restrict slot_f = all_f.data();
      double* __restrict slot_w = all_w.data();
      // Over the whole Verlet list, without branches, so that the loop runs in
      // SIMD lanes (gathering the neighbours): entries beyond the support (the
      // skin) have W = ∇W = 0 and add exact zeros. The kernel values are kept
      // per list slot for the momentum and XSPH passes at the same positions.
#pragma omp simd reduction(+ : g00, g01, g10, g11, m00, m01, m11, rho_sum)
      for (int k = 0; k < count; ++k) {
        const auto [j, s] = decode_entry<kRZ>(nb[k], n_real);  // s = −1: x, v_x change sign
        const NeighborMotion& o = nbm[j];
        const double dx = xi - s * o.x, dy = yi - o.y;
        const double r = std::sqrt(dx * dx + dy * dy);
        double w, F;
        kernel_.evaluate(r, w, F);
        slot_f[k] = F;
        slot_w[k] = w;
        const double vf = o.mass * inv_rho_i * F;  // (m_j/ρ_i)(dW/dr)/r
        const double dvx = s * o.vx - vxi, dvy = o.vy - vyi;
        g00 += vf * dvx * dx;
        g01 += vf * dvx * dy;
        g10 += vf * dvy * dx;
        g11 += vf * dvy * dy;
        m00 -= vf * dx * dx;
        m01 -= vf * dx * dy;
        m11 -= vf * dy * dy;
        rho_sum += o.mass * w;
      }
      // Keep the entries inside the support (W > 0), in list order, with their
      // kernel values: branch-free, every entry is written and the cursor moves
      // on only for those inside.
      int* __restrict near = &near_[i * stride];
      double* __restrict near_f = &pair_f_[i * stride];
      double* __restrict near_w = &pair_w_[i * stride];
      int inside = 0;
      for (int k = 0; k < count; ++k) {
        near[inside] = nb[k];
        near_f[inside] = slot_f[k];
        near_w[inside] = slot_w[k];
        inside += slot_w[k] > 0.0;
      }
      near_count_[i] = inside;
      listed += count;
      inside_total += inside;
      // L = G B, B = M⁻¹ where M is well conditioned (else the plain gradient).
      // Well conditioned: the smallest eigenvalue of M above √0.1, so that every
      // eigenvalue of B stays below √10 ≈ 3.2. B scales the particle's pair terms
      // twice (in L and again in the momentum equation, Bonet & Lok 1999), so its
      // largest eigenvalue multiplies the local wave speed that the CFL step
      // Δt = CFL h/c (Monaghan 1992 Eq. 4.12) does not see. A determinant test
      // (det M > 0.1) bounds B only for an isotropic M: at a jet tip with 6–7
      // neighbours it passed with eigenvalues of M of 0.05 and 3 (B ≈ 18 along
      // one direction; 1000 m/s, r = 40), the tip went unstable and a particle
      // left at 10⁶ m/s (results/README.md, the r = 40 blow-up). Where both tests
      // pass, B is unchanged.
      double b00 = 1.0, b01 = 0.0, b11 = 1.0;
      if (correct) {
        const double det = m00 * m11 - m01 * m01;
        const double half_diff = 0.5 * (m00 - m11);
        const double lambda_min = 0.5 * (m00 + m11) - std::sqrt(half_diff * half_diff + m01 * m01);
        if (lambda_min > kMinCorrectionEigenvalue) {
          b00 = m11 / det;
          b01 = -m01 / det;
          b11 = m00 / det;
        }
      }
      corr00_[i] = b00;
      corr01_[i] = b01;
      corr11_[i] = b11;
      const double l00 = g00 * b00 + g01 * b01, l01 = g00 * b01 + g01 * b11;
      const double l10 = g10 * b00 + g11 * b01, l11 = g10 * b01 + g11 * b11;
      // D_θθ = v_r/r (axisymmetric); plane strain: D_zz = 0.
      const double hoop = kRZ ? vxi / r_i : 0.0;
      const double div = l00 + l11 + hoop;
      if (opt_.av_balsara) {
        const double curl = std::abs(l10 - l01);
        balsara_[i] =
            std::abs(div) / (std::abs(div) + curl + 1e-4 * p.sound_speed[i] / h_ + 1e-300);
      }
      // Summation gives the area density η in axisymmetry: ρ = η/(2π r).
      const double rho_new = summation ? (kRZ ? rho_sum / (2.0 * M_PI * r_i) : rho_sum)
                                       : p.rho[i] * std::exp(-div * dt);
      rho_next_[i] = rho_new;

      mat::PointIncrement inc;
      inc.dD(0, 0) = l00 * dt;
      inc.dD(1, 1) = l11 * dt;
      inc.dD(0, 1) = inc.dD(1, 0) = 0.5 * (l01 + l10) * dt;
      inc.dD(2, 2) = hoop * dt;
      inc.dW(0, 1) = 0.5 * (l01 - l10) * dt;
      spin_[i] = 0.5 * (l10 - l01);
      if (!vgrad_.empty()) {
        double* L = &vgrad_[4 * i];
        L[0] = l00, L[1] = l01, L[2] = l10, L[3] = l11;
      }
      inc.dW(1, 0) = -inc.dW(0, 1);
      inc.dt = dt;
      inc.rho = rho_new;
      const Body& b = sys_.bodies[p.body[i]];
      const mat::PointResponse res = b.model.update(inc, p.state[i]);
      p.sound_speed[i] = res.sound_speed;
      p.plastic_work[i] += p.mass[i] * res.plastic_work;
      yielded_[i] = res.plastic_work > 0.0;  // the next step's split (rebalance)
      const double sig_check =
          res.sigma(0, 0) + res.sigma(0, 1) + res.sigma(1, 1) + res.sigma(2, 2);
      if (!std::isfinite(sig_check) || !std::isfinite(res.sound_speed) || !(rho_new > 0.0) ||
          !std::isfinite(rho_new))
        bad = std::min(bad, ii);
      store_stress(i, res.sigma, rho_new, r_i);
    }
    stress_split_.record(begin, end, omp_get_wtime() - start);
  }  // omp parallel
  list_entries_ += listed;
  inside_entries_ += inside_total;
  pair_passes_ += n;
  p.rho.swap(rho_next_);  // neighbours read the old densities throughout the loop
  if (bad < n) {
    const std::size_t i = static_cast<std::size_t>(bad);
    std::ostringstream m;
    m << where(i) << ": non-finite stress or density (rho = " << p.rho[i]
      << " kg/m3, p = " << p.state[i].p << " Pa, T = " << p.state[i].T << " K)";
    return fail(m.str());
  }
  return true;
}

}  // namespace cs::sph
