// Mixed-mode cohesive law (cs/mat/cohesive_law.hpp): the three shapes'
// traction–opening curves against their closed forms, work of separation =
// Gc in mode I, mode II and mixed (Camacho & Ortiz 1996: the traction derives
// from a potential of δ_eff), irreversibility, and the seed's Dugdale rule.
#include "cs/mat/cohesive_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace cs::mat;

namespace {
constexpr double kSigma = 6.1e6;   // the seed's σc [Pa]
constexpr double kDeltaC = 0.2e-6; // the seed's δc [m]
const double kE = std::exp(1.0);

struct Opening {
  double n, t;
};

// Work ∫ T·dδ along straight segments between openings, midpoint rule with
// `substeps` per segment; the bond's state is committed at each sub-step end.
double work_along(const CohesiveLaw& law, CohesiveBond& bond, const std::vector<Opening>& path,
                  int substeps) {
  double w = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Opening a = path[k - 1], b = path[k];
    for (int i = 0; i < substeps; ++i) {
      const double s0 = double(i) / substeps, s1 = double(i + 1) / substeps, sm = 0.5 * (s0 + s1);
      CohesiveBond probe = bond;
      const CohesiveTraction t = law.traction(a.n + (b.n - a.n) * sm, a.t + (b.t - a.t) * sm, probe);
      w += t.normal * (b.n - a.n) * (s1 - s0) + t.tangential * (b.t - a.t) * (s1 - s0);
      law.traction(a.n + (b.n - a.n) * s1, a.t + (b.t - a.t) * s1, bond);
    }
  }
  return w;
}

const CohesiveShape kShapes[] = {CohesiveShape::dugdale, CohesiveShape::bilinear,
                                 CohesiveShape::exponential};
}  // namespace

TEST(CohesiveLaw, EnvelopesAreTheClosedForms) {
  const CohesiveLaw dugdale(CohesiveShape::dugdale, kSigma, kDeltaC);
  const CohesiveLaw bilinear(CohesiveShape::bilinear, kSigma, kDeltaC);
  const CohesiveLaw expo(CohesiveShape::exponential, kSigma, kDeltaC);
  for (double s : {0.1, 0.5, 0.9}) {
    CohesiveBond b1, b2, b3;
    EXPECT_DOUBLE_EQ(dugdale.traction(s * kDeltaC, 0.0, b1).normal, kSigma);
    EXPECT_NEAR(bilinear.traction(s * kDeltaC, 0.0, b2).normal, kSigma * (1.0 - s), 1e-9 * kSigma);
    EXPECT_NEAR(expo.traction(s * kDeltaC, 0.0, b3).normal, kE * kSigma * s * std::exp(-s),
                1e-9 * kSigma);
  }
  // Xu & Needleman: the peak σc is at δc.
  CohesiveBond b;
  EXPECT_NEAR(expo.traction(kDeltaC, 0.0, b).normal, kSigma, 1e-12 * kSigma);
  EXPECT_NEAR(expo.envelope(0.999 * kDeltaC), expo.envelope(1.001 * kDeltaC), 1e-6 * kSigma);
  EXPECT_GT(expo.envelope(kDeltaC), expo.envelope(0.99 * kDeltaC));
  EXPECT_GT(expo.envelope(kDeltaC), expo.envelope(1.01 * kDeltaC));
  // Fracture energies: σc δc, σc δc / 2, e σc δc.
  EXPECT_DOUBLE_EQ(dugdale.fracture_energy(), kSigma * kDeltaC);
  EXPECT_DOUBLE_EQ(bilinear.fracture_energy(), 0.5 * kSigma * kDeltaC);
  EXPECT_DOUBLE_EQ(expo.fracture_energy(), kE * kSigma * kDeltaC);
  EXPECT_NEAR(expo.separation_work(), expo.fracture_energy() * (1.0 - 11.0 * std::exp(-10.0)),
              1e-12 * expo.fracture_energy());
}

TEST(CohesiveLaw, FractureEnergyGivesTheCriticalOpeningOfEachShape) {
  const double gc = 1.22;  // J/m², the seed's σc δc
  EXPECT_NEAR(CohesiveLaw::from_fracture_energy(CohesiveShape::dugdale, kSigma, gc).critical_opening(),
              gc / kSigma, 1e-15);
  EXPECT_NEAR(CohesiveLaw::from_fracture_energy(CohesiveShape::bilinear, kSigma, gc).critical_opening(),
              2.0 * gc / kSigma, 1e-15);
  EXPECT_NEAR(
      CohesiveLaw::from_fracture_energy(CohesiveShape::exponential, kSigma, gc).critical_opening(),
      gc / (kE * kSigma), 1e-15);
  for (CohesiveShape s : kShapes)
    EXPECT_NEAR(CohesiveLaw::from_fracture_energy(s, kSigma, gc).fracture_energy(), gc, 1e-12 * gc)
        << to_string(s);
}

