// The contact audit (benchmarks/audit/contact_audit.hpp), the solver's contact
// observer, books each penalty pair's
// non-conservation by what the pair did. Two properties make it an account
// and not an estimate: it changes nothing of the run (a diagnostic), and
// its classes sum to the contact's non-conservation, the contact forces'
// work plus the springs' energy, whenever nothing but the pairs' pushes acts
// (no conservative_penalty area term, no cohesion). Seed particle, RZ,
// r = 12, 700 m/s with erosion to 30 ns: springs appear, vanish, switch
// faces and vertices, and an erosion rebuilds the surfaces.
#include "cs/deck/case_deck.hpp"
#include "contact_audit.hpp"
#include "cs/fem/explicit_solver.hpp"
#include "fem_seed_impact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace cs;

fem::Problem rz_impact_700() { return cs::test::fem_seed_impact(deck::Geometry::axisymmetric, 700.0, 12); }

TEST(FemContactAudit, ItsClassesSumToTheContactsNonConservationAndChangeNothing) {
  fem::ExplicitSolver plain(rz_impact_700()), audited(rz_impact_700());
  fem::ContactAuditor audit(10.0e-9);
  audited.set_contact_observer(&audit);
  const double E0 = audited.energies().total();
  ASSERT_TRUE(plain.advance_to(30.0e-9)) << plain.failure();
  ASSERT_TRUE(audited.advance_to(30.0e-9)) << audited.failure();
  // The same run, bit for bit.
  EXPECT_EQ(plain.n_steps(), audited.n_steps());
  EXPECT_EQ(plain.energies().total(), audited.energies().total());
  EXPECT_EQ(plain.contact_work(), audited.contact_work());
  for (std::size_t n = 0; n < plain.n_nodes(); n += 7) EXPECT_EQ(plain.node_position(n), audited.node_position(n));

  const fem::ContactAudit a = audit.report(5);
  double sum = 0.0, binned = 0.0;
  for (double w : a.non_conservation) sum += w;
  for (const auto& bin : a.by_time)
    for (double w : bin) binned += w;
  const double N = audited.contact_work() + audited.energies().contact;
  std::printf("N %.4g %% of E0, the classes' sum %.4g %%, after erosions %.4g %% (%lld pair-steps)\n",
              100.0 * N / E0, 100.0 * sum / E0,
              100.0 * a.non_conservation[static_cast<int>(fem::PairChange::after_erosion)] / E0,
              a.pair_steps[static_cast<int>(fem::PairChange::after_erosion)]);
  EXPECT_GT(std::abs(N), 1e-4 * E0);        // something to account for
  EXPECT_NEAR(sum, N, 1e-9 * E0);           // to rounding: the same trapezoid rule
  EXPECT_NEAR(binned, sum, 1e-9 * E0);
  EXPECT_GT(audited.n_eroded(), 0u);
  EXPECT_GT(a.pair_steps[static_cast<int>(fem::PairChange::after_erosion)], 0);
  EXPECT_GT(a.pair_steps[static_cast<int>(fem::PairChange::steady_vertex)], 0);
  ASSERT_EQ(a.nodes.size(), 5u);
  EXPECT_GE(std::abs(a.nodes[0].total), std::abs(a.nodes[4].total));
}

}  // namespace
