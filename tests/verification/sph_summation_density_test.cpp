// density = summation: ρ_i = Σ_j m_j W_ij over the particle's own body (seed Eq. 4),
// against a hand-computed lattice sum and brute-force sums. Where a test
// says "would fail if …", the alternative value is computed and checked to lie
// far outside the tolerance, so the assertion has teeth.

#include "sph_switch_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <vector>

namespace {

using namespace cs::sph;
using namespace cs_sph_switch_test;

// ---------------------------------------------------------------------------
// Summation density
// ---------------------------------------------------------------------------

// A 20 × 20 block at rest next to a second body (4 × 20, touching: same pitch
// across the interface). With density = summation the constructor's zero-length
// step sets ρ_i = Σ_{j ∈ own body} m_j W_ij. Asserted:
//  * every particle of the first body: equal to the brute-force own-body sum
//    (1e-12 relative: round-off of a ~20-term sum in a different order);
//  * the particles next to the other body do NOT see it (own-body sum, ≥ 10 %
//    below the sum over both bodies, which they would get if the lists crossed bodies);
//  * interior particles (≥ 3 rows in, full support 2h = 2.6 dx): ρ0 times the
//    lattice sum Σ dx² W(|k| dx) = 0.999947 at h/dx = 1.3, which is within 1e-4
//    of 1 (the cubic spline's lattice-sum error at this h/dx; computed here);
//  * density = continuity leaves ρ = ρ0 exactly: 5.3e-5 away from the summation
//    value, far outside the 1e-12 tolerance, so ignoring the switch fails.
TEST(SphSummationDensity, OwnBodyLatticeSum) {
  const int n = 20;
  ParticleSystem s(kDx);
  s.add_body("block", elastic_al(), 300.0);
  add_block(s, n, kDx, at_rest);
  s.add_body("neighbour", elastic_al(), 300.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < 4; ++i)
      s.add_particle((0.5 * (n + 1) + i) * kDx, (j - 0.5 * (n - 1)) * kDx, 0.0, 0.0);
  ParticleSystem s_cont = s;

  SphOptions o;
  o.density = DensityMode::summation;
  const Solver solver(std::move(s), o, ContactSetup{}, kBox);
  const auto& p = solver.system().particles;
  const double h = solver.smoothing_length();
  ASSERT_DOUBLE_EQ(h, 1.3 * kDx);
  const std::size_t nb = static_cast<std::size_t>(n * n);

  double max_err = 0.0, min_cross_deficit = 1.0;
  for (std::size_t i = 0; i < nb; ++i) {
    const double own = brute_force_density(p, i, 0, nb, h);
    max_err = std::max(max_err, std::abs(p.rho[i] - own) / own);
    if (i % static_cast<std::size_t>(n) == static_cast<std::size_t>(n - 1)) {  // next to body 2
      const double both = brute_force_density(p, i, 0, p.size(), h);
      min_cross_deficit = std::min(min_cross_deficit, 1.0 - p.rho[i] / both);
    }
  }
  const double sum = lattice_sum(kDx, h);
  double max_interior_err = 0.0;
  for (std::size_t i : interior(n, 3))
    max_interior_err = std::max(max_interior_err, std::abs(p.rho[i] / rho0() - sum));
  const std::size_t corner = 0;
  std::cout << "lattice sum " << sum << "; interior rho/rho0 − sum " << max_interior_err
            << "; own-body error " << max_err << "; corner rho/rho0 " << p.rho[corner] / rho0()
            << "; edge next to body 2: own-body sum " << min_cross_deficit
            << " below the two-body sum\n";
  EXPECT_LT(max_err, 1e-12);
  EXPECT_LT(max_interior_err, 1e-12);
  EXPECT_NEAR(sum, 1.0, 1e-4);
  EXPECT_GT(min_cross_deficit, 0.1);
  // Free-surface deficiency (README): the corner particle, dx/2 inside both
  // faces, keeps the own-body sum 0.58 ρ0 (brute force above), between the
  // quarter and the three quarters of the kernel that bound it.
  EXPECT_GT(p.rho[corner] / rho0(), 0.25);
  EXPECT_LT(p.rho[corner] / rho0(), 0.75);

  // Continuity: ρ = ρ0 exp(0) = ρ0 exactly at construction, for every particle.
  const Solver cont(std::move(s_cont), SphOptions{}, ContactSetup{}, kBox);
  for (std::size_t i = 0; i < nb; ++i) ASSERT_EQ(cont.system().particles.rho[i], rho0()) << i;
  ASSERT_GT(std::abs(sum - 1.0), 1e3 * 1e-12);  // the two modes are distinguishable
}

// Unequal masses (areas 0.7–1.3 dx² on the lattice): ρ_i = Σ_j m_j W_ij weights
// each neighbour by its own mass. Asserted against the brute-force sum to 1e-12
// at every particle; a sum with m_i for m_j (indistinguishable with equal
// masses, as in the tests above) is checked to be > 1 % off somewhere.
TEST(SphSummationDensity, WeightsNeighbourMasses) {
  const int n = 10;
  ParticleSystem s(kDx);
  s.add_body("block", elastic_al(), 300.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      s.add_particle(i * kDx, j * kDx, 0.0, 0.0, Constraint::free,
                     kDx * kDx * (1.0 + 0.3 * std::sin(1.9 * i + 0.7 * j)));
  SphOptions o;
  o.density = DensityMode::summation;
  const Solver solver(std::move(s), o, ContactSetup{}, kBox);
  const auto& p = solver.system().particles;
  const double h = solver.smoothing_length();
  double max_err = 0.0, max_variant = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double own = brute_force_density(p, i, 0, p.size(), h);
    double variant = 0.0;  // Σ_j m_i W_ij
    for (std::size_t j = 0; j < p.size(); ++j)
      variant += p.mass[i] * cubic_w(std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]), h);
    max_err = std::max(max_err, std::abs(p.rho[i] - own) / own);
    max_variant = std::max(max_variant, std::abs(variant - own) / own);
  }
  std::cout << "unequal masses: summation density vs brute force " << max_err
            << "; the m_i variant differs by up to " << max_variant << "\n";
  EXPECT_LT(max_err, 1e-12);
  EXPECT_GT(max_variant, 0.01);
}