// Work of separation along straight opening paths at angle θ from the
// normal, δt/δn = tan θ (θ = 90°: pure mode II): Gc whatever the mixture,
// because T·dδ = t dδ_eff. Midpoint rule, 20 000 steps: error below 1e-4 of Gc
// (measured 2e-6 worst, the exponential); the exponential's reference is its
// separation work, Gc less the 5.0e-4 left beyond its cutoff.
TEST(CohesiveLaw, WorkOfSeparationIsGcInModeOneModeTwoAndMixed) {
  const double beta = 0.7;
  for (CohesiveShape shape : kShapes) {
    const CohesiveLaw law(shape, kSigma, kDeltaC, beta);
    for (double theta_deg : {0.0, 30.0, 45.0, 60.0, 90.0}) {
      const double th = theta_deg * M_PI / 180.0;
      // Far enough to break: δ_eff = len hypot(cos θ, β sin θ) reaches 1.05 δ_break.
      const double len = 1.05 * law.breaking_opening() / std::hypot(std::cos(th), beta * std::sin(th));
      CohesiveBond bond;
      const double w = work_along(law, bond, {{0, 0}, {len * std::cos(th), len * std::sin(th)}}, 20000);
      EXPECT_TRUE(bond.broken) << to_string(shape) << " " << theta_deg;
      EXPECT_NEAR(w, law.separation_work(), 1e-4 * law.fracture_energy())
          << to_string(shape) << " at " << theta_deg << " deg";
      EXPECT_DOUBLE_EQ(law.energy(0.0, 0.0, bond), law.separation_work());
    }
  }
}

TEST(CohesiveLaw, ShearStrengthIsBetaTimesTheNormalOne) {
  const double beta = 0.5;
  const CohesiveLaw law(CohesiveShape::exponential, kSigma, kDeltaC, beta);
  CohesiveBond bond;
  const CohesiveTraction t = law.traction(0.0, kDeltaC / beta, bond);  // δ_eff = δc: the peak
  EXPECT_NEAR(t.tangential, beta * kSigma, 1e-12 * kSigma);
  EXPECT_EQ(t.normal, 0.0);
  CohesiveBond back;
  EXPECT_NEAR(law.traction(0.0, -kDeltaC / beta, back).tangential, -beta * kSigma, 1e-12 * kSigma);
}

// Bilinear and exponential bonds unload on the line to the origin and reload
// on it: no energy is made or lost on an unload–reload loop, so a cyclic
// path still breaks at the separation work, and energy() is the work done
// at every point of the path.
TEST(CohesiveLaw, DamageNeverHealsAndUnloadsToTheOrigin) {
  for (CohesiveShape shape : {CohesiveShape::bilinear, CohesiveShape::exponential}) {
    const CohesiveLaw law(shape, kSigma, kDeltaC, 1.0);
    const double d1 = 0.5 * kDeltaC;
    CohesiveBond bond;
    law.traction(d1, 0.0, bond);
    const double t1 = law.envelope(d1);
    // Unloaded to 0.2 δc: the damaged line, t1 × 0.2/0.5; δmax stays.
    EXPECT_NEAR(law.traction(0.2 * kDeltaC, 0.0, bond).normal, t1 * 0.4, 1e-9 * kSigma);
    EXPECT_DOUBLE_EQ(bond.max_opening, d1);
    // Fully closed and reopened in shear to the same δ_eff: the same line.
    EXPECT_EQ(law.traction(-0.1 * kDeltaC, 0.0, bond).normal, 0.0);
    EXPECT_NEAR(std::hypot(law.traction(0.0, 0.2 * kDeltaC, bond).tangential, 0.0), t1 * 0.4,
                1e-9 * kSigma);
    EXPECT_FALSE(bond.broken);

    CohesiveBond cyc;
    double w = 0.0;
    const std::vector<Opening> path = {{0, 0},
                                       {0.6 * kDeltaC, 0},
                                       {0.1 * kDeltaC, 0.1 * kDeltaC},
                                       {0.3 * kDeltaC, 0.7 * kDeltaC},
                                       {0, 0}};
    for (std::size_t k = 1; k < path.size(); ++k) {
      w += work_along(law, cyc, {path[k - 1], path[k]}, 4000);
      EXPECT_NEAR(law.energy(path[k].n, path[k].t, cyc), w, 1e-4 * law.fracture_energy())
          << to_string(shape) << " leg " << k;
    }
    w += work_along(law, cyc, {{0, 0}, {1.05 * law.breaking_opening(), 0}}, 8000);
    EXPECT_TRUE(cyc.broken);
    EXPECT_NEAR(w, law.separation_work(), 1e-4 * law.fracture_energy()) << to_string(shape);
  }
}

