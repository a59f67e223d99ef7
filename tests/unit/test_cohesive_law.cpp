// Dugdale–Barenblatt cohesive law: work of separation σc δc, irreversibility.
#include "cs/mat/cohesive_law.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace cs::mat;

namespace {
// Work ∫ t dδ along a path of openings, midpoint rule per segment.
double work_along(const DugdaleBarenblatt& law, CohesiveBond& bond, const std::vector<double>& path,
                  int substeps) {
  double w = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double a = path[k - 1], b = path[k];
    for (int i = 0; i < substeps; ++i) {
      const double d0 = a + (b - a) * i / substeps, d1 = a + (b - a) * (i + 1) / substeps;
      CohesiveBond probe = bond;  // traction over the segment, then commit its end state
      const double t = law.traction(0.5 * (d0 + d1), probe);
      w += t * (d1 - d0);
      law.traction(d1, bond);
    }
  }
  return w;
}
}  // namespace

TEST(DugdaleBarenblatt, MonotonicSeparationDissipatesTractionTimesDeltaC) {
  const DugdaleBarenblatt law(6.1e6, 0.2e-6);  // seed δc, 6.1 MPa
  CohesiveBond bond;
  const double w = work_along(law, bond, {0.0, 0.3e-6}, 3000);
  EXPECT_NEAR(w, 6.1e6 * 0.2e-6, 1e-3 * 6.1e6 * 0.2e-6);  // one substep of slack
  EXPECT_DOUBLE_EQ(law.fracture_energy(), 6.1e6 * 0.2e-6);
  EXPECT_TRUE(bond.broken);
}

TEST(DugdaleBarenblatt, CyclicOpeningStillDissipatesTractionTimesDeltaC) {
  const DugdaleBarenblatt law(10e6, 0.2e-6);
  CohesiveBond bond;
  const double w = work_along(law, bond, {0.0, 0.15e-6, 0.05e-6, 0.19e-6, 0.1e-6, 0.25e-6}, 4000);
  EXPECT_NEAR(w, 10e6 * 0.2e-6, 2e-3 * 10e6 * 0.2e-6);
  EXPECT_TRUE(bond.broken);
  EXPECT_NEAR(bond.max_opening, 0.2e-6, 1e-10);
}

TEST(DugdaleBarenblatt, BrokenBondsStayBroken) {
  const DugdaleBarenblatt law(5e6, 0.2e-6);
  CohesiveBond bond;
  EXPECT_DOUBLE_EQ(law.traction(0.1e-6, bond), 5e6);
  EXPECT_DOUBLE_EQ(law.traction(0.2e-6, bond), 0.0);
  EXPECT_TRUE(bond.broken);
  for (double d : {0.1e-6, 0.0, 0.05e-6, -0.1e-6}) EXPECT_DOUBLE_EQ(law.traction(d, bond), 0.0);
  EXPECT_TRUE(bond.broken);
}

TEST(DugdaleBarenblatt, CompressionLeavesBondIntactWithoutTraction) {
  const DugdaleBarenblatt law(5e6, 0.2e-6);
  CohesiveBond bond;
  for (double d : {0.0, -1e-8, -5e-8, 0.0}) EXPECT_DOUBLE_EQ(law.traction(d, bond), 0.0);
  EXPECT_FALSE(bond.broken);
  EXPECT_DOUBLE_EQ(law.traction(0.19e-6, bond), 5e6);
}

TEST(DugdaleBarenblatt, RejectsImpossibleParameters) {
  EXPECT_THROW(DugdaleBarenblatt(5e6, 0.0), std::invalid_argument);
  EXPECT_THROW(DugdaleBarenblatt(5e6, -1e-7), std::invalid_argument);
  EXPECT_THROW(DugdaleBarenblatt(-1.0, 1e-7), std::invalid_argument);
}
