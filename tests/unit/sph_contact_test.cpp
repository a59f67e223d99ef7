// Penalty contact between two bodies: compressive only, force k (d0 − r),
// equal and opposite on the pair, stored energy ½ k (d0 − r)²; the cohesive
// bond pulls with σc ℓ once formed and breaks for good at δc; its frame
// turns with the pair, and its length is measured along the interface. The rigid
// wall: the same law against a plane, without friction.
#include "cs/mat/material_library.hpp"
#include "cs/sph/contact.hpp"
#include "cs/sph/lattice.hpp"
#include "cs/sph/rigid_wall.hpp"
#include "cs/sph/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace {

using namespace cs::sph;

const std::vector<double> kNoSpin(64, 0.0);  // ω per particle: none

struct TwoParticles {
  ParticleSystem s{1e-6};
  NeighborSearch nbr;
  ContactInterface contact;

  TwoParticles(double distance, std::optional<cs::mat::CohesiveLaw> cohesion) {
    const cs::mat::MaterialModel m(cs::mat::find_material("aluminium-seed"));
    s.add_body("a", m, 300.0);
    s.add_particle(0.0, distance, 0.0, 0.0);
    s.add_body("b", m, 300.0);
    s.add_particle(0.0, 0.0, 0.0, 0.0);
    contact = ContactInterface(0, 1, PenaltyContact(1e10, 1e-6), cohesion, 1e-6);
    nbr.build(s.particles, 3e-6, 2e-6, 0, 1);
    contact.rebuild(nbr, s);
  }
  void move_a_to(double y) {
    s.particles.y[0] = y;
    contact.compute_forces(s.particles, nbr, kNoSpin, 0.0);
  }
  void force_on(std::size_t i, double& fx, double& fy) const {
    fx = fy = 0.0;
    contact.gather(i, s.particles.body[i], fx, fy);
  }
};

TEST(SphContact, PenaltyIsCompressiveOnlyAndEqualOpposite) {
  TwoParticles t(0.9e-6, std::nullopt);
  t.move_a_to(0.9e-6);  // overlap 0.1 µm
  double fxa, fya, fxb, fyb;
  t.force_on(0, fxa, fya);
  t.force_on(1, fxb, fyb);
  EXPECT_NEAR(fya, 1e10 * 0.1e-6, 1e-6);  // pushes a up
  EXPECT_EQ(fya, -fyb);
  EXPECT_EQ(fxa, 0.0);
  EXPECT_NEAR(t.contact.penalty_energy(), 0.5 * 1e10 * 0.1e-6 * 0.1e-6, 1e-12);
  EXPECT_EQ(t.contact.touching_pairs(), 1u);
  t.move_a_to(1.1e-6);  // apart: no tension
  t.force_on(0, fxa, fya);
  EXPECT_EQ(fya, 0.0);
  EXPECT_EQ(t.contact.touching_pairs(), 0u);
}

TEST(SphContact, CohesiveBondPullsUntilCriticalOpening) {
  const cs::mat::CohesiveLaw law(cs::mat::CohesiveShape::dugdale, 6.1e6, 0.2e-6);
  TwoParticles t(0.95e-6, law);
  double fx, fy;
  t.move_a_to(0.95e-6);  // contact forms the bond
  t.move_a_to(1.1e-6);   // opening 0.1 µm < δc: pulled back with σc ℓ
  t.force_on(0, fx, fy);
  EXPECT_NEAR(fy, -6.1e6 * 1e-6, 1e-9);
  EXPECT_EQ(t.contact.intact_bonds(), 1u);
  t.move_a_to(1.25e-6);  // beyond δc: broken for good
  t.force_on(0, fx, fy);
  EXPECT_EQ(fy, 0.0);
  t.move_a_to(1.1e-6);
  t.force_on(0, fx, fy);
  EXPECT_EQ(fy, 0.0);
  EXPECT_EQ(t.contact.intact_bonds(), 0u);
  EXPECT_NEAR(t.contact.cohesive_energy(), law.fracture_energy() * 1e-6, 1e-15);
}

/// Two rows of five particles (spacing 1 µm), row a above row b.
struct TwoRows {
  ParticleSystem s{1e-6};
  NeighborSearch nbr;
  ContactInterface contact;
  static constexpr int kN = 5;