// The seed's rule, unchanged: σc on loading and unloading while
// 0 < δ < δc, the work σc × the opening, broken for good at δc.
TEST(CohesiveLaw, DugdaleKeepsTheSeedRule) {
  const CohesiveLaw law(CohesiveShape::dugdale, 10e6, kDeltaC);
  CohesiveBond bond;
  const double w = work_along(law, bond,
                              {{0, 0}, {0.15e-6, 0}, {0.05e-6, 0}, {0.19e-6, 0}, {0.1e-6, 0}, {0.25e-6, 0}},
                              4000);
  EXPECT_NEAR(w, 10e6 * kDeltaC, 2e-3 * 10e6 * kDeltaC);
  EXPECT_TRUE(bond.broken);
  CohesiveBond b;
  EXPECT_EQ(law.traction(0.1e-6, 0.0, b).normal, 10e6);
  EXPECT_EQ(law.traction(0.05e-6, 0.0, b).normal, 10e6);  // unloading: still σc
  EXPECT_EQ(law.energy(0.05e-6, 0.0, b), 10e6 * 0.05e-6);
  // Shear-free: a tangential opening neither pulls nor breaks.
  EXPECT_EQ(law.traction(0.05e-6, 5 * kDeltaC, b).tangential, 0.0);
  EXPECT_FALSE(b.broken);
}

TEST(CohesiveLaw, BrokenBondsStayBrokenAndCompressionIsNotOpening) {
  for (CohesiveShape shape : kShapes) {
    const CohesiveLaw law(shape, 5e6, kDeltaC, 1.0);
    CohesiveBond bond;
    for (double d : {0.0, -1e-8, -5e-8, 0.0}) {
      const CohesiveTraction t = law.traction(d, 0.0, bond);
      EXPECT_EQ(t.normal, 0.0);
      EXPECT_EQ(t.tangential, 0.0);
    }
    EXPECT_FALSE(bond.broken);
    // Compressed and sheared: only a tangential traction.
    const CohesiveTraction s = law.traction(-1e-7, 0.3 * kDeltaC, bond);
    EXPECT_EQ(s.normal, 0.0);
    EXPECT_GT(s.tangential, 0.0);
    law.traction(1.01 * law.breaking_opening(), 0.0, bond);
    EXPECT_TRUE(bond.broken);
    for (double d : {0.1e-6, 0.0, 0.05e-6, -0.1e-6}) {
      EXPECT_EQ(law.traction(d, 0.01e-6, bond).normal, 0.0);
      EXPECT_EQ(law.traction(d, 0.01e-6, bond).tangential, 0.0);
    }
    EXPECT_TRUE(bond.broken);
  }
}

TEST(CohesiveLaw, ShapeNamesAndImpossibleParameters) {
  for (CohesiveShape s : kShapes) EXPECT_EQ(cohesive_shape_from(to_string(s)), s);
  EXPECT_FALSE(cohesive_shape_from("Dugdale").has_value());
  EXPECT_THROW(CohesiveLaw(CohesiveShape::dugdale, 5e6, 0.0), std::invalid_argument);
  EXPECT_THROW(CohesiveLaw(CohesiveShape::bilinear, 5e6, -1e-7), std::invalid_argument);
  EXPECT_THROW(CohesiveLaw(CohesiveShape::dugdale, -1.0, 1e-7), std::invalid_argument);
  EXPECT_THROW(CohesiveLaw(CohesiveShape::dugdale, 5e6, 1e-7, -0.1), std::invalid_argument);
  EXPECT_THROW(CohesiveLaw::from_fracture_energy(CohesiveShape::dugdale, 0.0, 1.0),
               std::invalid_argument);
}
