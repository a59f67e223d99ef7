// The per-particle parts of the kick–drift–kick step (Verlet 1967; solver.hpp):
// the opening kick, the XSPH correction and the drift, and the closing kick
// with the absorbing layer and the particle's signal rate, which the momentum
// pass runs for each particle as soon as its acceleration is known
// (momentum_update.cpp). Every OpenMP loop forks the team or wakes the
// sleeping thread (OMP_WAIT_POLICY=passive); on this 2-core machine that wake
// cost the seed case at r = 20 about 15 % of a 2-thread step (spinning waits,
// GOMP_SPINCOUNT=100000, ran it 1.15× faster), so the per-particle work rides
// on the loops that must exist anyway. Fused, the operations on each particle
// are the same, in the same order, as in separate loops: a particle's closing
// kick reads only its own acceleration, and its XSPH correction reads only
// neighbour velocities, which the drift does not write.
#include "cs/sph/solver.hpp"
#include "cs/sph/parallel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace cs::sph {

namespace {
// v ← v + ½Δt a on the components the particle's constraint leaves free.
inline void kick_particle(ParticleData& p, std::size_t i, double half_dt) {
  switch (p.constraint[i]) {
    case Constraint::fixed:
      break;
    case Constraint::roller_x:
      p.vy[i] += half_dt * p.ay[i];
      break;
    case Constraint::free:
      p.vx[i] += half_dt * p.ax[i];
      p.vy[i] += half_dt * p.ay[i];
      break;
  }
}
}  // namespace

void Solver::kick(double half_dt) {
  ParticleData& p = sys_.particles;
  const long long n = static_cast<long long>(p.size());
#pragma omp parallel for schedule(static) if (worth_parallel(n))
  for (long long ii = 0; ii < n; ++ii) kick_particle(p, static_cast<std::size_t>(ii), half_dt);
}

// XSPH (Monaghan 1989): v̂_i = ε Σ_j (m_j/ρ̄_ij)(v_j − v_i) W_ij over the
// neighbours inside the support, at the half-step velocities; a reflected
// neighbour's v_x changes sign. Fixed components stay fixed. Used by the
// drift of the same particle only, so it is not kept.
template <bool kRZ>
std::array<double, 2> Solver::xsph_velocity(std::size_t i) const {
  const ParticleData& p = sys_.particles;
  const int n_real = static_cast<int>(p.size());
  const std::size_t stride = static_cast<std::size_t>(nbr_.stride());
  const double* rho = kRZ ? eta_.data() : p.rho.data();
  double sx = 0.0, sy = 0.0;
  const double* slot_w = &pair_w_[i * stride];
  const int* nb = &near_[i * stride];
  const int count = near_count_[i];
  const double rho_i = rho[i], vx_i = p.vx[i], vy_i = p.vy[i];
#pragma omp simd reduction(+ : sx, sy)
  for (int k = 0; k < count; ++k) {
    const auto [j, s] = decode_entry<kRZ>(nb[k], n_real);
    const double w = p.mass[j] * slot_w[k] / (0.5 * (rho_i + rho[j]));
    sx += w * (s * p.vx[j] - vx_i);
    sy += w * (p.vy[j] - vy_i);
  }
  const bool moves_x = p.constraint[i] == Constraint::free;
  const bool moves_y = p.constraint[i] != Constraint::fixed;
  return {moves_x ? opt_.xsph_epsilon * sx : 0.0, moves_y ? opt_.xsph_epsilon * sy : 0.0};
}

void Solver::pack_motion() {
  motion_.resize(sys_.size());
  for (std::size_t i = 0; i < sys_.size(); ++i) pack_motion(i);
}