  explicit TwoRows(const cs::mat::CohesiveLaw& law) {
    const cs::mat::MaterialModel m(cs::mat::find_material("aluminium-seed"));
    s.add_body("a", m, 300.0);
    for (int i = 0; i < kN; ++i) s.add_particle(i * 1e-6, 1.5e-6, 0.0, 0.0);
    s.add_body("b", m, 300.0);
    for (int i = 0; i < kN; ++i) s.add_particle(i * 1e-6, 0.0, 0.0, 0.0);
    contact = ContactInterface(0, 1, PenaltyContact(1e10, 1e-6), law, 1e-6, BondMatching::particle,
                               BondArea::lattice);
    nbr.build(s.particles, 3e-6, 2e-6, 0, 1);
    contact.rebuild(nbr, s);
  }
  /// Moves row a to height y; returns the work done on row a by the contact
  /// forces over the move (trapezoid rule on the force before and after).
  double move_row_a_to(double y) {
    const double f0 = force_on_a(), y0 = s.particles.y[0];
    for (int i = 0; i < kN; ++i) s.particles.y[static_cast<std::size_t>(i)] = y;
    contact.compute_forces(s.particles, nbr, kNoSpin, 0.0);
    return 0.5 * (f0 + force_on_a()) * (y - y0);
  }
  double force_on_a() const {
    double fx = 0.0, fy = 0.0;
    for (std::size_t i = 0; i < kN; ++i) contact.gather(i, 0, fx, fy);
    return fy;
  }
};

TEST(SphCohesion, PullingApartDissipatesTractionTimesDeltaCPerBondArea) {
  const cs::mat::CohesiveLaw law(cs::mat::CohesiveShape::dugdale, 50e6, 0.2e-6);
  TwoRows t(law);
  t.move_row_a_to(0.98e-6);  // contact: one bond per particle of row a
  ASSERT_EQ(t.contact.intact_bonds(), 5u);
  t.move_row_a_to(1.0e-6);  // penalty released, opening 0
  // Pull row a up in small steps to 1.3 µm: the bonds resist with σc ℓ each
  // until the opening reaches δc, then break.
  double work_against_bonds = 0.0;
  for (int k = 1; k <= 3000; ++k) work_against_bonds -= t.move_row_a_to(1.0e-6 + k * 1e-10);
  EXPECT_EQ(t.contact.intact_bonds(), 0u);
  EXPECT_EQ(t.contact.broken_bonds(), 5u);
  const double expected = 5 * law.fracture_energy() * 1e-6;  // 5 bonds × σc δc × (ℓ = dx) per unit depth
  EXPECT_NEAR(t.contact.cohesive_energy(), expected, 1e-12 * expected);
  // The work the pull did against the bonds equals σc δc per unit bond area,
  // to the step size.
  EXPECT_NEAR(work_against_bonds, expected, 2e-3 * expected);
  EXPECT_EQ(t.force_on_a(), 0.0);  // separated: nothing pulls any more
  // Frames: every particle of row a has held a bond, all broken (−1); row b never holds one.
  const std::vector<double> state = t.contact.bond_state(t.s.size());
  for (std::size_t i = 0; i < 2 * TwoRows::kN; ++i) EXPECT_EQ(state[i], i < TwoRows::kN ? -1.0 : 0.0) << i;
}

TEST(SphCohesion, CompressionWithoutPullingLeavesBondsIntact) {
  const cs::mat::CohesiveLaw law(cs::mat::CohesiveShape::dugdale, 50e6, 0.2e-6);
  TwoRows t(law);
  for (double y : {0.98e-6, 0.9e-6, 0.8e-6, 0.95e-6, 1.0e-6}) t.move_row_a_to(y);
  EXPECT_EQ(t.contact.intact_bonds(), 5u);  // one per particle of a, however hard pressed
  EXPECT_EQ(t.contact.broken_bonds(), 0u);
  const std::vector<double> state = t.contact.bond_state(t.s.size());
  for (std::size_t i = 0; i < 2 * TwoRows::kN; ++i) EXPECT_EQ(state[i], i < TwoRows::kN ? 1.0 : 0.0) << i;
}

// A crowded interface: row a has twice row b's density (spacing 0.5 µm over
// 1 µm), pressed so that every particle of a touches row b (at 0.8 µm height
// the in-between ones are 0.94 µm < d0 = 1 µm from their two b neighbours).
struct CrowdedRows {
  ParticleSystem s{1e-6};
  NeighborSearch nbr;
  ContactInterface contact;
  static constexpr int kB = 5, kA = 2 * kB - 1;

