#include "cs/sph/solver.hpp"
#include "cs/sph/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cs::sph {

namespace {
double harmonic_mean(double a, double b) { return 2.0 * a * b / (a + b); }
}  // namespace

Solver::Solver(ParticleSystem system, const SphOptions& options, const ContactSetup& contact,
               const DomainBox& domain)
    : sys_(std::move(system)), opt_(options), domain_(domain),
      axisymmetric_(sys_.axisymmetric()), dx_(sys_.spacing()),
      h_(options.h_over_dx * sys_.spacing()), kernel_(h_),
      list_radius_(kernel_.support() + options.neighbor_skin * sys_.spacing()),
      skin_(options.neighbor_skin * sys_.spacing()) {
  const std::size_t n = sys_.size();
  rho_next_.assign(n, 0.0);
  corr00_.assign(n, 1.0);
  corr01_.assign(n, 0.0);
  corr11_.assign(n, 1.0);
  eta_.assign(n, 0.0);  // axisymmetric only, set by store_stress
  hoop_.assign(n, 0.0);
  mu_max_.assign(n, 0.0);
  balsara_.assign(n, 1.0);
  if (options.av_limiter) vgrad_.assign(4 * n, 0.0);
  spin_.assign(n, 0.0);
  damping_rate_.assign(n, 0.0);
  absorbed_.assign(n, 0.0);
  beta_.resize(n);
  for (const Body& b : sys_.bodies)
    for (std::size_t i = b.begin; i < b.end; ++i) beta_[i] = b.model.params().taylor_quinney;

  if (contact.body_a >= 0 && contact.body_b >= 0) {
    const auto& pa = sys_.bodies[static_cast<std::size_t>(contact.body_a)].model.params();
    const auto& pb = sys_.bodies[static_cast<std::size_t>(contact.body_b)].model.params();
    const double K = harmonic_mean(pa.bulk_modulus(), pb.bulk_modulus());
    const double k = opt_.contact_stiffness * K;
    const PenaltyContact penalty(k, opt_.contact_distance * dx_);
    if (contact.rigid_wall) {
      has_wall_ = true;
      wall_ = RigidWall(contact.body_a, penalty, 0.0, axisymmetric_);
    } else {
      has_contact_ = true;
      contact_ = ContactInterface(contact.body_a, contact.body_b, penalty, contact.cohesion, dx_,
                                  opt_.one_to_one_bonds ? BondMatching::one_to_one
                                                        : BondMatching::particle,
                                  opt_.tributary_bond_area ? BondArea::tributary
                                                           : BondArea::lattice,
                                  axisymmetric_);
      if (opt_.segment_contact) {
        const Body& A = sys_.bodies[static_cast<std::size_t>(contact.body_a)];
        segments_ = SegmentContact(top_row(sys_, contact.body_b), A.begin, A.end, k,
                                   opt_.contact_distance * dx_, axisymmetric_);
        has_segments_ = true;
      }
    }
    // A particle pressed by up to four pairs is a spring of stiffness 4k on
    // mass ρ0 dx² (the segment backstop acts where the pairs have let a
    // particle through, so it adds no fifth spring to a fully pressed one):
    // leapfrog is stable for Δt < 2/ω; keep the same Courant margin. Rings:
    // stiffness k 2π r̄ on mass ρ0 dx² 2π r, and r̄/r ≤ 2 for a ring at
    // r ≥ dx/2 and a partner within the contact distance dx.
    const double m_min = std::min(pa.rho0, pb.rho0) * dx_ * dx_;
    const double ring_factor = axisymmetric_ ? 2.0 : 1.0;
    contact_dt_limit_ = opt_.cfl * 2.0 / std::sqrt(4.0 * ring_factor * k / m_min);
  }

  setup_heat_conduction();
  rebuild_neighbors();
  // A zero-length step: stresses of the initial states, the interacting pairs
  // and the initial accelerations.
  pack_motion();
  if (update_stress(0.0)) {
    update_conduction_correction();
    if (has_contact_) contact_.compute_forces(sys_.particles, nbr_, spin_, 0.0);
    if (has_segments_) segments_.compute_forces(sys_.particles);
    if (has_wall_) wall_.compute_forces(sys_);
    update_acceleration(0.0);
  }
  dt_ = stable_time_step();
  dt_first_ = dt_;
}

void Solver::set_absorbing_layer(std::vector<double> damping_rate) {
  if (damping_rate.size() != sys_.size()) throw std::invalid_argument("one damping rate per particle");
  damping_rate_ = std::move(damping_rate);
}

