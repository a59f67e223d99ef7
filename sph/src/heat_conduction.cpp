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
// SPH interactions stay inside a body, so the contact interface is
// adiabatic, as in the FEM (fem_reference/src/heat_conduction.cpp). The
// explicit step is stable for Δt ≤ ζ ρ c h²/k (Cleary & Monaghan 1999,
// Sect. 4; ζ = 0.1 here, checked at the limit by
// tests/verification/sph_heat_conduction_test.cpp).
#include "cs/sph/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cs::sph {

namespace {
constexpr double kConductionStepFactor = 0.1;  // ζ
constexpr double kConductionEta2 = 0.01;       // η²/h²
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
  for (int kk = 0; kk < count; ++kk) {
    const auto [j, s] = decode_entry<kRZ>(nb[kk], n_real);
    const NeighborState& o = nbs[j];
    const double dx = me.x - s * o.x, dy = me.y - o.y;
    const double r2 = dx * dx + dy * dy;
    const double weight = kRZ ? ri + ring_radius(o.x) : 2.0;  // (κ_i + κ_j)/k
    sum += o.mass / o.rho * weight * (me.T - o.T) * slot_f[kk] * r2 / (r2 + eta2);
  }
  return (kRZ ? 2.0 * M_PI : 1.0) * k * sum / me.rho;
}

template double Solver::conduction_rate<true>(std::size_t) const;
template double Solver::conduction_rate<false>(std::size_t) const;

}  // namespace cs::sph