  CrowdedRows(const cs::mat::CohesiveLaw& law, BondMatching matching,
              BondArea area = BondArea::lattice) {
    const cs::mat::MaterialModel m(cs::mat::find_material("aluminium-seed"));
    s.add_body("a", m, 300.0);
    for (int i = 0; i < kA; ++i) s.add_particle(i * 0.5e-6, 1.5e-6, 0.0, 0.0);
    s.add_body("b", m, 300.0);
    for (int i = 0; i < kB; ++i) s.add_particle(i * 1e-6, 0.0, 0.0, 0.0);
    contact = ContactInterface(0, 1, PenaltyContact(1e10, 1e-6), law, 1e-6, matching, area);
    nbr.build(s.particles, 3e-6, 2e-6, 0, 1);
    contact.rebuild(nbr, s);
  }
  void move_row_a_to(double y) {
    for (int i = 0; i < kA; ++i) s.particles.y[static_cast<std::size_t>(i)] = y;
    contact.compute_forces(s.particles, nbr, kNoSpin, 0.0);
  }
};

TEST(SphCohesion, ParticleMatchingBondsEveryCrowdedParticle) {
  const cs::mat::CohesiveLaw law(cs::mat::CohesiveShape::dugdale, 50e6, 0.2e-6);
  CrowdedRows t(law, BondMatching::particle);
  t.move_row_a_to(0.8e-6);
  t.move_row_a_to(0.8e-6);
  // 9 bonds of ℓ = 1 µm over a 4 µm interface: the bonded length overcounts.
  EXPECT_EQ(t.contact.intact_bonds(), static_cast<std::size_t>(CrowdedRows::kA));
}

TEST(SphCohesion, OneToOneMatchingBondsEachSubstrateParticleOnce) {
  const cs::mat::CohesiveLaw law(cs::mat::CohesiveShape::dugdale, 50e6, 0.2e-6);
  CrowdedRows t(law, BondMatching::one_to_one);
  for (int step = 0; step < 3; ++step) t.move_row_a_to(0.8e-6);  // proposals repeat, stay refused
  ASSERT_EQ(t.contact.intact_bonds(), static_cast<std::size_t>(CrowdedRows::kB));
  // Each b particle took the closest proposal: the a particle straight above it (even index).
  const std::vector<double> state = t.contact.bond_state(t.s.size());
  for (int i = 0; i < CrowdedRows::kA; ++i)
    EXPECT_EQ(state[static_cast<std::size_t>(i)], i % 2 == 0 ? 1.0 : 0.0) << i;
  // Pulled apart: 5 bonds × σc δc × ℓ dissipated, not 9.
  for (int k = 1; k <= 100; ++k) t.move_row_a_to(1.0e-6 + k * 1e-8);
  EXPECT_EQ(t.contact.intact_bonds(), 0u);
  const double expected = CrowdedRows::kB * law.fracture_energy() * 1e-6;
  EXPECT_NEAR(t.contact.cohesive_energy(), expected, 1e-12 * expected);
}

TEST(SphCohesion, OneToOneRefusedParticleBondsItsNextChoice) {
  // a0 (x = 0.1 µm) and a1 (x = 0.4 µm), 0.7 µm above b0, b1, b2 (x = 0, 1, 2 µm):
  // both are closest to b0, which takes a0 (0.71 µm against 0.81 µm); a1 then
  // bonds to b1 (0.92 µm < d0), its next choice, at the following step.
  const cs::mat::CohesiveLaw law(cs::mat::CohesiveShape::dugdale, 50e6, 0.2e-6);
  ParticleSystem s{1e-6};
  const cs::mat::MaterialModel m(cs::mat::find_material("aluminium-seed"));
  s.add_body("a", m, 300.0);
  for (double x : {0.1e-6, 0.4e-6}) s.add_particle(x, 0.7e-6, 0.0, 0.0);
  s.add_body("b", m, 300.0);
  for (double x : {0.0, 1e-6, 2e-6}) s.add_particle(x, 0.0, 0.0, 0.0);
  ContactInterface contact(0, 1, PenaltyContact(1e10, 1e-6), law, 1e-6, BondMatching::one_to_one);
  NeighborSearch nbr;
  nbr.build(s.particles, 3e-6, 2e-6, 0, 1);
  contact.rebuild(nbr, s);
  contact.compute_forces(s.particles, nbr, kNoSpin, 0.0);
  EXPECT_EQ(contact.intact_bonds(), 1u);  // b0 refused a1
  contact.compute_forces(s.particles, nbr, kNoSpin, 0.0);
  EXPECT_EQ(contact.intact_bonds(), 2u);
  const ContactPairs& c = contact.pairs();
  for (std::size_t q = 0; q < c.size(); ++q)
    if (c.bonded[q]) {
      EXPECT_EQ(c.b[q], c.a[q] == 0 ? 2 : 3) << "a" << c.a[q] << " bonded to " << c.b[q];
    }
}

