// Conservation in an impact without cohesion and damage: linear momentum of
// an isolated two-body impact (no fixed particles) to round-off, and the total
// energy budget (kinetic + internal + contact) within 1 % of the initial
// kinetic energy over the impact.
#include "cs/sph/impact_setup.hpp"
#include "cs/sph/solver.hpp"

#include "verification_record.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace {

cs::deck::Case seed_case(bool fix_base) {
  auto c = cs::deck::load_case(std::filesystem::path(CS_SOURCE_DIR) /
                               "benchmarks/cases/al_on_al_seed.toml");
  c.substrate.fix_base = fix_base;
  c.substrate.width = 4.0 * c.particle.diameter;
  c.substrate.depth = 2.0 * c.particle.diameter;
  return c;
}

struct Conservation {
  double max_momentum_drift = 0.0;  ///< |P(t) − P(0)| / |P(0)|
  double max_energy_error = 0.0;    ///< |E(t) − E(0)| / E(0)
  double final_plastic_fraction = 0.0;
  double final_absorbed_fraction = 0.0;
  double final_cohesive_fraction = 0.0;
  double final_max_temperature = 0.0;  ///< [K]
  long long steps = 0;
};

Conservation run_impact(const cs::deck::Case& c, const cs::sph::SphOptions& o, double velocity,
                        int resolution, double end_time, bool cohesion = false) {
  auto setup = cs::sph::build_impact(c, o, velocity, resolution, cohesion);
  cs::sph::Solver s(std::move(setup.system), o, setup.contact, setup.domain);
  if (o.absorbing.enabled()) s.set_absorbing_layer(setup.damping_rate);
  const auto p0 = s.momentum();
  const double p0_norm = std::hypot(p0[0], p0[1]);
  const double e0 = s.energy().total();
  Conservation r;
  while (s.time() < end_time) {
    if (!s.step()) {
      ADD_FAILURE() << s.failure();
      break;
    }
    const auto p = s.momentum();
    r.max_momentum_drift =
        std::max(r.max_momentum_drift, std::hypot(p[0] - p0[0], p[1] - p0[1]) / p0_norm);
    const auto e = s.energy();  // the absorbing layer's work is external
    r.max_energy_error = std::max(r.max_energy_error, std::abs(e.total() + e.absorbed - e0) / e0);
  }
  r.final_plastic_fraction = s.energy().plastic / e0;
  r.final_absorbed_fraction = s.energy().absorbed / e0;
  r.final_cohesive_fraction = s.energy().cohesive / e0;
  for (const auto& st : s.system().particles.state)
    r.final_max_temperature = std::max(r.final_max_temperature, st.T);
  r.steps = s.steps();
  return r;
}

// Isolated two-body impact (substrate free, no fixed particle): every pair
// force is antisymmetric, so Σ m v may change by round-off only.
TEST(SphConservation, MomentumOfIsolatedImpactToRoundOff) {
  const auto c = seed_case(false);
  const cs::sph::SphOptions o;  // defaults: correction, viscosity, artificial stress on
  const auto r = run_impact(c, o, 780.0, 10, 40e-9);
  std::cout << "momentum drift " << r.max_momentum_drift << " over " << r.steps << " steps\n";
  EXPECT_GT(r.steps, 300);
  // Round-off: 4.6e-15 of Σ m|v| achieved; 1e-13 allows 20 × that (the sum
  // of thousands of pair forces per step has no tighter fixed bound).
  cs::test::expect_bounded("sph_momentum_isolated", "max momentum drift / sum m|v|",
                           r.max_momentum_drift, 1e-13, "antisymmetric pair forces: exact zero");
}

// Seed material, 780 m/s, plasticity on, fixed base: kinetic energy goes into
// plastic work, stored elastic/EOS energy and artificial-viscosity heat; the
// sum is conserved to within 1 % of the impact energy at every step (3.1 ×
// the 0.32 % achieved).
TEST(SphConservation, TotalEnergyWithinOnePercent) {
  const auto c = seed_case(true);
  for (bool correction : {true, false}) {
    cs::sph::SphOptions o;
    o.kernel_correction = correction;
    const auto r = run_impact(c, o, 780.0, 10, 60e-9);
    std::cout << "kernel correction " << correction << ": max energy error "
              << r.max_energy_error << ", plastic work " << r.final_plastic_fraction
              << " of the impact energy, " << r.steps << " steps\n";
    cs::test::expect_bounded(std::string("sph_energy_780_correction_") + (correction ? "on" : "off"),
                             "max |E(t) - E0| / E0", r.max_energy_error, 0.01,
                             "energy conservation: exact zero");
    EXPECT_GT(r.final_plastic_fraction, 0.3);  // a real, dissipative impact
  }
}

// The budget also closes with the cohesive bonds (their work counted) and
// with an absorbing layer (its damping counted as external work).
TEST(SphConservation, EnergyBudgetClosesWithCohesionAndAbsorbingLayer) {
  const auto c = seed_case(true);
  cs::sph::SphOptions o;
  o.absorbing.width = 0.5 * c.particle.diameter;
  const auto r = run_impact(c, o, 780.0, 10, 60e-9, true);
  std::cout << "cohesion + absorbing layer: max energy error " << r.max_energy_error
            << ", absorbed " << r.final_absorbed_fraction << ", cohesive "
            << r.final_cohesive_fraction << " of the impact energy\n";
  cs::test::expect_bounded("sph_energy_cohesion_absorbing", "max |E(t) + absorbed - E0| / E0",
                           r.max_energy_error, 0.01, "energy conservation: exact zero");
  EXPECT_GT(r.final_absorbed_fraction, 1e-4);  // the layer did work
  EXPECT_GT(r.final_cohesive_fraction, 0.0);   // bonds formed and opened
}

// Heat conduction moves heat inside each body and does no work: the budget
// closes as tightly with it as without (0.321 % both; 1 % allows 3 ×), and
// the hottest particle is cooler (536 K against 630 K).
TEST(SphConservation, EnergyBudgetClosesWithHeatConduction) {
  auto c = seed_case(true);
  const cs::sph::SphOptions o;
  const auto adiabatic = run_impact(c, o, 780.0, 10, 60e-9);
  c.simulation.heat_conduction = true;
  const auto r = run_impact(c, o, 780.0, 10, 60e-9);
  std::cout << "heat conduction: max energy error " << r.max_energy_error << " (adiabatic "
            << adiabatic.max_energy_error << "), max T " << r.final_max_temperature
            << " K (adiabatic " << adiabatic.final_max_temperature << " K)\n";
  cs::test::expect_bounded("sph_energy_780_conduction", "max |E(t) - E0| / E0", r.max_energy_error,
                           0.01, "energy conservation: exact zero");
  EXPECT_LT(r.final_max_temperature, adiabatic.final_max_temperature - 10.0);
}

}  // namespace
