// Johnson–Cook flow stress (seed Eq. 10) at hand-computed states of the seed
// aluminium (Table 1: A 148.4 MPa, B 345.5 MPa, n 0.183, C 0.001, m 0.895,
// T0 300 K, Tm 916 K, ε̇0 = 1/s).
#include "cs/mat/johnson_cook.hpp"
#include "cs/mat/material_library.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cs::mat;

namespace {
JohnsonCookFlow seed_flow() {
  const auto& m = find_material("aluminium-seed");
  return JohnsonCookFlow(m.jc, m.T_ref, m.T_melt);
}
constexpr double kRel = 1e-12;
}  // namespace

TEST(JohnsonCook, InitialYieldAtReferenceState) {
  EXPECT_NEAR(seed_flow().yield_stress(0.0, 1.0, 300.0), 148.4e6, 148.4e6 * kRel);
}

TEST(JohnsonCook, HardeningAndRateTerm) {
  // [148.4 + 345.5·0.1^0.183][1 + 0.001 ln 1e6] MPa = 380.2803625 MPa
  EXPECT_NEAR(seed_flow().yield_stress(0.1, 1e6, 300.0), 380.2803625050701e6, 380.28e6 * kRel);
}

TEST(JohnsonCook, ThermalSoftening) {
  // T* = 300/616; [148.4 + 345.5·0.5^0.183][1 + 0.001 ln 1e4][1 − T*^0.895]
  EXPECT_NEAR(seed_flow().yield_stress(0.5, 1e4, 600.0), 216.92769300743824e6, 216.9e6 * kRel);
  // εp = 1, ε̇ = 1e8/s, T = 800 K
  EXPECT_NEAR(seed_flow().yield_stress(1.0, 1e8, 800.0), 85.67753819472818e6, 85.7e6 * kRel);
}

TEST(JohnsonCook, ClampsBelowReferenceRateAndTemperature) {
  // ε̇ < ε̇0 gives a rate factor 1 (not < 1); T < T0 gives no thermal hardening.
  EXPECT_NEAR(seed_flow().yield_stress(0.2, 0.5, 250.0), 405.7573292093758e6, 405.8e6 * kRel);
  EXPECT_DOUBLE_EQ(seed_flow().rate_factor(0.5), 1.0);
  EXPECT_DOUBLE_EQ(seed_flow().thermal_factor(250.0), 1.0);
}

TEST(JohnsonCook, NoStrengthAtOrAboveMelting) {
  EXPECT_DOUBLE_EQ(seed_flow().yield_stress(0.3, 1e6, 916.0), 0.0);
  EXPECT_DOUBLE_EQ(seed_flow().yield_stress(0.3, 1e6, 1200.0), 0.0);
  EXPECT_DOUBLE_EQ(seed_flow().homologous_temperature(1200.0), 1.0);
}

// The pow-free floor that lets the material update skip σY for a trial stress
// well inside the yield surface must lie under σY(εp, 0, T) everywhere, for
// the seed's m < 1 (Bernoulli bound) and for m ≥ 1 (copper, m = 1.09), and
// at room temperature be the slope-scaled A itself.
TEST(JohnsonCook, YieldFloorIsUnderTheYieldStressEverywhere) {
  for (const char* name : {"aluminium-seed", "copper-ofhc"}) {
    const auto& mp = find_material(name);
    const JohnsonCookFlow flow(mp.jc, mp.T_ref, mp.T_melt);
    double tightest = 0.0;  // largest floor/σY seen
    for (double T = mp.T_ref - 50.0; T < mp.T_melt; T += 7.3)
      for (const double eqps : {0.0, 1e-6, 1e-3, 0.05, 0.5, 3.0}) {
        const double sy = flow.yield_stress(eqps, 0.0, T);
        EXPECT_LE(flow.yield_floor(T), sy) << name << " T " << T << " eqps " << eqps;
        if (sy > 0.0) tightest = std::max(tightest, flow.yield_floor(T) / sy);
      }
    EXPECT_NEAR(flow.yield_floor(mp.T_ref), std::min(mp.jc.m, 1.0) * mp.jc.A, 1e-9 * mp.jc.A)
        << name;
    EXPECT_GT(tightest, 0.85) << name;  // a floor of 0 would pass the first check
  }
}
