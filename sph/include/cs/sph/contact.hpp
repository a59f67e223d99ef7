// Particle–substrate contact: an explicit interaction law on pairs of
// particles of two different bodies, instead of the SPH interaction across the
// bodies (which would glue them and hide rebound; DESIGN.md).
//
// Penalty law (compressive only), per unit depth:
//   f_n = k (d0 − r)  for r < d0,   k = κ K,   stored energy ½ k (d0 − r)²,
// with d0 the contact distance (one spacing: the particles' surfaces touch)
// and K = ρ0 c0² the bulk modulus, so a column of particles pressed through
// the contact layer responds like a layer of modulus κK and thickness dx.
//
// The pairs carry a bond slot with the deck's mixed-mode cohesive law
// (cs/mat/cohesive_law.hpp). Each particle of the powder particle holds at
// most one intact bond: it forms on the particle's closest touching pair
// (compression) that never carried one. Its openings are
//   δn = r − d0 (the centre distance beyond contact),
//   δt = (x_a − x_b)·t, t ⊥ n the bond's frame,
// with the frame n set to the pair direction while the pair is compressed
// (the weld follows the surfaces under pressure: no shear opening in
// compression) and, once it opens, turned with the mean spin ½(ω_a + ω_b) of
// the two particles, so that a rigid rotation of the pair opens nothing.
// The bond pulls the particle by −A (Tn e_r + Tt t), A its area. Beyond the
// law's breaking opening the bond is broken for good; the particle may weld
// again on a fresh contact.
//
// Bond area (`[sph] bond_area`). `tributary` (the default) measures it: the
// bond belongs to its powder-particle particle (under both matchings), and
// its length along the interface is half the distance to the nearest
// interface particle of the powder particle on each side along t (a
// particle with a contact pair within reach, bonded or not; the axis
// reflection counts in axisymmetry); with one side free it is that of the
// other side, with both free dx. So crowded particles share the length they
// span, and a stretched splat bonds over its stretched length. `lattice` is
// the seed's count: ℓ = dx per bond, (intact bonds) × dx.
//
// Bond matching. With `particle` matching (the default) only the powder
// particle's side is limited: a substrate particle may hold bonds of several
// powder particles. Where the powder particles crowd along the interface
// (the compressed jet root at fine resolution: at r = 30 and 900 m/s half of
// the bonded particles lie within 0.7 dx of another bonded one) the bonded
// length then exceeds the interface's. `one_to_one` matching also limits
// each substrate particle to one intact bond, so that (intact bonds) × dx
// is bounded by both surfaces' lengths: each powder particle without a bond
// proposes its closest touching never-bonded pair whose substrate particle
// holds no intact bond, and each such substrate particle accepts its closest
// proposal (ties to the lower index); a refused particle proposes its next
// choice at the next step. Deterministic for any thread count. The seed's F = 3 mN is a force
// of unknown area: the deck gives the traction σc (see the seed deck for the
// mapping and results/README.md for the sensitivity). Pairs are gathered per
// particle in list order (deterministic).
//
// Axisymmetric: a pair is two rings, and its forces, energies and bond
// tractions per unit length act along the pair's mean circumference
// 2π (r_a + r_b)/2 (the pair weight), so the force on ring a is minus that on
// ring b (z-momentum conserved) and a bond of length ℓ holds the area
// 2π r̄ ℓ. The weight follows the rings as they move, which the penalty
// energy ½kδ² × weight does not differentiate: its radial derivative is not
// applied (a second-order term in the overlap δ, measured with the energy
// budget).
#pragma once

#include "cs/mat/cohesive_law.hpp"
#include "cs/sph/neighbor_search.hpp"
#include "cs/sph/particle_system.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cs::sph {

class PenaltyContact {
public:
  PenaltyContact() = default;
  PenaltyContact(double stiffness, double distance) : k_(stiffness), d0_(distance) {}
  /// Repulsive normal force per unit depth at centre distance r [N/m].
  double force(double r) const { return r < d0_ ? k_ * (d0_ - r) : 0.0; }
  /// Stored penalty energy per unit depth [J/m].
  double energy(double r) const { return r < d0_ ? 0.5 * k_ * (d0_ - r) * (d0_ - r) : 0.0; }
  double stiffness() const { return k_; }
  double distance() const { return d0_; }

private:
  double k_ = 0.0, d0_ = 0.0;
};