// A lattice compressed (or stretched) uniformly by s in both directions,
// masses kept at ρ0 dx²: ρ = ρ0/s² times the lattice sum at pitch s dx,
// S(s) = Σ (s dx)² W(|k| s dx): 1.00289 at s = 0.9, 1.00137 at 0.95, 0.99944 at
// 1.05. Asserted at interior particles after construction and after one step
// (fixed Δt = 1e-13 s): ρ = ρ0 S(s)/s² to 1e-12, and ρ s²/ρ0 within 1 % of 1
// (lattice-sum accuracy, 0.29 % at s = 0.9). Ignoring s (continuity, or a fixed
// ρ0) is 9–23 % off. At construction "interior" is ≥ 2 rows in (full support);
// after the step ≥ 6 rows in, where every neighbour's acceleration vanishes by
// symmetry (the free edges, under a pressure of ~20 GPa at s = 0.9,
// accelerate at ~1e13 m/s² and move their neighbours' rows by ~1e-8 dx), and
// every particle is also checked against the brute-force sum at its position.
TEST(SphSummationDensity, UniformCompressionGivesInverseSquareOfStretch) {
  const int n = 16;
  for (double s : {0.9, 0.95, 1.05}) {
    SphOptions o;
    o.density = DensityMode::summation;
    o.fixed_time_step = 1e-13;
    Solver solver(block(n, s * kDx, at_rest), o, ContactSetup{}, kBox);
    const double h = solver.smoothing_length();
    const double expected = rho0() * lattice_sum(s * kDx, h) / (s * s);
    for (int stage = 0; stage < 2; ++stage) {
      if (stage == 1) {
        ASSERT_TRUE(solver.step()) << solver.failure();
      }
      const auto& p = solver.system().particles;
      double max_err = 0.0, max_dev = 0.0, max_brute = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const double brute = brute_force_density(p, i, 0, p.size(), solver.smoothing_length());
        max_brute = std::max(max_brute, std::abs(p.rho[i] - brute) / brute);
      }
      for (std::size_t i : interior(n, stage == 0 ? 2 : 6)) {
        max_err = std::max(max_err, std::abs(p.rho[i] - expected) / expected);
        max_dev = std::max(max_dev, std::abs(p.rho[i] * s * s / rho0() - 1.0));
      }
      std::cout << "s = " << s << (stage ? " after one step" : " at construction")
                << ": rho s^2/rho0 − 1 up to " << max_dev << ", vs lattice sum " << max_err
                << ", vs brute-force sum " << max_brute << "\n";
      EXPECT_LT(max_brute, 1e-12);
      EXPECT_LT(max_err, 1e-12);
      EXPECT_LT(max_dev, 0.01);
    }
  }
}

