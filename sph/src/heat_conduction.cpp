// Fourier heat conduction inside each body ([simulation] heat_conduction):
// ρ c_p dT/dt = ∇·(k ∇T), by the pairwise SPH Laplacian of Brookshaw (1985,
// Proc. Astron. Soc. Aust. 6:207) in the form of Cleary & Monaghan (1999,
// J. Comput. Phys. 148:227, Eq. 9):
//   de_i/dt = Σ_j (m_j/(ρ_i ρ_j)) (k_i + k_j) (T_i − T_j) r_ij·∇_iW_ij / (r_ij² + η²),
// η = 0.1 h. Every pair term carries m_i m_j times a factor symmetric in
// (i, j), so Σ m_i e_i is conserved to round-off; it uses the plain kernel
// gradient (a second derivative without the kernel's second derivative,
// which is noisy on a disordered lattice). The momentum pass adds it to the
// particle's heat (momentum_update.cpp), with the temperatures the velocity-
// gradient pass packed after this step's material update.
//
// Axisymmetric: multiplied by r, the cylindrical heat equation reads
// r ρ c ∂T/∂t = ∇·(r k ∇T) in the (r, z) half-plane: a plane problem with
// the conductivity r k and the capacity r ρ c. With the area density
// η = 2π r ρ and the ring masses m = η A, the plane form becomes
//   de_i/dt = (2π/η_i) Σ_j (m_j/η_j) k (r_i + r_j) (T_i − T_j) r_ij·∇_iW_ij / (r_ij² + η²),
// still symmetric in (i, j) but for m_i m_j, hence conservative; the axis
// reflections (neighbor_search.hpp) make ∂T/∂r = 0 there.
//
// Free surfaces ([sph] conduction_laplacian = "tensor_corrected"). The sum
// above is exact for a quadratic T only in a full support: with
// T_i − T_j = r_ij·∇T − ½ r_ij r_ij : ∇∇T its second-order part is
// −Σ_j V_j F_ij r_ij ⊗ r_ij : ∇∇T, and Σ_j V_j F_ij r_ij ⊗ r_ij = −I only
// where no neighbour is missing. At a free surface the sum is cut and
// conducts too slowly along it (an insulated slab: −50 %/(rows across)). The
// correction weights each pair by w_ij = ½ e_ij·(C_i + C_j)·e_ij, e = r/|r|,
// with C_i the symmetric tensor for which particle i's weighted sum is exact
// for every ∇∇T, Σ_j V_j F_ij r_ij² (e_ij·C_i e_ij) e_ij ⊗ e_ij = −I: three
// equations in the fourth moments of e (the idea of the corrected second
// derivatives of Fatehi & Manzari 2011, Comput. Math. Appl. 61:482, kept
// symmetric in (i, j) so that Σ m e stays conserved). C = I in a full
// support, so the interior is Brookshaw's sum. Where C is not well
// conditioned (a corner, a chain of particles: an eigenvalue outside
// [0.5, 3]) the particle keeps C = I. With w ≤ 3 the stiffest mode stays
// inside the step limit below (measured: 1.16–1.74 × Brookshaw's on a block
// and on strips 2–3 rows thick, against a margin of 3.5).
//
// SPH interactions stay inside a body, so the contact interface is
// adiabatic, as in the FEM (fem_reference/src/heat_conduction.cpp). The
// explicit step is stable for Δt ≤ ζ ρ c h²/k (Cleary & Monaghan 1999,
// Sect. 4; ζ = 0.1 here, checked at the limit by
// tests/verification/sph_heat_conduction_test.cpp).
#include "cs/sph/parallel.hpp"
#include "cs/sph/solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cs::sph {

namespace {
constexpr double kConductionStepFactor = 0.1;  // ζ
constexpr double kConductionEta2 = 0.01;       // η²/h²
// The eigenvalues a correction C_i may have; outside, C_i = I.
constexpr double kMinCorrection = 0.5, kMaxCorrection = 3.0;

// C from the fourth moments q_mn = Σ_j V_j F_ij r_x^m r_y^n / (r² + η²)
// (m + n = 4): the 3 × 3 system of Σ_j V_j F_ij r² (e·C e) e ⊗ e = −I in the
// unknowns (C_xx, C_xy, C_yy), by Cramer's rule; I where C is not well
// conditioned.
std::array<double, 3> correction_from_moments(double q40, double q31, double q22, double q13,
                                              double q04) {
  const auto det3 = [](double m00, double m01, double m02, double m10, double m11, double m12,
                       double m20, double m21, double m22) {
    return m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20) +
           m02 * (m10 * m21 - m11 * m20);
  };
  // Rows: the xx, xy and yy components of the condition.
  const double a00 = q40, a01 = 2.0 * q31, a02 = q22;
  const double a10 = q31, a11 = 2.0 * q22, a12 = q13;
  const double a20 = q22, a21 = 2.0 * q13, a22 = q04;
  const std::array<double, 3> identity{1.0, 0.0, 1.0};
  const double det = det3(a00, a01, a02, a10, a11, a12, a20, a21, a22);
  if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return identity;
  // Column k of A replaced by the right-hand side (−1, 0, −1).
  const double c0 = det3(-1.0, a01, a02, 0.0, a11, a12, -1.0, a21, a22) / det;
  const double c1 = det3(a00, -1.0, a02, a10, 0.0, a12, a20, -1.0, a22) / det;
  const double c2 = det3(a00, a01, -1.0, a10, a11, 0.0, a20, a21, -1.0) / det;
  const double half_diff = 0.5 * (c0 - c2), mean = 0.5 * (c0 + c2);
  const double radius = std::sqrt(half_diff * half_diff + c1 * c1);
  if (!(mean - radius >= kMinCorrection && mean + radius <= kMaxCorrection)) return identity;
  return {c0, c1, c2};
}
}  // namespace

