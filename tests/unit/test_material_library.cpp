// The material library: the seed set equals Table 1, and its derived elastic
// constants are those of DESIGN.md.
#include "cs/mat/material_library.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace cs::mat;

TEST(MaterialLibrary, SeedAluminiumIsTable1) {
  const MaterialParams& m = find_material("aluminium-seed");
  EXPECT_EQ(m.rho0, 2710.0);
  EXPECT_EQ(m.shear_modulus, 27.0e9);
  EXPECT_EQ(m.specific_heat, 904.0);
  EXPECT_EQ(m.T_ref, 300.0);
  EXPECT_EQ(m.T_melt, 916.0);
  EXPECT_EQ(m.jc.A, 148.4e6);
  EXPECT_EQ(m.jc.B, 345.5e6);
  EXPECT_EQ(m.jc.C, 0.001);
  EXPECT_EQ(m.jc.n, 0.183);
  EXPECT_EQ(m.jc.m, 0.895);
  EXPECT_EQ(m.jc.eps_dot0, 1.0);
  EXPECT_EQ(m.damage.d3, -1.142);
  EXPECT_EQ(m.eos.gamma0, 1.97);
  EXPECT_EQ(m.eos.c0, 5386.0);
  EXPECT_EQ(m.eos.S, 1.339);
  EXPECT_EQ(m.taylor_quinney, 0.9);
}

TEST(MaterialLibrary, SeedDerivedConstantsMatchDesign) {
  // DESIGN.md: K = 78.6 GPa, E = 72.7 GPa, ν = 0.346, longitudinal wave 6.50 km/s.
  const MaterialParams& m = find_material("aluminium-seed");
  EXPECT_NEAR(m.bulk_modulus() * 1e-9, 78.6, 0.05);
  EXPECT_NEAR(m.youngs_modulus() * 1e-9, 72.7, 0.05);
  EXPECT_NEAR(m.poisson_ratio(), 0.346, 5e-4);
  EXPECT_NEAR(m.longitudinal_wave_speed() * 1e-3, 6.50, 0.005);
}

TEST(MaterialLibrary, EverySetIsCompleteAndSourced) {
  for (const auto& name : material_names()) {
    const MaterialParams& m = find_material(name);
    EXPECT_FALSE(m.source.empty()) << name;
    EXPECT_GT(m.rho0, 0.0) << name;
    EXPECT_GT(m.shear_modulus, 0.0) << name;
    EXPECT_GT(m.eos.c0, 0.0) << name;
    EXPECT_GT(m.T_melt, m.T_ref) << name;
    EXPECT_GT(m.poisson_ratio(), 0.0) << name;
    EXPECT_LT(m.poisson_ratio(), 0.5) << name;
  }
}

TEST(MaterialLibrary, OfhcCopperIsJohnsonCook1983) {
  const MaterialParams& m = find_material("copper-ofhc");
  EXPECT_EQ(m.jc.A, 90e6);
  EXPECT_EQ(m.jc.B, 292e6);
  EXPECT_EQ(m.jc.n, 0.31);
  EXPECT_EQ(m.jc.C, 0.025);
  EXPECT_EQ(m.jc.m, 1.09);
  EXPECT_EQ(m.T_melt, 1356.0);
}

TEST(MaterialLibrary, UnknownNameListsTheKnownOnes) {
  try {
    find_material("unobtainium");
    FAIL() << "expected an exception";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("aluminium-seed"), std::string::npos);
  }
}
