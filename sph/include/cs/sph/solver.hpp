// The SPH solid solver: 2D plane strain or axisymmetric, updated Lagrangian,
// explicit.
//
// Per step (kick–drift–kick leapfrog, second order; Verlet 1967):
//   v^{n+½} = v^n + ½Δt a^n;   x^{n+1} = x^n + Δt v^{n+½}  (+ XSPH)
//   L_i = [Σ_j (m_j/ρ_i)(v_j − v_i) ⊗ ∇_i W_ij] B_i                (stress_update.cpp)
//       B_i = [−Σ_j (m_j/ρ_i) r_ij ⊗ ∇_i W_ij]⁻¹ (Randles & Libersky 1996;
//       Bonet & Lok 1999), or I when switched off or ill-conditioned
//   ρ_i ← ρ_i exp(−tr L_i Δt)  (continuity)  or  Σ_j m_j W_ij  (seed Eq. 4)
//   σ_i ← MaterialModel::update(ΔD = sym L Δt, ΔW = skew L Δt, ρ_i)   plane strain: ΔD_zz = 0
//   a_i = Σ_j m_j (σ_iB_i/ρ_i² + σ_jB_j/ρ_j² − Π_ij I + (R_i + R_j) f_ij^n) ∇_i W_ij + f_contact/m_i
//                                                                   (momentum_update.cpp)
//   v^{n+1} = v^{n+½} + ½Δt a^{n+1}
// Signs of seed Eqs. 5–6: with σ = −pI the momentum equation reduces to
// Monaghan's −Σ m_j (p_i/ρ_i² + p_j/ρ_j² + Π_ij)∇W, so Π enters like a
// pressure (−Π I in the stress form). Every pair term is antisymmetric in
// (i, j), so linear momentum is conserved to round-off; the correction B
// enters the momentum equation exactly as it enters L, so the stress power
// Σ m_i σ_i:L_i/ρ_i equals minus the kinetic-energy rate (energy conserved;
// a corrected L with an uncorrected momentum equation loses ~10 % of the
// impact energy budget). The work of the
// artificial terms S_ij = −Π_ij I + (R_i + R_j) f^n goes into the internal
// energy, de_i/dt = −½ Σ_j m_j v_ij · S_ij ∇_i W_ij, which closes the energy
// budget exactly in the semi-discrete equations (Monaghan 1992 Eq. 4.3).
//
// Axisymmetric (x = r, y = z; rings about the z axis). The cylindrical
// momentum equation, multiplied by r, reads η dv/dt = ∇·(2π r σ) − 2π σ_θθ e_r
// with the area density η = 2π r ρ (mass per meridian area) and ∇ the (r, z)
// gradient: a plane problem in η and S = 2π r σ with a hoop body force
// (Brookshaw 2003, ANZIAM J. 44 E; Omang, Børve & Trulsen 2006, JCP 213,
// Sect. 4). The plane-strain formulas above are applied to it with ring
// masses m = 2π r ρ0 A, ρ → η and σ/ρ² → S/η² = σ/(2π r ρ²):
//   a_i = Σ_j m_j (σ_iB_i/(2π r_i ρ_i²) + σ_jB_j/(2π r_j ρ_j²) − Π_ij I + …) ∇_i W_ij
//         − σ_θθ,i/(ρ_i r_i) e_r,           Π_ij with η̄_ij in place of ρ̄_ij;
//   L_i = [Σ_j (m_j/η_i)(v_j − v_i) ⊗ ∇_i W_ij] B_i,   D_θθ = v_r,i/r_i;
//   ρ_i ← ρ_i exp(−(tr L_i + v_r,i/r_i)Δt)  or  Σ_j m_j W_ij/(2π r_i).
// Every pair term carries m_i m_j times a factor symmetric in (i, j), so the
// rings' z-momentum is conserved pairwise, to round-off (unlike the
// area-mass form m_j/(2π r_j) of Spheral's SolidSPHRZ, whose pair forces
// differ by r_i/r_j); the hoop force is the power conjugate of D_θθ, so the
// stress power is Σ m_i σ_i:D_i/ρ_i in 3D and energy is conserved as in plane
// strain. Near the axis, 1/r uses r ≥ h/4 (Spheral's safeInv(r, 0.25 h)), and
// each particle within the list radius of the axis sees the reflections of
// its neighbours (neighbor_search.hpp): x, v_x, σ_rz, B_rz and R_rz change
// sign. The reflections make the axis a symmetry plane of the pair sums; the
// corrected gradient B is then full rank there as in the interior.
#pragma once