void Solver::rebuild_neighbors() {
  const double pair_radius =
      has_contact_ ? std::min(contact_.reach() + skin_, list_radius_) : 0.0;
  nbr_.build(sys_.particles, list_radius_, pair_radius, has_contact_ ? contact_.body_a() : -1,
             has_contact_ ? contact_.body_b() : -1, axisymmetric_);
  if (has_contact_) contact_.rebuild(nbr_, sys_);
  if (has_segments_) segments_.rebuild(sys_.particles, skin_);
}

// The estimated cost of a particle in each pair pass, in units of one pair
// term (the perf profile of sph/README.md, seed case r = 20, 1 thread: a
// Verlet-list entry of the velocity-gradient pass and a neighbour of the
// momentum pass each cost about 1.5 % of a particle-step, some 12 ns), plus
// the per-particle work of the pass: in the velocity-gradient pass the elastic
// material update and the stress packing (about 110 ns) and the Newton return
// of a yielding point (about 300 ns more: bench_material_update, 80 ns elastic
// against 376 ns plastic); in the momentum pass the closing kick (about 20 ns).
// The threads' measured rates correct the rest (BalancedSplit).
void Solver::rebalance() {
  constexpr long long kStressParticleCost = 9, kYieldCost = 25, kMomentumParticleCost = 2;
  const long long n = static_cast<long long>(sys_.size());
  const int threads = omp_get_max_threads();
  if (!worth_parallel(n) || threads < 2) return;
  // near_count_ and yielded_ are sized by the constructor's zero-length step.
  stress_split_.rebuild(n, threads, [&](long long ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    return kStressParticleCost + nbr_.count(i) + (yielded_[i] ? kYieldCost : 0);
  });
  momentum_split_.rebuild(n, threads, [&](long long ii) {
    return kMomentumParticleCost + near_count_[static_cast<std::size_t>(ii)];
  });
}

// σ B/ρ² for the momentum equation (B: the particle's kernel-gradient
// correction, I when off) and the artificial stress of Gray, Monaghan & Swift
// (2001) Eq. 4.4: in the principal frame R^a = −ε σ^a/ρ² where σ^a > 0.
// Axisymmetric (ring radius r): S/η² = σ/(2π r ρ²) in place of σ/ρ², the pair
// density η = 2π r ρ, and the hoop acceleration σ_θθ/(ρ r) (solver.hpp).
// Both go straight into what the momentum pass reads of the particle (packed_).
void Solver::store_stress(std::size_t i, const mat::Mat3& sigma, double rho, double r) {
  ParticleData& p = sys_.particles;
  p.sxx[i] = sigma(0, 0);
  p.sxy[i] = sigma(0, 1);
  p.syy[i] = sigma(1, 1);
  p.szz[i] = sigma(2, 2);
  const double inv_rho2 = axisymmetric_ ? 1.0 / (2.0 * M_PI * r * rho * rho) : 1.0 / (rho * rho);
  if (axisymmetric_) {
    eta_[i] = 2.0 * M_PI * r * rho;
    hoop_[i] = p.szz[i] / (rho * r);
  }
  const double b00 = corr00_[i], b01 = corr01_[i], b11 = corr11_[i];
  NeighborState& q = packed_[i];
  q = {p.x[i], p.y[i], p.vx[i], p.vy[i], p.mass[i], axisymmetric_ ? eta_[i] : rho,
       p.sound_speed[i], balsara_[i], 0.0, 0.0, 0.0, 0.0,
       0.0, 0.0, 0.0, p.state[i].T};  // R = 0 unless the artificial stress is on
  q.axx = (p.sxx[i] * b00 + p.sxy[i] * b01) * inv_rho2;
  q.axy = (p.sxx[i] * b01 + p.sxy[i] * b11) * inv_rho2;
  q.ayx = (p.sxy[i] * b00 + p.syy[i] * b01) * inv_rho2;
  q.ayy = (p.sxy[i] * b01 + p.syy[i] * b11) * inv_rho2;
  if (opt_.artificial_stress) {
    // Principal stresses s1 ≥ s2 of the in-plane block; R = r1 n1n1 + r2 n2n2
    // written with cos 2θ = (σxx − σyy)/(2ρ_M) and sin 2θ = σxy/ρ_M (ρ_M the
    // Mohr radius), which needs no angle: n1n1 = ½(I + [cos 2θ, sin 2θ; sin 2θ, −cos 2θ]).
    const double mean = 0.5 * (p.sxx[i] + p.syy[i]);
    const double half_diff = 0.5 * (p.sxx[i] - p.syy[i]);
    const double radius = std::sqrt(half_diff * half_diff + p.sxy[i] * p.sxy[i]);
    const double s1 = mean + radius, s2 = mean - radius;
    const double r1 = s1 > 0.0 ? -opt_.as_epsilon * s1 * inv_rho2 : 0.0;
    const double r2 = s2 > 0.0 ? -opt_.as_epsilon * s2 * inv_rho2 : 0.0;
    // A round Mohr circle (radius 0) has r1 = r2: any frame, take θ = 0.
    const double cos2 = radius > 0.0 ? half_diff / radius : 1.0;
    const double sin2 = radius > 0.0 ? p.sxy[i] / radius : 0.0;
    const double r_mean = 0.5 * (r1 + r2), r_half = 0.5 * (r1 - r2);
    q.rxx = r_mean + r_half * cos2;
    q.ryy = r_mean - r_half * cos2;
    q.rxy = r_half * sin2;
  }
}