/// The interaction pairs between body A (the powder particle) and body B (the
/// substrate), rebuilt with the neighbour lists; bond states persist.
struct ContactPairs {
  std::vector<int> a, b;             ///< particle of body A, particle of body B
  std::vector<double> fx, fy;        ///< force on a; b gets −(fx, fy) [N/m]
  std::vector<double> energy;        ///< stored penalty energy of the pair [J/m]
  std::vector<double> cohesive;      ///< work of the pair's cohesive traction so far [J/m]
  std::vector<double> ref_nx, ref_ny;///< bond frame: normal n (see above)
  std::vector<double> bond_length;   ///< tributary length ℓ of the bond this step [m]
  std::vector<double> bond_energy;   ///< the law's energy per area at the last step [J/m²]
  std::vector<std::uint8_t> touching;///< pair in compression this step
  std::vector<std::uint8_t> bonded;  ///< a cohesive bond formed on this pair
  std::vector<std::uint8_t> proposed;///< bond proposed this step (one_to_one matching)
  std::vector<double> distance;      ///< centre distance of the pair this step [m]
  std::vector<double> weight;        ///< 1, or the mean circumference 2π r̄ (axisymmetric) [m]
  std::vector<mat::CohesiveBond> bond;
  std::vector<int> a_offset;         ///< pairs of A-particle i: [a_offset[i−A.begin], a_offset[i−A.begin+1])
  std::vector<int> b_offset, b_pairs;///< pairs of B-particle j: b_pairs[b_offset[j−B.begin] …]
  double dissipated_cohesive = 0.0;  ///< work of separation of bonds that left the list [J/m]
  std::size_t departed_bonds = 0;    ///< bonds that left the list (broken)

  std::size_t size() const { return a.size(); }

  template <class Archive>
  void checkpoint(Archive& ar, const std::string& at) {
    ar(at + "a", a), ar(at + "b", b), ar(at + "fx", fx), ar(at + "fy", fy);
    ar(at + "energy", energy), ar(at + "cohesive", cohesive), ar(at + "touching", touching);
    ar(at + "bonded", bonded), ar(at + "proposed", proposed), ar(at + "distance", distance);
    ar(at + "weight", weight), ar(at + "ref_nx", ref_nx), ar(at + "ref_ny", ref_ny);
    ar(at + "bond_length", bond_length), ar(at + "bond_energy", bond_energy);
    ar(at + "bond", bond), ar(at + "a_offset", a_offset), ar(at + "b_offset", b_offset);
    ar(at + "b_pairs", b_pairs), ar(at + "dissipated_cohesive", dissipated_cohesive);
    ar(at + "departed_bonds", departed_bonds);
  }

  /// After a restore into a system of `n` particles: empty when every pair
  /// array has one entry per pair and every pair names two particles.
  std::string restored_fault(std::size_t n) const {
    const std::size_t m = a.size();
    for (std::size_t s : {b.size(), fx.size(), fy.size(), energy.size(), cohesive.size(),
                          ref_nx.size(), ref_ny.size(), bond_length.size(), bond_energy.size(),
                          touching.size(), bonded.size(), proposed.size(), distance.size(),
                          weight.size(), bond.size()})
      if (s != m) return "sph.contact.pairs has arrays of different lengths";
    for (std::size_t q = 0; q < m; ++q)
      if (a[q] < 0 || b[q] < 0 || static_cast<std::size_t>(a[q]) >= n || static_cast<std::size_t>(b[q]) >= n)
        return "sph.contact.pairs names no particle";
    for (int q : b_pairs)
      if (q < 0 || static_cast<std::size_t>(q) >= m) return "sph.contact.pairs.b_pairs names no pair";
    for (const std::vector<int>* off : {&a_offset, &b_offset})
      for (std::size_t k = 0; k < off->size(); ++k)
        if ((*off)[k] < 0 || static_cast<std::size_t>((*off)[k]) > std::max(m, b_pairs.size()) ||
            (k > 0 && (*off)[k] < (*off)[k - 1]))
          return "sph.contact.pairs has offsets out of order";
    return {};
  }
};

/// Which particles may hold an intact bond (see the file comment).
enum class BondMatching {
  particle,   ///< at most one per powder-particle particle (default)
  one_to_one  ///< and at most one per substrate particle
};

/// How a bond's interface area is found (see the file comment).
enum class BondArea {
  tributary,  ///< measured from the interface particles' positions (default)
  lattice     ///< dx per bond, the seed's count
};