#include "cs/sph/contact.hpp"
#include "cs/sph/kernel.hpp"
#include "cs/sph/neighbor_search.hpp"
#include "cs/sph/parallel.hpp"
#include "cs/sph/particle_system.hpp"
#include "cs/sph/rigid_wall.hpp"
#include "cs/sph/segment_contact.hpp"
#include "cs/sph/sph_options.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <utility>
#include <optional>
#include <string>
#include <vector>

namespace cs::sph {

/// Energies per unit depth [J/m]; axisymmetric: of the body of revolution [J].
struct EnergyState {
  double kinetic = 0.0;
  double internal_total = 0.0;  ///< Σ m e_int: stored + plastic + artificial heating
  double stored = 0.0;          ///< elastic + volumetric: internal_total − plastic − viscous
  double plastic = 0.0;         ///< cumulative plastic work
  double thermal = 0.0;         ///< Taylor–Quinney share of the plastic work
  double viscous = 0.0;         ///< cumulative artificial viscosity + artificial stress work
  double contact = 0.0;         ///< stored penalty energy
  double cohesive = 0.0;        ///< cohesive work (stored + dissipated)
  double absorbed = 0.0;        ///< removed by the absorbing layer (external work)
  double total() const { return kinetic + internal_total + contact + cohesive; }
};

/// Particles outside this box mean a blow-up.
struct DomainBox {
  double x_min, x_max, y_min, y_max;
};

/// The contact between two bodies (−1: none). `rigid_wall`: body B is a
/// rigid substrate whose top surface y = 0 body A meets as a frictionless
/// plane (rigid_wall.hpp) instead of through particle pairs; no cohesion.
struct ContactSetup {
  int body_a = -1, body_b = -1;
  std::optional<mat::CohesiveLaw> cohesion;
  bool rigid_wall = false;
};

class Solver {
public:
  Solver(ParticleSystem system, const SphOptions& options, const ContactSetup& contact,
         const DomainBox& domain);

  /// Advances one step. Returns false on a blow-up; failure() then says what
  /// happened (step, time, particle, field); the state is that of the failing step.
  bool step();
  const std::string& failure() const { return failure_; }

  double time() const { return t_; }
  double dt() const { return dt_; }
  long long steps() const { return steps_; }
  const ParticleSystem& system() const { return sys_; }
  const ContactInterface& contact() const { return contact_; }
  /// The segment backstop ([sph] segment_contact), if on.
  const SegmentContact* segment_contact() const { return has_segments_ ? &segments_ : nullptr; }
  /// Contact pairs in compression, and particles pressed on a rigid wall.
  std::size_t touching_contacts() const;
  const SphOptions& options() const { return opt_; }
  double smoothing_length() const { return h_; }
  long long neighbor_builds() const { return nbr_.builds(); }
  double mean_neighbors() const { return nbr_.mean_count(); }
  /// Pair work of the steps so far (this process's, not checkpointed), per
  /// particle-step: Verlet-list entries (the velocity-gradient pass, skin
  /// included) and neighbours inside the support 2h (the momentum pass).
  double list_entries_per_particle_step() const { return per_particle_step(list_entries_); }
  double neighbors_per_particle_step() const { return per_particle_step(inside_entries_); }

  /// Damping rate [1/s] per particle of an absorbing layer (0 outside it).
  void set_absorbing_layer(std::vector<double> damping_rate);