// A bonded pair turned rigidly about b: the bond's frame turns with the
// pair's spin, so the opening stays normal and the pull keeps its
// magnitude. Without the spin the same rotation is read as a shear opening.
double rotated_pull(bool with_spin, bool& broken) {
  const cs::mat::CohesiveLaw law(cs::mat::CohesiveShape::bilinear, 50e6, 0.2e-6, 1.0);
  ParticleSystem s{1e-6};
  const cs::mat::MaterialModel m(cs::mat::find_material("aluminium-seed"));
  s.add_body("a", m, 300.0);
  s.add_particle(0.0, 0.95e-6, 0.0, 0.0);
  s.add_body("b", m, 300.0);
  s.add_particle(0.0, 0.0, 0.0, 0.0);
  ContactInterface contact(0, 1, PenaltyContact(1e10, 1e-6), law, 1e-6, BondMatching::particle,
                           BondArea::lattice);
  NeighborSearch nbr;
  nbr.build(s.particles, 3e-6, 2e-6, 0, 1);
  contact.rebuild(nbr, s);
  contact.compute_forces(s.particles, nbr, kNoSpin, 0.0);  // pressed: bonded
  const double r = 1.05e-6;                                // opened by 0.05 µm
  s.particles.y[0] = r;
  contact.compute_forces(s.particles, nbr, kNoSpin, 0.0);
  const int steps = 600;
  const double omega = (M_PI / 3.0) / steps;  // 60° in 600 steps of dt = 1
  const std::vector<double> spin(2, with_spin ? omega : 0.0);
  double worst = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const double angle = M_PI / 2.0 + k * omega;
    s.particles.x[0] = r * std::cos(angle);
    s.particles.y[0] = r * std::sin(angle);
    contact.compute_forces(s.particles, nbr, spin, 1.0);
    double fx = 0.0, fy = 0.0;
    contact.gather(0, 0, fx, fy);
    worst = std::max(worst, std::abs(std::hypot(fx, fy) / (law.envelope(0.05e-6) * 1e-6) - 1.0));
  }
  broken = contact.intact_bonds() == 0;
  return worst;
}

}  // namespace

TEST(SphBond, RigidRotationOfABondedPairOpensNothing) {
  bool broken = true;
  EXPECT_LT(rotated_pull(true, broken), 1e-9);  // measured 4e-12
  EXPECT_FALSE(broken);
  // The same turn read in a fixed frame: a slide of r sin 60° ≫ δc breaks it.
  rotated_pull(false, broken);
  EXPECT_TRUE(broken);
}

// A bond slid along the interface at constant height pulls back along it
// with the law's Tt and holds down with its Tn (bilinear, β = 0.8).
TEST(SphBond, ShearOpeningPullsBackAlongTheInterface) {
  const cs::mat::CohesiveLaw law(cs::mat::CohesiveShape::bilinear, 50e6, 0.2e-6, 0.8);
  TwoRows t(law);
  t.move_row_a_to(0.98e-6);
  t.move_row_a_to(1.03e-6);
  for (int i = 0; i < TwoRows::kN; ++i) t.s.particles.x[static_cast<std::size_t>(i)] += 0.05e-6;
  t.contact.compute_forces(t.s.particles, t.nbr, kNoSpin, 0.0);
  // Each pair: d = (0.05, 1.03) µm, δn = |d| − d0, δt = 0.05 µm along the frame t = −x̂.
  const double r = std::hypot(0.05e-6, 1.03e-6);
  cs::mat::CohesiveBond probe;
  law.traction(0.03e-6, 0.0, probe);  // the history: opened to 0.03 µm
  const cs::mat::CohesiveTraction T = law.traction(r - 1e-6, -0.05e-6, probe);
  double fx = 0.0, fy = 0.0;
  t.contact.gather(2, 0, fx, fy);
  // Force on a: −ℓ (Tn e_r + Tt t), e_r = d/r, t = (−1, 0), ℓ = dx = 1 µm.
  EXPECT_NEAR(fx, -1e-6 * (T.normal * 0.05e-6 / r - T.tangential), 1e-9 * std::abs(fx));
  EXPECT_NEAR(fy, -1e-6 * T.normal * 1.03e-6 / r, 1e-9 * std::abs(fy));
  EXPECT_LT(fx, 0.0);  // slid to +x, pulled back towards −x
}

