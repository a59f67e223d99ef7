// The energy budget's blow-up guard (cs/impact/energy_ledger.hpp): a budget
// error beyond 20 % of E0 stops a run with a diagnosis naming the term that
// jumped; below it nothing is said.
#include "cs/impact/energy_ledger.hpp"

#include <gtest/gtest.h>

namespace {

using cs::impact::EnergyLedger;

EnergyLedger ledger(double kinetic, double internal) {
  EnergyLedger e;
  e.kinetic = kinetic;
  e.internal = internal;
  e.in_model = kinetic + internal;
  return e;
}

TEST(EnergyGuard, SilentWhileTheBudgetHolds) {
  // 10 % off (as an FEM run at 900 m/s, r = 20 was): a scheme's error, not a blow-up.
  EXPECT_EQ(cs::impact::energy_blow_up(ledger(0.5, 0.6), ledger(0.6, 0.4), 1.0), "");
}

TEST(EnergyGuard, NamesTheTermThatJumped) {
  // E0 = 1; internal energy jumps from 0.4 to 1.0: 40 % of E0 appear.
  const std::string d = cs::impact::energy_blow_up(ledger(0.4, 1.0), ledger(0.45, 0.4), 1.0);
  EXPECT_NE(d.find("numerical blow-up"), std::string::npos) << d;
  EXPECT_NE(d.find("off by 40 % of E0"), std::string::npos) << d;
  EXPECT_NE(d.find("internal energy changed by +60.0 % of E0"), std::string::npos) << d;
}

}  // namespace