  EnergyState energy() const;
  /// Σ m v over all particles (fixed ones included, at rest) [kg m/s per m].
  std::array<double, 2> momentum() const;
  /// Centre-of-mass velocity of one body.
  std::array<double, 2> com_velocity(int body) const;
  /// Kinetic energy of one body [J/m].
  double kinetic_energy(int body) const;

  /// Every state and history variable (run checkpoints, cs/io/checkpoint.hpp):
  /// the particles in their order, the neighbour lists and the build
  /// positions, the contact pairs and bonds, the per-particle work arrays
  /// that carry over from one step to the next, time and step. A solver built
  /// from the same deck and then restored continues bitwise as the saved one.
  template <class Archive>
  void checkpoint(Archive& ar) {
    const std::size_t n = sys_.particles.size();  // as the deck built it
    sys_.particles.checkpoint(ar, "sph.particles.");
    nbr_.checkpoint(ar, "sph.neighbors.");
    contact_.checkpoint(ar, "sph.contact.");
    wall_.checkpoint(ar, "sph.wall.");
    if (has_segments_) segments_.checkpoint(ar, "sph.segments.");
    const char* at = "sph.solver.";
    for (const auto& [name, v] : std::initializer_list<std::pair<const char*, std::vector<double>*>>{
             {"rho_next", &rho_next_}, {"pair_f", &pair_f_}, {"pair_w", &pair_w_},
             {"corr00", &corr00_}, {"corr01", &corr01_}, {"corr11", &corr11_},
             {"eta", &eta_}, {"hoop", &hoop_}, {"mu_max", &mu_max_}, {"balsara", &balsara_},
             {"damping_rate", &damping_rate_}, {"absorbed", &absorbed_}, {"beta", &beta_}})
      ar(at + std::string(name), *v);
    ar("sph.solver.near", near_), ar("sph.solver.near_count", near_count_);
    ar("sph.solver.t", t_), ar("sph.solver.dt", dt_), ar("sph.solver.dt_first", dt_first_);
    ar("sph.solver.steps", steps_), ar("sph.solver.failure", failure_);
    if constexpr (!Archive::saving) {
      // A checkpoint that passed its checksums must still fit this run: an
      // index out of range would be read as memory, not as a particle.
      std::string why = sys_.particles.restored_fault(n, sys_.bodies.size());
      if (why.empty()) why = nbr_.restored_fault(n);
      if (why.empty()) why = contact_.pairs().restored_fault(n);
      if (!why.empty()) ar.fail(why);
    }
  }

private:
  void rebuild_neighbors();
  void rebalance();
  void store_stress(std::size_t i, const mat::Mat3& sigma, double rho, double r);
  /// The radius r = |x| of a ring, floored at h/4 for the 1/r terms.
  double ring_radius(double x) const { return std::max(std::abs(x), 0.25 * h_); }
  // integration.cpp
  void kick(double half_dt);
  template <bool kRZ>
  std::array<double, 2> xsph_velocity(std::size_t i) const;
  bool kick_and_drift(double dt);
  double close_particle_step(std::size_t i, double dt);
  double particle_rate(std::size_t i) const;
  double time_step_from(double max_rate) const;
  void pack_motion();
  void pack_motion(std::size_t i) {
    const ParticleData& p = sys_.particles;
    motion_[i] = {p.x[i], p.y[i], p.vx[i], p.vy[i], p.mass[i], {0.0, 0.0, 0.0}};
  }
  bool update_stress(double dt);     // stress_update.cpp
  template <bool kRZ>
  bool update_stress_in(double dt);
  // momentum_update.cpp; with next_rate, each particle's step is closed
  // (close_particle_step) and the largest signal rate returned there.
  bool update_acceleration(double dt, double* next_rate = nullptr);
  template <bool kExponentIs4, bool kRZ, bool kLimited>
  bool accelerate(double dt, double* next_rate);
  double stable_time_step() const;
  // heat_conduction.cpp
  void setup_heat_conduction();
  template <bool kRZ>
  double conduction_rate(std::size_t i) const;  ///< de_i/dt of conduction [W/kg]
  void update_conduction_correction();  ///< C_i of every particle, after update_stress
  template <bool kRZ>
  void update_conduction_correction_in();
  std::string where(std::size_t i) const;
  bool fail(const std::string& what);