// Crowded particles share the length they span: nine bonds 0.5 µm apart
// measure 9 × 0.5 µm (each end takes its one neighbour's spacing), not the
// lattice count 9 × dx.
TEST(SphBond, TributaryLengthOfCrowdedBondsIsTheirSpacing) {
  const cs::mat::CohesiveLaw law(cs::mat::CohesiveShape::dugdale, 50e6, 0.2e-6);
  for (BondArea area : {BondArea::tributary, BondArea::lattice}) {
    CrowdedRows t(law, BondMatching::particle, area);
    t.move_row_a_to(0.8e-6);
    t.move_row_a_to(0.8e-6);
    ASSERT_EQ(t.contact.intact_bonds(), static_cast<std::size_t>(CrowdedRows::kA));
    const double expected = (area == BondArea::tributary ? 0.5e-6 : 1e-6) * CrowdedRows::kA;
    EXPECT_NEAR(t.contact.bonded_length(), expected, 1e-12 * expected);
    EXPECT_EQ(t.contact.bonded_area(), t.contact.bonded_length());  // plane strain: per unit depth
  }
}


// The rigid wall (rigid_wall.hpp): f_y = k (d0 − r) with r = y − y_wall + d0/2,
// normal to the plane and the same for every lateral position.
TEST(SphRigidWall, NormalPenaltyOfAnImageUnderTheParticle) {
  const cs::mat::MaterialModel m(cs::mat::find_material("aluminium-seed"));
  ParticleSystem s(1e-6);
  s.add_body("block", m, 300.0);
  s.add_particle(0.3e-6, 0.4e-6, 0.0, 0.0);   // 0.1 µm into the wall: r = 0.9 µm
  s.add_particle(7.77e-6, 0.4e-6, 0.0, 0.0);  // the same depth elsewhere
  s.add_particle(0.0, 0.6e-6, 0.0, 0.0);      // clear of it
  RigidWall wall(0, PenaltyContact(1e10, 1e-6), 0.0, false);
  wall.compute_forces(s);
  double f[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < 3; ++i) wall.gather(i, 0, f[i]);
  EXPECT_NEAR(f[0], 1e10 * 0.1e-6, 1e-6);
  EXPECT_DOUBLE_EQ(f[1], f[0]);
  EXPECT_EQ(f[2], 0.0);
  EXPECT_EQ(wall.touching(), 2u);
  EXPECT_NEAR(wall.energy(), 2.0 * 0.5 * 1e10 * 0.1e-6 * 0.1e-6, 1e-18);
}

// A block sliding at 10 m/s as it lands on the rigid wall at 5 m/s: the wall
// pushes along y only, so Σ m v_x stays what it was to round-off (a wall of
// fixed particles met through particle pairs would drag it, the washboard
// that held the Taylor bar's foot back).
TEST(SphRigidWall, IsFrictionless) {
  cs::mat::ModelOptions mo;
  mo.plasticity = false;
  const cs::mat::MaterialModel m(cs::mat::find_material("aluminium-seed"), mo);
  const double dx = 1e-6;
  ParticleSystem s(dx);
  const int block = s.add_body("block", m, 300.0);
  add_rectangle(s, 0.0, 0.0, 8, 4, 10.0, -5.0);  // lowest row at the wall
  const int plate = s.add_body("wall", m, 300.0);
  add_rectangle(s, -20 * dx, -3 * dx, 60, 3, 0.0, 0.0, Constraint::fixed);
  ContactSetup contact;
  contact.body_a = block;
  contact.body_b = plate;
  contact.rigid_wall = true;
  Solver solver(std::move(s), SphOptions{}, contact, DomainBox{-1e-4, 1e-4, -1e-4, 1e-4});
  const double px0 = solver.com_velocity(block)[0];
  bool touched = false;
  while (solver.time() < 5e-9) {
    ASSERT_TRUE(solver.step()) << solver.failure();
    touched = touched || solver.touching_contacts() > 0;
  }
  EXPECT_TRUE(touched);
  EXPECT_GT(solver.com_velocity(block)[1], -5.0);  // the wall has pushed back
  EXPECT_NEAR(solver.com_velocity(block)[0], px0, 1e-12 * std::abs(px0));
}
