// Johnson–Cook damage (seed Eqs. 11–12): the failure strain formula, and D
// reaching 1 at εp = εf in a proportional path.
#include "cs/mat/johnson_cook_damage.hpp"
#include "cs/mat/material_library.hpp"
#include "cs/mat/material_model.hpp"

#include <gtest/gtest.h>

using namespace cs::mat;

TEST(JohnsonCookDamage, FailureStrainFormula) {
  // Seed Table 1: d1..d5 = 0.071, 1.248, −1.142, 0.147, 1.0 (values by hand).
  const auto& d = find_material("aluminium-seed").damage;
  EXPECT_NEAR(jc_failure_strain(d, 1.0 / 3.0, 1.0, 0.0), 0.9238902556199805, 1e-14);
  EXPECT_NEAR(jc_failure_strain(d, 0.0, 1e5, 0.25), 4.439094571474341, 1e-13);
  EXPECT_NEAR(jc_failure_strain(d, -0.5, 1e3, 0.5), 6.892820552661174, 1e-13);
  EXPECT_NEAR(jc_failure_strain(d, 2.0 / 3.0, 1e7, 0.1), 2.423435892716988, 1e-13);
  // Below the reference rate the rate term is 1.
  EXPECT_DOUBLE_EQ(jc_failure_strain(d, 0.0, 0.1, 0.0), 0.071 + 1.248);
}

TEST(JohnsonCookDamage, TriaxialityIsMeanStressOverVonMises) {
  EXPECT_DOUBLE_EQ(stress_triaxiality(-100e6, 300e6), 1.0 / 3.0);  // uniaxial tension
  EXPECT_DOUBLE_EQ(stress_triaxiality(50e6, 0.0), 0.0);
}

TEST(JohnsonCookDamage, DamageReachesOneAtFailureStrain) {
  // Isochoric pure shear with Γ = 0, β = 0 and d4 = 0 keeps σ* = 0, T* = 0
  // and the rate term 1: εf = d1 + d2 = 1.319 all along the path.
  MaterialParams m = find_material("aluminium-seed");
  m.eos.gamma0 = 0.0;
  m.taylor_quinney = 0.0;
  m.damage.d4 = 0.0;
  const MaterialModel model(m);
  PointState st = model.initial_state(300.0);
  PointIncrement inc;
  inc.dD(0, 0) = 1e-3;
  inc.dD(1, 1) = -1e-3;
  inc.dt = 1e-9;
  inc.rho = m.rho0;
  const double eps_f = 0.071 + 1.248;
  double eqps_before = 0.0;
  int steps = 0;
  while (!st.failed && steps < 100000) {
    eqps_before = st.eqps;
    model.update(inc, st);
    ++steps;
    if (!st.failed) {
      EXPECT_NEAR(st.damage, st.eqps / eps_f, 1e-9);
    }
  }
  ASSERT_TRUE(st.failed);
  EXPECT_DOUBLE_EQ(st.damage, 1.0);
  EXPECT_LE(eqps_before, eps_f + 1e-12);
  EXPECT_GE(st.eqps, eps_f - 1e-12);
}

TEST(JohnsonCookDamage, DegradationRemovesShearAndTensionOfFailedPoints) {
  ModelOptions opt;
  opt.damage_mode = DamageMode::degrade;
  const MaterialModel model(find_material("aluminium-seed"), opt);
  PointState st = model.initial_state(300.0);
  st.damage = 1.0;
  st.failed = true;
  PointIncrement inc;
  inc.dD(0, 1) = inc.dD(1, 0) = 1e-3;
  inc.dt = 1e-9;
  inc.rho = 0.99 * 2710.0;  // expanded: EOS tension
  const PointResponse r = model.update(inc, st);
  EXPECT_EQ(r.sigma(0, 1), 0.0);
  EXPECT_GE(-r.sigma.trace() / 3.0, 0.0);
}
