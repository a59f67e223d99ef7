// Axisymmetric (r, z) SPH (solver.hpp) against analytic answers:
//  - a uniformly dilating cylinder, v_r = ε̇ r, v_z = 0: density rate −2ε̇ρ and
//    the elastic stresses σ_rr = σ_θθ = (2K + 2G/3)ε̇Δt, σ_zz = (2K − 4G/3)ε̇Δt
//    after one step (the hoop rate v_r/r is half the dilatation);
//  - the longitudinal wave speed c_L along z in a column in uniaxial strain,
//    imposed on every ring, or held by the radial balance with rollers on the
//    outer ring only;
//  - the z-momentum of the rings in an isolated impact, to round-off
//    (pair terms antisymmetric in the ring masses, reflections included);
//  - the energy budget over the seed impact in RZ, within 1 % of E0;
//  - Hertz: an elastic sphere on a half-space at 50 m/s, contact time 39.0 ns.
#include "cs/deck/case_deck.hpp"
#include "cs/mat/material_library.hpp"
#include "cs/sph/impact_setup.hpp"
#include "cs/sph/lattice.hpp"
#include "cs/sph/run.hpp"
#include "cs/sph/solver.hpp"
#include "verification_record.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace {

using namespace cs;
using namespace cs::sph;

mat::MaterialModel elastic_aluminium() {
  mat::ModelOptions mo;
  mo.plasticity = false;
  return mat::MaterialModel(mat::find_material("aluminium-seed"), mo);
}

deck::Case seed_case_rz() {
  auto c = deck::load_case(std::filesystem::path(CS_SOURCE_DIR) /
                           "benchmarks/cases/al_on_al_seed.toml");
  c.geometry = deck::Geometry::axisymmetric;
  return c;
}

// A cylinder r ∈ [0, 12 dx], z ∈ [0, 12 dx] dilating radially; after one step
// every particle 3 spacings or more inside the outer surfaces (the axis
// column, with its reflections, included) must show the analytic rates. The
// velocity field is linear, which the corrected gradient reproduces exactly,
// so the errors are the linearisation of the EOS over one step (~ε̇Δt).
// The linear velocity field is reproduced exactly (corrected gradient, with
// the reflections at the axis); what is left is the linearisation of the EOS
// over one step, ~ε̇Δt = 7e-7: 5.96e-7 achieved at worst, 2e-6 is 3.4 × that
// (the target is 1 %).
constexpr double kDilationBound = 2e-6;

TEST(SphAxisymmetric, DilatingCylinderGivesTheAnalyticHoopStressAndDensityRate) {
  const double dx = 1e-6, rate = 1e4;  // ε̇ [1/s]
  const int n = 12;
  ParticleSystem sys(dx, deck::Geometry::axisymmetric);
  sys.add_body("cylinder", elastic_aluminium(), 300.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double r = (i + 0.5) * dx;
      sys.add_particle(r, (j + 0.5) * dx, rate * r, 0.0);
    }
  Solver s(std::move(sys), SphOptions{}, ContactSetup{}, DomainBox{-1e-3, 1e-3, -1e-3, 1e-3});
  const double dt = s.dt();
  ASSERT_TRUE(s.step()) << s.failure();
  // The drift moves the rings out by ε̇Δt r before the rates are taken, so
  // the rate at the new positions is ε̇' = ε̇/(1 + ε̇Δt).
  const double rate1 = rate / (1.0 + rate * dt);
  const auto& al = mat::find_material("aluminium-seed");
  const double K = al.bulk_modulus(), G = al.shear_modulus;
  const double sigma_hoop = (2.0 * K + 2.0 / 3.0 * G) * rate1 * dt;
  const double sigma_axial = (2.0 * K - 4.0 / 3.0 * G) * rate1 * dt;
  const auto& p = s.system().particles;
  double worst_rho = 0.0, worst_hoop = 0.0, worst_rr = 0.0, worst_zz = 0.0;
  int checked = 0, on_axis = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.x0[i] > (n - 3) * dx || p.y0[i] < 3 * dx || p.y0[i] > (n - 3) * dx) continue;
    const double rho_rate = (p.rho[i] - al.rho0) / (al.rho0 * dt);
    worst_rho = std::max(worst_rho, std::abs(rho_rate / (-2.0 * rate1) - 1.0));
    worst_hoop = std::max(worst_hoop, std::abs(p.szz[i] / sigma_hoop - 1.0));
    worst_rr = std::max(worst_rr, std::abs(p.sxx[i] / sigma_hoop - 1.0));
    worst_zz = std::max(worst_zz, std::abs(p.syy[i] / sigma_axial - 1.0));
    ++checked;
    if (p.x0[i] < dx) ++on_axis;
  }
  std::printf("dilating cylinder: %d particles (%d next to the axis), worst relative errors: "
              "density rate %.2e, sigma_tt %.2e, sigma_rr %.2e, sigma_zz %.2e\n",
              checked, on_axis, worst_rho, worst_hoop, worst_rr, worst_zz);
  ASSERT_EQ(checked, 54);
  ASSERT_EQ(on_axis, 6);
  const char* source = "v_r = rate r: D_rr = D_tt = rate, linear elasticity (K, G of seed Table 1)";
  test::expect_bounded("sph_rz_dilation_density_rate", "worst |density rate / (-2 rate rho) - 1|",
                       worst_rho, kDilationBound, source);
  test::expect_bounded("sph_rz_dilation_hoop_stress", "worst |sigma_tt / ((2K + 2G/3) rate dt) - 1|",
                       worst_hoop, kDilationBound, source);
  EXPECT_LT(worst_rr, kDilationBound);
  EXPECT_LT(worst_zz, kDilationBound);
}