class ContactInterface {
public:
  ContactInterface() = default;
  ContactInterface(int body_a, int body_b, PenaltyContact penalty,
                   std::optional<mat::CohesiveLaw> cohesion, double spacing,
                   BondMatching matching = BondMatching::particle,
                   BondArea area = BondArea::tributary, bool rings = false)
      : body_a_(body_a), body_b_(body_b), penalty_(penalty), cohesion_(cohesion),
        spacing_(spacing), matching_(matching), area_(area), rings_(rings) {}

  /// Re-collects the pairs from fresh neighbour lists, carrying bond states over.
  void rebuild(const NeighborSearch& nbr, const ParticleSystem& s);
  /// Pair forces and energies at the current positions (updates bonds);
  /// `spin` ω = ½(∂v_y/∂x − ∂v_x/∂y) per particle turns the open bonds'
  /// frames over the step `dt` (0 before the first step).
  void compute_forces(const ParticleData& p, const NeighborSearch& nbr,
                      const std::vector<double>& spin, double dt);
  /// Adds particle i's contact force to (fx, fy) [N/m; N on a ring].
  void gather(std::size_t i, int body, double& fx, double& fy) const;

  /// Largest distance at which a pair can still interact [m].
  double reach() const {
    return penalty_.distance() + (cohesion_ ? cohesion_->breaking_opening() : 0.0);
  }
  int body_a() const { return body_a_; }
  int body_b() const { return body_b_; }
  const ContactPairs& pairs() const { return pairs_; }
  const PenaltyContact& penalty() const { return penalty_; }
  bool cohesive() const { return cohesion_.has_value(); }

  /// Bond state of each point of the system, for the field frames: 1 = holds
  /// an intact bond, −1 = has held one, all broken now, 0 = never bonded
  /// (and every point of a body other than A).
  std::vector<double> bond_state(std::size_t n_points) const;

  std::size_t touching_pairs() const;
  std::size_t intact_bonds() const;
  /// Σ ℓ of the intact bonds [m], and their area Σ ℓ × weight (plane
  /// strain: per unit depth [m²/m]; axisymmetric: the rings' area [m²]).
  double bonded_length() const;
  double bonded_area() const;
  /// Bonds broken so far (still in the pair list, or left it broken).
  std::size_t broken_bonds() const;
  /// Stored penalty energy [J/m].
  double penalty_energy() const;
  /// Work of the cohesive tractions: stored in intact bonds + dissipated by broken ones [J/m].
  double cohesive_energy() const;

  /// The pairs and bond histories (run checkpoints).
  template <class Archive>
  void checkpoint(Archive& ar, const std::string& at) {
    pairs_.checkpoint(ar, at + "pairs.");
    ar(at + "ever_bonded", ever_bonded_), ar(at + "b_intact", b_intact_);
    ar(at + "a_begin", a_begin_), ar(at + "b_begin", b_begin_);
  }

private:
  void mark_substrate_particles_with_intact_bonds();
  void accept_one_bond_per_substrate_particle();
  /// ℓ of the bond of A-particle i with frame tangent (tx, ty) (see above).
  double tributary_length(const ParticleData& p, const NeighborSearch& nbr, std::size_t i,
                          double tx, double ty) const;
  /// Opens, turns and loads the bond of pair q; returns the force on a
  /// along (e_r, t) per unit weight [N/m] and books its work.
  void load_bond(std::size_t q, const ParticleData& p, const NeighborSearch& nbr,
                 const std::vector<double>& spin, double dt, double& f_radial,
                 double& f_tangent);

  int body_a_ = 0, body_b_ = 1;
  PenaltyContact penalty_;
  std::optional<mat::CohesiveLaw> cohesion_;
  double spacing_ = 0.0;  ///< dx: the lattice bond length
  BondMatching matching_ = BondMatching::particle;
  BondArea area_ = BondArea::tributary;
  bool rings_ = false;  ///< axisymmetric: pairs of rings (see the file comment)
  ContactPairs pairs_;
  std::vector<std::uint8_t> ever_bonded_;  ///< per A particle: has held a bond
  std::vector<std::uint8_t> b_intact_;     ///< per B particle: holds an intact bond (one_to_one)
  std::vector<std::uint8_t> interface_;    ///< per A particle: an interface particle (this step; not state)
  std::size_t a_begin_ = 0, b_begin_ = 0;
};

}  // namespace cs::sph