// One kick–drift–kick step. The per-particle parts run fused into the loops
// that must exist anyway (integration.cpp): a step wakes the OpenMP team for
// the drift, the two pair passes and the contact, and once more with XSPH
// (below: the phases, with the files that hold them).
bool Solver::step() {
  if (!failure_.empty()) return false;
  const double dt = dt_;
  rebalance();
  // XSPH needs every particle's half-step velocity before any drifts.
  if (opt_.xsph_epsilon > 0.0) kick(0.5 * dt);
  if (!kick_and_drift(dt)) return false;  // integration.cpp
  if (!update_stress(dt)) return false;   // stress_update.cpp
  update_conduction_correction();         // heat_conduction.cpp
  if (has_contact_) contact_.compute_forces(sys_.particles, nbr_, spin_, dt);
  if (has_segments_) segments_.compute_forces(sys_.particles);
  if (has_wall_) wall_.compute_forces(sys_);
  double max_rate = 0.0;  // momentum, then each particle's closing kick
  if (!update_acceleration(dt, &max_rate)) return false;  // momentum_update.cpp
  t_ += dt;
  ++steps_;
  dt_ = time_step_from(max_rate);
  if (!(dt_ >= opt_.min_dt_ratio * dt_first_)) {
    std::ostringstream m;
    m << "time step collapsed to " << dt_ << " s (first step " << dt_first_ << " s)";
    return fail(m.str());
  }
  return true;
}

std::string Solver::where(std::size_t i) const {
  const ParticleData& p = sys_.particles;
  std::ostringstream m;
  m << "particle " << i << " of body '" << sys_.bodies[p.body[i]].name << "' at "
    << (axisymmetric_ ? "(r, z) = (" : "(") << p.x[i] << ", " << p.y[i] << ") m";
  return m.str();
}

bool Solver::fail(const std::string& what) {
  std::ostringstream m;
  m << "step " << steps_ + 1 << ", t = " << t_ << " s: " << what;
  failure_ = m.str();
  return false;
}

EnergyState Solver::energy() const {
  const ParticleData& p = sys_.particles;
  EnergyState e;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.kinetic += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
    e.internal_total += p.mass[i] * p.state[i].e_int;
    e.plastic += p.plastic_work[i];
    e.thermal += beta_[i] * p.plastic_work[i];
    e.viscous += p.viscous_work[i];
    e.absorbed += absorbed_[i];
  }
  e.stored = e.internal_total - e.plastic - e.viscous;
  if (has_contact_) {
    e.contact = contact_.penalty_energy();
    e.cohesive = contact_.cohesive_energy();
  }
  if (has_wall_) e.contact += wall_.energy();
  if (has_segments_) e.contact += segments_.energy();
  return e;
}

std::size_t Solver::touching_contacts() const {
  return (has_contact_ ? contact_.touching_pairs() : 0) + (has_wall_ ? wall_.touching() : 0) +
         (has_segments_ ? segments_.active() : 0);
}

std::array<double, 2> Solver::momentum() const {
  const ParticleData& p = sys_.particles;
  std::array<double, 2> m{0.0, 0.0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    m[0] += p.mass[i] * p.vx[i];
    m[1] += p.mass[i] * p.vy[i];
  }
  return m;
}

std::array<double, 2> Solver::com_velocity(int body) const {
  const ParticleData& p = sys_.particles;
  const Body& b = sys_.bodies[static_cast<std::size_t>(body)];
  double m = 0.0, px = 0.0, py = 0.0;
  for (std::size_t i = b.begin; i < b.end; ++i) {
    m += p.mass[i];
    px += p.mass[i] * p.vx[i];
    py += p.mass[i] * p.vy[i];
  }
  return {px / m, py / m};
}

double Solver::kinetic_energy(int body) const {
  const ParticleData& p = sys_.particles;
  const Body& b = sys_.bodies[static_cast<std::size_t>(body)];
  double e = 0.0;
  for (std::size_t i = b.begin; i < b.end; ++i)
    e += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
  return e;
}

}  // namespace cs::sph