// The column of sph_wave_speed_test.cpp as a cylinder of `rings` rings across
// its radius moving down at v0 onto three fixed rows; the front is timed where
// a row's mean v_z crosses −v0/2. `all_on_rollers`: every ring has v_r = 0
// (uniaxial strain imposed, the z equation alone); otherwise only the
// outermost ring, and the radial balance ∂σ_rr/∂r + (σ_rr − σ_θθ)/r = 0 must
// hold the rest in uniaxial strain.
double rz_column_wave_speed(int rings, bool all_on_rollers) {
  const double dx = 1e-6, v0 = 1.0;
  const int nz = 300, base = 3;
  ParticleSystem sys(dx, deck::Geometry::axisymmetric);
  sys.add_body("column", elastic_aluminium(), 300.0);
  add_rectangle(sys, 0.0, -base * dx, rings, base, 0.0, 0.0, Constraint::fixed);
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < rings; ++i)
      sys.add_particle((i + 0.5) * dx, (j + 0.5) * dx, 0.0, -v0,
                       all_on_rollers || i == rings - 1 ? Constraint::roller_x : Constraint::free);
  Solver s(std::move(sys), SphOptions{}, ContactSetup{}, DomainBox{-1e-3, 1e-3, -1e-3, 1e-3});
  const double stations[2] = {100.5 * dx, 200.5 * dx};
  double crossing[2] = {-1.0, -1.0}, prev_v[2] = {-v0, -v0}, prev_t = 0.0;
  const auto& p = s.system().particles;
  while (crossing[1] < 0.0 && s.steps() < 100000) {
    if (!s.step()) {
      ADD_FAILURE() << s.failure();
      return 0.0;
    }
    for (int k = 0; k < 2; ++k) {
      double sum = 0.0, mass = 0.0;  // the row's z-momentum over its mass
      for (std::size_t i = 0; i < p.size(); ++i)
        if (std::abs(p.y0[i] - stations[k]) < 0.5 * dx) sum += p.mass[i] * p.vy[i], mass += p.mass[i];
      const double v = sum / mass;
      if (crossing[k] < 0.0 && v > -0.5 * v0)
        crossing[k] = prev_t + (s.time() - prev_t) * (-0.5 * v0 - prev_v[k]) / (v - prev_v[k]);
      prev_v[k] = v;
    }
    prev_t = s.time();
  }
  return (stations[1] - stations[0]) / (crossing[1] - crossing[0]);
}

void check_rz_wave_speed(int rings, bool all_on_rollers, const char* name, const char* quantity,
                         double tolerance) {
  const double c_L = mat::find_material("aluminium-seed").longitudinal_wave_speed();
  const double c = rz_column_wave_speed(rings, all_on_rollers);
  std::printf("RZ column of %d rings%s: c = %.2f m/s, analytic %.2f m/s, error %+.4f %%\n", rings,
              all_on_rollers ? ", v_r = 0 imposed" : "", c, c_L, 100.0 * (c / c_L - 1.0));
  test::expect_verified(name, quantity, c, c_L, tolerance, "sqrt((K + 4G/3)/rho), seed Table 1");
}

// Uniaxial strain imposed: −0.0166 % achieved (as plane strain's −0.0134 %);
// 0.05 % is 3 × that.
TEST(SphAxisymmetric, LongitudinalWaveSpeedAlongTheAxis) {
  check_rz_wave_speed(6, true, "sph_rz_wave_speed", "c_L along z, cylinder in uniaxial strain [m/s]",
                      5e-4);
}

// Rollers on the outer ring only. Within the kernel support of the axis the
// reflections make the area density η = 2π|r|ρ a kink that the pair sums
// smooth, so the pair force no longer balances the exact hoop force there
// (sph/README.md, "Axisymmetric"): the rings next to the axis move out and
// the front runs slow by −17.6, −1.53, −0.57, −0.25 % at 3, 6, 12, 24 rings,
// a layer of fixed width whose share falls as 1/rings. At 12 rings: 1.5 %
// is 2.6 × the −0.57 % achieved.
TEST(SphAxisymmetric, RadialBalanceNearTheAxisHoldsTheColumnInUniaxialStrain) {
  check_rz_wave_speed(12, false, "sph_rz_wave_speed_free_rings", "c_L along z, 12 free rings [m/s]",
                      1.5e-2);
}