  ParticleSystem sys_;
  SphOptions opt_;
  DomainBox domain_;
  bool axisymmetric_;
  double dx_, h_;
  CubicSplineKernel2D kernel_;
  double list_radius_, skin_;
  NeighborSearch nbr_;
  ContactInterface contact_;
  bool has_contact_ = false;
  SegmentContact segments_;
  bool has_segments_ = false;
  RigidWall wall_;
  bool has_wall_ = false;
  double contact_dt_limit_ = 0.0;
  bool conducting_ = false;           // a body has k > 0 (heat_conduction.cpp)
  double conduction_dt_limit_ = 0.0;  // ζ ρ c h²/k

  // Work arrays (per particle).
  std::vector<double> rho_next_;
  // The neighbours inside the support of the last update_stress, in Verlet-list
  // order (the list also carries the skin, about a fifth of its entries):
  // update_acceleration and XSPH run over these only. Their kernel values,
  // (dW/dr)/r and W, in the same slots, reused at the same positions.
  std::vector<int> near_, near_count_;
  std::vector<double> pair_f_, pair_w_;
  // What the momentum pass reads of a neighbour j, packed per particle (two
  // cache lines) by update_stress: one gather base instead of fifteen arrays.
  // rho is η in axisymmetry; a.. = σ B/ρ², r.. = the artificial stress R.
  // Written and read within one step, so not checkpointed.
  struct alignas(64) NeighborState {
    double x, y, vx, vy, mass, rho, c, balsara;
    double axx, axy, ayx, ayy, rxx, rxy, ryy, T;
  };
  std::vector<NeighborState> packed_;
  // What the velocity-gradient pass reads of a neighbour, packed the same way
  // (one cache line) by the drift.
  struct alignas(64) NeighborMotion {
    double x, y, vx, vy, mass, unused[3];
  };
  std::vector<NeighborMotion> motion_;
  std::vector<double> corr00_, corr01_, corr11_;  // kernel-gradient correction B (symmetric)
  std::vector<double> cond00_, cond01_, cond11_;  // conduction correction C (heat_conduction.cpp)
  // Axisymmetric only: the pair density η = 2π r ρ (plane strain reads ρ)
  // and the hoop acceleration σ_θθ/(ρ r).
  std::vector<double> eta_, hoop_;
  std::vector<double> mu_max_;           // largest approach μ_ij of the step
  std::vector<double> balsara_;          // Balsara factor f_i (1 when the switch is off)
  std::vector<double> vgrad_;            // L_i (xx, xy, yx, yy) of the step, for av_limiter
  std::vector<double> spin_;             // ω = ½(∂v_y/∂x − ∂v_x/∂y), turns the bond frames
  std::vector<double> damping_rate_;     // absorbing layer [1/s]
  std::vector<double> absorbed_;         // energy taken by the absorbing layer [J/m]
  std::vector<double> beta_;             // Taylor–Quinney per particle
  // The splits of the two pair passes between threads (parallel.hpp; the
  // drift takes the velocity-gradient pass's), cut by a cost estimate that
  // reads whether each particle yielded in the last step. None changes a
  // result, so none is checkpointed.
  BalancedSplit stress_split_, momentum_split_;
  std::vector<unsigned char> yielded_;

  double per_particle_step(long long entries) const {
    return pair_passes_ > 0 ? static_cast<double>(entries) / static_cast<double>(pair_passes_) : 0.0;
  }
  long long list_entries_ = 0, inside_entries_ = 0, pair_passes_ = 0;  // sums over particle-steps

  double t_ = 0.0, dt_ = 0.0, dt_first_ = 0.0;
  long long steps_ = 0;
  std::string failure_;
};

}  // namespace cs::sph