void Solver::setup_heat_conduction() {
  conducting_ = false;
  conduction_dt_limit_ = std::numeric_limits<double>::max();
  for (const Body& b : sys_.bodies) {
    const double k = b.model.conductivity();
    if (k <= 0.0 || b.size() == 0) continue;
    conducting_ = true;
    const mat::MaterialParams& m = b.model.params();
    conduction_dt_limit_ =
        std::min(conduction_dt_limit_, kConductionStepFactor * h_ * h_ * m.rho0 * m.specific_heat / k);
  }
  if (conducting_ && opt_.fixed_time_step > conduction_dt_limit_)
    throw std::invalid_argument("sph: fixed_time_step " + std::to_string(opt_.fixed_time_step) +
                                " s exceeds the heat conduction limit " +
                                std::to_string(conduction_dt_limit_) + " s (0.1 rho c h^2/k)");
}

void Solver::update_conduction_correction() {
  if (!conducting_ || !opt_.conduction_tensor_correction) return;
  if (axisymmetric_)
    update_conduction_correction_in<true>();
  else
    update_conduction_correction_in<false>();
}

// C_i over the neighbours inside the support (update_stress's lists and
// kernel values, at the positions it packed); in RZ over the half-plane
// volumes m_j/η_j, as the rate's sum.
template <bool kRZ>
void Solver::update_conduction_correction_in() {
  const long long n = static_cast<long long>(sys_.particles.size());
  cond00_.resize(static_cast<std::size_t>(n));
  cond01_.resize(static_cast<std::size_t>(n));
  cond11_.resize(static_cast<std::size_t>(n));
  const std::size_t stride = static_cast<std::size_t>(nbr_.stride());
  const NeighborState* __restrict nbs = packed_.data();
  const int n_real = static_cast<int>(n);
  const double eta2 = kConductionEta2 * h_ * h_;
#pragma omp parallel for schedule(static) if (worth_parallel(n))
  for (long long ii = 0; ii < n; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const NeighborState& me = nbs[i];
    const double* __restrict slot_f = &pair_f_[i * stride];
    const int* __restrict nb = &near_[i * stride];
    double q40 = 0.0, q31 = 0.0, q22 = 0.0, q13 = 0.0, q04 = 0.0;
    for (int k = 0; k < near_count_[i]; ++k) {
      const auto [j, s] = decode_entry<kRZ>(nb[k], n_real);
      const NeighborState& o = nbs[j];
      const double dx = me.x - s * o.x, dy = me.y - o.y;
      const double vf = o.mass / o.rho * slot_f[k] / (dx * dx + dy * dy + eta2);
      const double xx = dx * dx, yy = dy * dy, xy = dx * dy;
      q40 += vf * xx * xx;
      q31 += vf * xx * xy;
      q22 += vf * xx * yy;
      q13 += vf * xy * yy;
      q04 += vf * yy * yy;
    }
    const auto c = correction_from_moments(q40, q31, q22, q13, q04);
    cond00_[i] = c[0];
    cond01_[i] = c[1];
    cond11_[i] = c[2];
  }
}

template <bool kRZ>
double Solver::conduction_rate(std::size_t i) const {
  const ParticleData& p = sys_.particles;
  const double k = sys_.bodies[p.body[i]].model.conductivity();
  if (k <= 0.0) return 0.0;
  const std::size_t stride = static_cast<std::size_t>(nbr_.stride());
  const NeighborState* __restrict nbs = packed_.data();
  const NeighborState& me = nbs[i];
  const double* __restrict slot_f = &pair_f_[i * stride];
  const int* __restrict nb = &near_[i * stride];
  const int count = near_count_[i];
  const int n_real = static_cast<int>(p.size());
  const double eta2 = kConductionEta2 * h_ * h_;
  const double ri = kRZ ? ring_radius(me.x) : 0.0;
  double sum = 0.0;
  // With the tensor correction the pair's r² becomes w_ij r² = ½ r·(C_i + C_j)·r
  // (a reflection flips C_xy); without it the sum is Brookshaw's, bitwise.
  const bool correct = opt_.conduction_tensor_correction;
  const double c00 = correct ? cond00_[i] : 0.0, c01 = correct ? cond01_[i] : 0.0;
  const double c11 = correct ? cond11_[i] : 0.0;
  for (int kk = 0; kk < count; ++kk) {
    const auto [j, s] = decode_entry<kRZ>(nb[kk], n_real);
    const NeighborState& o = nbs[j];
    const double dx = me.x - s * o.x, dy = me.y - o.y;
    const double r2 = dx * dx + dy * dy;
    const double weight = kRZ ? ri + ring_radius(o.x) : 2.0;  // (κ_i + κ_j)/k
    const double wr2 =
        correct ? 0.5 * ((c00 + cond00_[j]) * dx * dx + 2.0 * (c01 + s * cond01_[j]) * dx * dy +
                         (c11 + cond11_[j]) * dy * dy)
                : r2;
    sum += o.mass / o.rho * weight * (me.T - o.T) * slot_f[kk] * wr2 / (r2 + eta2);
  }
  return (kRZ ? 2.0 * M_PI : 1.0) * k * sum / me.rho;
}

template double Solver::conduction_rate<true>(std::size_t) const;
template double Solver::conduction_rate<false>(std::size_t) const;

}  // namespace cs::sph