// v^{n+½} = v^n + ½Δt a^n — or, with XSPH, the particle's XSPH velocity
// (every particle has kicked already) —, x^{n+1} = x^n + Δt (v^{n+½} + v_XSPH),
// the domain check, and the motion the velocity-gradient pass reads, packed;
// the lists are rebuilt after half a skin of motion. Split like the pair
// passes: with XSPH the loop gathers neighbours.
bool Solver::kick_and_drift(double dt) {
  ParticleData& p = sys_.particles;
  const long long n = static_cast<long long>(p.size());
  const bool xsph = opt_.xsph_epsilon > 0.0;
  long long bad = n;
  double max_disp_sq = 0.0;
  const DomainBox box = domain_;
  motion_.resize(p.size());
#pragma omp parallel if (worth_parallel(n)) reduction(min : bad) reduction(max : max_disp_sq)
  {
    const auto [begin, end] = stress_split_.mine(n);
    for (long long ii = begin; ii < end; ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii);
      std::array<double, 2> v_xsph{0.0, 0.0};
      if (!xsph)
        kick_particle(p, i, 0.5 * dt);
      else
        v_xsph = axisymmetric_ ? xsph_velocity<true>(i) : xsph_velocity<false>(i);
      p.x[i] += dt * (p.vx[i] + v_xsph[0]);
      p.y[i] += dt * (p.vy[i] + v_xsph[1]);
      const double x = p.x[i], y = p.y[i];
      if (!(x >= box.x_min && x <= box.x_max && y >= box.y_min && y <= box.y_max)) bad = std::min(bad, ii);
      max_disp_sq = std::max(max_disp_sq, nbr_.displacement_sq(p, i));
      pack_motion(i);
    }
  }  // omp parallel
  if (bad < n) {
    const std::size_t i = static_cast<std::size_t>(bad);
    const bool finite = std::isfinite(p.x[i]) && std::isfinite(p.y[i]);
    std::ostringstream m;
    m << where(i) << ": " << (finite ? "left the domain" : "non-finite position")
      << " (v = " << p.vx[i] << ", " << p.vy[i] << " m/s)";
    return fail(m.str());
  }
  if (4.0 * max_disp_sq > skin_ * skin_) rebuild_neighbors();
  return true;
}

// v^{n+1} = v^{n+½} + ½Δt a^{n+1}; then the absorbing layer v ← v e^{−kΔt},
// booking ½ m |v|² (1 − e^{−2kΔt}) as absorbed; returns the particle's signal
// rate for the next step. The momentum pass calls it for each particle.
double Solver::close_particle_step(std::size_t i, double dt) {
  ParticleData& p = sys_.particles;
  kick_particle(p, i, 0.5 * dt);
  if (damping_rate_[i] > 0.0) {
    const double before = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
    const double f = std::exp(-damping_rate_[i] * dt);
    p.vx[i] *= f;
    p.vy[i] *= f;
    absorbed_[i] += 0.5 * p.mass[i] * before * (1.0 - f * f);
  }
  return particle_rate(i);
}

// Δt = CFL min_i min(h/(c_i + |v_i|), h/(c_i + 0.6(α c_i + β max_j μ_ij)))
// (Monaghan 1992 Eq. 4.12 with the particle speed of the brief), and the
// contact-spring limit: the rate of particle i, and the step from the largest.
double Solver::particle_rate(std::size_t i) const {
  const ParticleData& p = sys_.particles;
  const double alpha = opt_.artificial_viscosity ? opt_.av_alpha : 0.0;
  const double beta = opt_.artificial_viscosity ? opt_.av_beta : 0.0;
  const double c = p.sound_speed[i];
  const double speed = std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
  return std::max(c + speed, c + 0.6 * (alpha * c + beta * mu_max_[i]));
}

double Solver::time_step_from(double max_rate) const {
  if (opt_.fixed_time_step > 0.0) return opt_.fixed_time_step;
  double dt = opt_.cfl * h_ / max_rate;
  if (has_contact_ || has_wall_) dt = std::min(dt, contact_dt_limit_);
  if (conducting_) dt = std::min(dt, conduction_dt_limit_);
  return dt;
}

double Solver::stable_time_step() const {
  const long long n = static_cast<long long>(sys_.size());
  double max_rate = 0.0;
#pragma omp parallel for schedule(static) if (worth_parallel(n)) reduction(max : max_rate)
  for (long long ii = 0; ii < n; ++ii)
    max_rate = std::max(max_rate, particle_rate(static_cast<std::size_t>(ii)));
  return time_step_from(max_rate);
}

}  // namespace cs::sph