// A small uniform compression v = −ε̇ x for one step of Δt (strain e = ε̇ Δt):
//  * continuity (kernel correction on, exact for a linear field): the drift
//    scales the lattice by 1 − e, L = −ε̇/(1 − e) I, so ρ/ρ0 = exp(2e/(1 − e))
//    to round-off (1e-12);
//  * summation: ρ(Δt)/ρ(0) = S(1 − e)/(S(1)(1 − e)²) exactly (1e-12), with S the
//    lattice sum above;
//  * the two relative density changes agree to 2 % of 2e: they differ by
//    e d ln S/d ln(h/dx) ≈ 0.021 e at h/dx = 1.3 (summation keeps h fixed while
//    the lattice shrinks) plus e² (exp(2e/(1−e)) vs (1−e)⁻²). So the agreement
//    is first order with a 1 % lattice term, not O(e²) as one might hope.
// Interior = ≥ 6 rows in: there every neighbour's acceleration is zero by symmetry.
TEST(SphSummationDensity, AgreesWithContinuityForSmallCompression) {
  const int n = 24;
  const double dt = 1e-11;
  for (double e : {1e-3, 4e-3}) {
    const double rate = e / dt;
    const VelocityField v = [rate](double x, double y) {
      return std::array<double, 2>{-rate * x, -rate * y};
    };
    SphOptions oc, os;
    oc.fixed_time_step = os.fixed_time_step = dt;
    os.density = DensityMode::summation;
    Solver cont(block(n, kDx, v), oc, ContactSetup{}, kBox);
    Solver summ(block(n, kDx, v), os, ContactSetup{}, kBox);
    const std::vector<double> rho_s0 = summ.system().particles.rho;
    ASSERT_TRUE(cont.step()) << cont.failure();
    ASSERT_TRUE(summ.step()) << summ.failure();
    const double h = summ.smoothing_length();
    const double s1 = lattice_sum(kDx, h), s2 = lattice_sum((1.0 - e) * kDx, h);
    const double cont_expected = std::exp(2.0 * e / (1.0 - e));
    const double summ_expected = s2 / (s1 * (1.0 - e) * (1.0 - e));
    double err_c = 0.0, err_s = 0.0, max_diff = 0.0;
    const auto& pc = cont.system().particles;
    const auto& ps = summ.system().particles;
    for (std::size_t i : interior(n, 6)) {
      const double rc = pc.rho[i] / rho0(), rs = ps.rho[i] / rho_s0[i];
      err_c = std::max(err_c, std::abs(rc - cont_expected));
      err_s = std::max(err_s, std::abs(rs - summ_expected));
      max_diff = std::max(max_diff, std::abs((rs - 1.0) - (rc - 1.0)));
      ASSERT_NEAR(rho_s0[i], rho0() * s1, 1e-12 * rho0());
    }
    std::cout << "e = " << e << ": continuity drho/rho " << cont_expected - 1.0 << " (err "
              << err_c << "), summation " << summ_expected - 1.0 << " (err " << err_s
              << "), difference " << max_diff << " = " << max_diff / e << " e\n";
    EXPECT_LT(err_c, 1e-12);
    EXPECT_LT(err_s, 1e-12);
    EXPECT_LT(max_diff, 0.02 * 2.0 * e);
    // A summation that used the old positions would give no change at all: 2e off.
    ASSERT_GT(2.0 * e, 100.0 * 1e-12);
  }
}


}  // namespace
