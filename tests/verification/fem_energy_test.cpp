// Energy conservation in an impact without cohesion, damage degradation or
// erosion: the seed particle at 300 m/s, plane strain, coarse (at 600 m/s and above
// the jet at the contact edge distorts the coarse Lagrangian mesh within
// ~10 ns; see fem_seed_case_test.cpp). The budget
// E = kinetic + internal (elastic, EOS, plastic and viscous heat) + the
// penalty springs' energy + what the substrate's absorbing layer took
// (cs/impact/absorbing_layer.hpp; here D/2 wide on a 4 D substrate, which the
// waves reach within 10 ns) must stay within 0.3 % of the
// initial kinetic energy (the fixed base does no work), and its parts must be
// consistent.
#include "cs/deck/case_deck.hpp"
#include "cs/fem/explicit_solver.hpp"
#include "fem_seed_impact.hpp"
#include "verification_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>

namespace {

using namespace cs;

/// The plane-strain 300 m/s impact over 40 ns: the worst |E(t) − E0| / E0,
/// and the end's plastic work, internal energy and absorbed energy over E0.
struct PlaneBudget {
  double worst = 0.0, plastic = 0.0, internal = 0.0, absorbed = 0.0;
};

PlaneBudget plane_impact_budget(bool vertex_contact) {
  fem::Problem p = cs::test::fem_seed_impact(deck::Geometry::plane_strain, 300.0, 12);
  p.substrate_width = p.substrate_depth = 4.0 * p.particle_diameter;  // coarse and quick
  p.absorbing.width = 0.5 * p.particle_diameter;                       // within the small block
  p.options.erosion = false;  // the pure Lagrangian budget (erosion would add a sink)
  p.options.vertex_contact = vertex_contact;
  fem::ExplicitSolver s(p);
  const double E0 = s.energies().total();
  const double KE0 = 0.5 * s.body_mass(0) * 300.0 * 300.0;
  EXPECT_NEAR(E0 / KE0, 1.0, 1e-12);
  PlaneBudget b;
  while (s.time() < 40.0e-9) {
    if (!s.step()) {
      ADD_FAILURE() << s.failure();
      break;
    }
    if (s.n_steps() % 20 == 0) b.worst = std::max(b.worst, std::abs(s.energies().total() - E0) / E0);
  }
  const fem::Energies E = s.energies();
  std::printf("vertex_contact %d: KE %.3g, internal %.3g (plastic %.3g, viscous %.3g), contact %.3g, "
              "absorbed %.3g; worst |dE|/E0 = %.3g %% over %lld steps\n",
              vertex_contact, E.kinetic / E0, E.internal / E0, E.plastic / E0, E.viscous / E0,
              E.contact / E0, E.absorbed / E0, 100.0 * b.worst, s.n_steps());
  EXPECT_DOUBLE_EQ(s.external_work(), 0.0);
  b.plastic = E.plastic / E0;
  b.internal = E.internal / E0;
  b.absorbed = E.absorbed / E0;
  return b;
}

// What is left of the budget's error is the penalty's area term: with
// [fem.experimental] conservative_penalty as well it falls to −0.034 % of E0 at Courant 0.6
// and −0.005 % at 0.15 (the scheme's O(Δt²); the full seed deck's substrate).
// Without [fem.experimental] vertex_contact the error is 0.9 % and does not fall
// with Δt: nodes in the wedges behind the crater floor's concave vertices
// sink unopposed and their springs come back deeper (contact_search.cpp).
TEST(FemEnergy, PlaneImpactConservesEnergyWithinAThirdOfAPercent) {
  const PlaneBudget b = plane_impact_budget(true);
  const PlaneBudget without_vertices = plane_impact_budget(false);
  cs::test::expect_bounded("fem_energy_300", "max |E(t) - E0| / E0, no erosion", b.worst, 3e-3,
                           "energy conservation: exact zero");
  EXPECT_GT(without_vertices.worst, 5e-3);  // the wedges' gain
  EXPECT_GT(b.plastic, 0.3);  // a good part of the kinetic energy goes into plastic work
  EXPECT_LT(b.plastic, b.internal);
  EXPECT_GT(b.absorbed, 1e-3);  // the layer did work (0 would be no layer)
}

// With heat conduction and erosion (700 m/s): conduction does no work, so the
// budget, with the eroded elements' energy as a sink, closes as without it
// (0.23 % against 0.27 % adiabatic; 0.6 % allows 2.6 ×), and the hottest
// point is cooler (468 K against 598 K).
TEST(FemEnergy, ImpactWithHeatConductionAndErosionClosesItsBudget) {
  deck::Case c = deck::load_case(CS_SOURCE_DIR "/benchmarks/cases/al_on_al_seed.toml");
  double worst[2] = {0.0, 0.0}, max_T[2] = {0.0, 0.0};
  for (int conducting : {0, 1}) {
    c.simulation.heat_conduction = conducting == 1;
    io::RunRequest req;
    req.velocity = 700.0;
    req.resolution = 12;
    req.cohesion = false;
    fem::Problem p = fem::make_problem(c, req);
    p.substrate_width = p.substrate_depth = 4.0 * p.particle_diameter;
    p.absorbing.width = 0.5 * p.particle_diameter;
    p.threads = 1;
    fem::ExplicitSolver s(p);
    const double E0 = s.energies().total();
    while (s.time() < 40.0e-9) {
      ASSERT_TRUE(s.step()) << s.failure();
      if (s.n_steps() % 20 == 0)
        worst[conducting] = std::max(worst[conducting], std::abs(s.energies().total() - E0) / E0);
    }
    for (double T : s.material_points().temperature) max_T[conducting] = std::max(max_T[conducting], T);
    std::printf("700 m/s, conduction %s: worst |dE|/E0 = %.3g %%, max T %.0f K, %zu eroded\n",
                conducting ? "on" : "off", 100.0 * worst[conducting], max_T[conducting],
                s.n_eroded());
  }
  cs::test::expect_bounded("fem_energy_700_conduction", "max |E(t) - E0| / E0, with erosion",
                           worst[1], 0.006, "energy conservation: exact zero");
  EXPECT_LT(max_T[1], max_T[0] - 10.0);
}

// The penalty spring's energy is ½ ε g² A with the node's tributary area A
// (contact.cpp). Its force with A held fixed is not the whole gradient: in RZ
// A grows with the node's radius and its segments' stretch as the particle
// spreads, and the springs give back more than they took. The contact
// forces' own work (trapezoid rule over each step) then does not balance the
// springs' energy. With [fem.experimental] conservative_penalty the force is the exact
// gradient, and once the springs are unloaded the contact forces have done no
// net work, to O(Δt²). That needs [fem.experimental] vertex_contact too: without it a node
// in the wedge behind a concave vertex (here the particle's axis node below
// the crater's floor) feels no force, sinks, and its spring comes back deeper
// (contact_search.cpp). Seed particle, RZ, r = 12, 500 m/s, no erosion (the
// pure Lagrangian budget), 40 ns (the particle is off by 35 ns).
/// The seed particle in RZ at r = 12 and 500 m/s, no cohesion, no erosion.
fem::Problem rz_impact_without_erosion(bool conservative_penalty, bool vertex_contact, double cfl) {
  fem::Problem p = cs::test::fem_seed_impact(deck::Geometry::axisymmetric, 500.0, 12);
  p.options.erosion = false;
  p.options.conservative_penalty = conservative_penalty;
  p.options.vertex_contact = vertex_contact;
  p.options.cfl = cfl;
  return p;
}

/// (W_contact + E_springs) / E0 once the particle is off, and the budget's
/// error and the re-weighting (energies.cpp), both over E0.
struct ContactClosure {
  double closure = 0.0, error = 0.0, reweighting = 0.0;
};

ContactClosure run_closure(bool conservative_penalty, bool vertex_contact, double cfl) {
  fem::ExplicitSolver s(rz_impact_without_erosion(conservative_penalty, vertex_contact, cfl));
  const double E0 = s.energies().total();
  EXPECT_TRUE(s.advance_to(40.0e-9)) << s.failure();
  const fem::Energies E = s.energies();
  const ContactClosure c{(s.contact_work() + E.contact) / E0, (E.total() - E0) / E0,
                         s.reweighted_internal_energy() / E0};
  std::printf("conservative_penalty %d, vertex_contact %d, Courant %.2f: contact forces' work %.4g %% "
              "of E0, springs %.3g %%, closure %.3g %%; budget %.4g %%, re-weighting %.4g %%\n",
              conservative_penalty, vertex_contact, cfl, 100.0 * s.contact_work() / E0,
              100.0 * E.contact / E0, 100.0 * c.closure, 100.0 * c.error, 100.0 * c.reweighting);
  return c;
}

// Courant 0.15 (a quarter of the default): the closure is then −1.6e-5 of E0,
// against −5.3e-5 and −4.3e-4 at 0.3 and 0.6 (second order and better), while
// the wedge's +2.0e-4 and the area term's +2.5e-3 do not shrink with Δt.
TEST(FemEnergy, ConservativePenaltyDoesNoNetWorkOverTheContact) {
  const double exact = run_closure(true, true, 0.15).closure;
  const double without_vertices = run_closure(true, false, 0.15).closure;
  const double without_area_term = run_closure(false, true, 0.6).closure;
  cs::test::expect_bounded("fem_conservative_penalty", "|W_contact + E_springs| / E0 after the contact, RZ r = 12",
                           std::abs(exact), 6e-5, "a conservative force's work: exact zero");
  EXPECT_GT(without_vertices, 1e-4);   // the springs found again deeper in the wedge
  EXPECT_GT(without_area_term, 1e-3);  // the springs gave back more than they took
}

// The Gauss points' masses are ρ̄ dV_q with the element's mean density (B-bar),
// so they shift between the points as the element deforms, and Σ m_q e_int
// moves with no work done (energies.cpp). In the RZ impact above with the
// conservative penalty that shift is the rest of the budget's error: the
// budget less it closes (to 3.9e-5 of E0, the contact's closure and the
// scheme's O(Δt²), with the shift at −6.6e-3).
TEST(FemEnergy, ReweightedPointMassesCloseTheRzBudget) {
  const ContactClosure c = run_closure(true, true, 0.15);
  std::printf("RZ, r = 12, 500 m/s: budget error %.4g %%, re-weighting %.4g %%, budget less it %.4g %%\n",
              100.0 * c.error, 100.0 * c.reweighting, 100.0 * (c.error - c.reweighting));
  cs::test::expect_bounded("fem_energy_rz_reweighted", "|E - E0 - re-weighting| / E0, RZ r = 12, no erosion",
                           std::abs(c.error - c.reweighting), 1.5e-4, "energy conservation: exact zero");
  EXPECT_LT(c.reweighting, -3e-3);  // the shift is most of the budget's error, not a rounding
}

}  // namespace