// Seed sphere (r = 10) at 780 m/s on a free substrate (no fixed particle, no
// absorbing layer), plastic, with contact: Σ m v_z of the rings may change by
// round-off only; Σ m v_r is not a conserved quantity in RZ.
TEST(SphAxisymmetric, ZMomentumOfIsolatedImpactToRoundOff) {
  auto c = seed_case_rz();
  c.substrate.fix_base = false;
  c.substrate.width = 4.0 * c.particle.diameter;
  c.substrate.depth = 2.0 * c.particle.diameter;
  SphOptions o = parse_sph_options(c);
  o.absorbing.width = 0.0;
  auto setup = build_impact(c, o, 780.0, 10, false);
  Solver s(std::move(setup.system), o, setup.contact, setup.domain);
  const auto& p = s.system().particles;
  double scale = 0.0;  // Σ m |v_z|
  for (std::size_t i = 0; i < p.size(); ++i) scale += p.mass[i] * std::abs(p.vy[i]);
  const double pz0 = s.momentum()[1];
  double drift = 0.0;
  while (s.time() < 40e-9) {
    ASSERT_TRUE(s.step()) << s.failure();
    drift = std::max(drift, std::abs(s.momentum()[1] - pz0) / scale);
  }
  std::printf("RZ isolated impact: z-momentum drift %.2e of sum m|v_z| over %lld steps\n", drift,
              s.steps());
  EXPECT_GT(s.steps(), 300);
  EXPECT_GT(s.energy().plastic, 0.0);  // the sphere has hit and deformed
  test::expect_bounded("sph_rz_z_momentum", "max z-momentum drift / sum m|v_z|", drift, 1e-13,
                       "pair terms antisymmetric in the ring masses: exact zero");
}

// The seed case in RZ (r = 10, 780 m/s, fixed base, absorbing layer) through
// cs::sph::run: the outcome layer's energy budget error, |E(t) + absorbed −
// E0|/E0 at its worst, stays below 1 %.
TEST(SphAxisymmetric, EnergyBudgetOfTheSeedImpactWithinOnePercent) {
  const auto c = seed_case_rz();
  io::RunRequest req;
  req.velocity = 780.0;
  req.resolution = 10;
  req.progress = false;
  const io::ResultRecord r = sph::run(c, req);
  std::printf("RZ seed r = 10: %s, COR %.3f, energy error %.3g, plastic %.3g J\n", r.status.c_str(),
              r.cor, r.energy.total_error_rel, r.energy.plastic);
  ASSERT_EQ(r.status, "ok");
  test::expect_bounded("sph_rz_energy_seed", "energy budget error, seed case RZ r = 10",
                       r.energy.total_error_rel, 0.01, "energy conservation: exact zero");
  EXPECT_GT(r.energy.plastic, 0.3 * 0.5 * 780.0 * 780.0 * 2700.0 * M_PI / 6.0 * 25e-6 * 25e-6 *
                                  25e-6);  // a dissipative impact: > 30 % of E0 plastic
}

// Hertz: the FEM test's deck (benchmarks/cases/fem_hertz_elastic.toml) with
// the SPH at 24 points across. t_c = 2.87 (m²/(R E*² V))^(1/5) = 39.0 ns.
TEST(SphAxisymmetric, HertzContactTimeAndRestitution) {
  const deck::Case c = deck::load_case(CS_SOURCE_DIR "/benchmarks/cases/fem_hertz_elastic.toml");
  io::RunRequest req;
  req.velocity = c.impact.velocity;
  req.resolution = 24;
  req.progress = false;
  const io::ResultRecord r = sph::run(c, req);
  std::printf("SPH RZ Hertz: %s, contact time %.2f ns (Hertz 39.0, %+.2f %%), COR %.4f, "
              "energy error %.3g, %lld particles\n",
              r.status.c_str(), r.contact_time_s * 1e9, 100.0 * (r.contact_time_s / 39.0e-9 - 1.0),
              r.cor, r.energy.total_error_rel, r.n_points);
  ASSERT_EQ(r.status, "ok");
  EXPECT_FALSE(r.bonded);
  test::expect_verified("sph_rz_hertz_contact_time", "contact time, elastic sphere, 50 m/s [s]",
                        r.contact_time_s, 39.0e-9, 0.05,
                        "Hertz: t_c = 2.87 (m^2 / (R E*^2 V))^(1/5) (Johnson 1985)");
  EXPECT_GT(r.cor, 0.9);
  EXPECT_LT(r.cor, 1.01);
}

}  // namespace
