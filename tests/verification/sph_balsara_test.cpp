// av_balsara: Π_ij scaled by ½(f_i + f_j), f = |∇·v|/(|∇·v| + |∇×v| + 10⁻⁴ c/h)
// (Balsara 1995), against the switch value of linear velocity fields, a
// two-particle hand computation and an impact. Where a test says "would fail
// if …", the alternative is checked to lie far outside the tolerance.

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
// Balsara switch
// ---------------------------------------------------------------------------

// The switch value itself is private; its effect is not: the artificial-
// viscosity heating of a particle is linear in ½(f_i + f_j), so for a linear
// velocity field v = A x (uniform f) the heating of an interior particle with
// the switch on over that with it off is f. One step of Δt = 1e-12 s; the
// velocity gradient the solver sees at step 1 is L = A (I + Δt A)⁻¹ (the drift
// maps x⁰ to (I + Δt A) x⁰ and the kernel-corrected gradient is exact for a
// linear field), and the guard uses the constructor's sound speed c (read back).
// Interior = ≥ 6 rows in (neighbours' accelerations vanish by symmetry).
// Artificial stress is off: viscous_work also holds its work, which is not
// scaled by f (it would be in simple shear, whose principal stress is tensile).
// Would fail if: the guard were left out (slow compression → 1 instead of
// 0.286), the curl were |∂vy/∂x + ∂vx/∂y| or missing (rotation case → 1 instead
// of 1/3), the divergence were not of the corrected gradient, or Π were not scaled.
struct BalsaraCase {
  const char* name;
  std::array<double, 4> a;  // A = [[a0, a1], [a2, a3]] [1/s]
};

double balsara_expected(const std::array<double, 4>& A, double dt, double c, double h) {
  // L = A (I + dt A)⁻¹
  const double m00 = 1.0 + dt * A[0], m01 = dt * A[1], m10 = dt * A[2], m11 = 1.0 + dt * A[3];
  const double det = m00 * m11 - m01 * m10;
  const double i00 = m11 / det, i01 = -m01 / det, i10 = -m10 / det, i11 = m00 / det;
  const double l00 = A[0] * i00 + A[1] * i10, l01 = A[0] * i01 + A[1] * i11;
  const double l10 = A[2] * i00 + A[3] * i10, l11 = A[2] * i01 + A[3] * i11;
  const double div = std::abs(l00 + l11), curl = std::abs(l10 - l01);
  return div / (div + curl + 1e-4 * c / h);
}

// One step of Δt of an n × n block in the linear field v = A x, with the
// switch on and off (artificial stress off): each particle's viscous heating
// in both runs, the sound speeds before the step and the smoothing length.
struct SwitchedStep {
  std::vector<double> heat_on, heat_off, sound_speed;
  double h = 0.0;
};

SwitchedStep step_with_and_without_switch(const std::array<double, 4>& A, int n, double dt) {
  const VelocityField v = [A](double x, double y) {
    return std::array<double, 2>{A[0] * x + A[1] * y, A[2] * x + A[3] * y};
  };
  SphOptions on, off;
  on.fixed_time_step = off.fixed_time_step = dt;
  on.artificial_stress = off.artificial_stress = false;
  on.av_balsara = true;
  Solver s_on(block(n, kDx, v), on, ContactSetup{}, kBox);
  Solver s_off(block(n, kDx, v), off, ContactSetup{}, kBox);
  SwitchedStep out;
  out.sound_speed = s_on.system().particles.sound_speed;
  out.h = s_on.smoothing_length();
  EXPECT_TRUE(s_on.step()) << s_on.failure();
  EXPECT_TRUE(s_off.step()) << s_off.failure();
  out.heat_on = s_on.system().particles.viscous_work;
  out.heat_off = s_off.system().particles.viscous_work;
  return out;
}

TEST(SphBalsara, HeatingRatioEqualsSwitchValue) {
  const int n = 20;
  const double dt = 1e-12;
  // 10⁻⁴ c/h = 1e-4 × 6503 m/s / 1.3 µm = 5.0e5 1/s sets the scale of the guard.
  const BalsaraCase cases[] = {
      {"uniform compression 1e8/s", {-1e8, 0.0, 0.0, -1e8}},        // f = 2e8/(2e8 + 5e5) = 0.9975
      {"slow compression 1e5/s", {-1e5, 0.0, 0.0, -1e5}},           // f = 2e5/(2e5 + 5e5) = 0.29
      {"compression 1e8/s + rotation 2e8/s", {-0.5e8, -1e8, 1e8, -0.5e8}},  // f = 1/3
      {"simple shear 1e8/s", {0.0, 1e8, 0.0, 0.0}},                 // div = 0: f = 0
      // pure shear: curl = 0 and div = −2γ²Δt/(1 − γ²Δt²) = −2e4/s after the drift:
      // f = 2e4/(2e4 + 5e5) = 0.038 (the guard, not the curl, suppresses it)
      {"pure shear 1e8/s", {0.0, 1e8, 1e8, 0.0}},
  };
  for (const auto& bc : cases) {
    const SwitchedStep r = step_with_and_without_switch(bc.a, n, dt);
    double max_err = 0.0, f_seen = 0.0, f_exp = 0.0, min_off = 1e300;
    for (std::size_t i : interior(n, 6)) {
      f_exp = balsara_expected(bc.a, dt, r.sound_speed[i], r.h);
      f_seen = r.heat_on[i] / r.heat_off[i];
      max_err = std::max(max_err, std::abs(f_seen - f_exp));
      min_off = std::min(min_off, r.heat_off[i]);
    }
    std::cout << bc.name << ": heating ratio on/off " << f_seen << ", Balsara f " << f_exp
              << " (max |difference| " << max_err << ")\n";
    EXPECT_GT(min_off, 0.0);  // the viscosity acts without the switch
    EXPECT_LT(max_err, 1e-9);
  }
}

// The analytic limits of the same construction, stated as the brief's bounds:
// in compression the switch keeps the viscosity (f > 0.99 at 1e8/s), in simple
// shear (a rotation plus a pure shear) it removes it (f < 1e-2; measured ~1e-16).
// A rigid rotation is not tested: v_ij · r_ij = 0 for every pair, so Monaghan's
// Π vanishes with or without the switch and f cannot be observed.
TEST(SphBalsara, CompressionKeepsAndShearRemovesViscosity) {
  const int n = 20;
  const double dt = 1e-12;
  const auto ratio = [&](const std::array<double, 4>& A) {
    const SwitchedStep s = step_with_and_without_switch(A, n, dt);
    double lo = 1e300, hi = 0.0;
    for (std::size_t i : interior(n, 6)) {
      const double r = s.heat_on[i] / s.heat_off[i];
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
    return std::array<double, 2>{lo, hi};
  };
  const auto comp = ratio({-1e8, 0.0, 0.0, -1e8});
  const auto shear = ratio({0.0, 1e8, 0.0, 0.0});
  std::cout << "compression: on/off " << comp[0] << "–" << comp[1] << "; simple shear: "
            << shear[0] << "–" << shear[1] << "\n";
  EXPECT_GT(comp[0], 0.99);
  EXPECT_LE(comp[1], 1.0);
  EXPECT_LT(shear[1], 1e-2);
  EXPECT_GE(shear[0], 0.0);
}

// (dW/dr)/r of the cubic spline, written out independently.
double cubic_f(double r, double h) {
  const double q = r / h, scale = 10.0 / (7.0 * M_PI * h * h) / (h * h);
  if (q < 1.0) return scale * (-3.0 + 2.25 * q);
  if (q < 2.0) return -scale * 0.75 * (2.0 - q) * (2.0 - q) / q;
  return 0.0;
}

// Two approaching particles of unequal mass and density: the switch values of
// the two differ, so this checks the pair average ½(f_i + f_j) that the uniform
// fields above cannot see. With two particles M_i = −(m_j/ρ_i) r ⊗ ∇W is rank
// one, det = 0 < 0.1, so B = I and L_i = (m_j/ρ_i) F (v_j − v_i) ⊗ r_ij
// (F = (dW/dr)/r, r_ij = x_i − x_j at the drifted positions, v at the half
// step, ρ_i the density before the step). By hand, one step of Δt = 1e-12 s,
// artificial stress off (Monaghan 1992 Eq. 4.1–4.2, Balsara 1995):
//   f_i = |tr L_i| / (|tr L_i| + |L_i,yx − L_i,xy| + 1e-4 c_i/h)   (c_i: constructor's)
//   μ = h v_ij·r_ij/(r² + η²h²),  Π = ½(f_i + f_j)(−α c̄ μ + β μ²)/ρ̄   (c̄, ρ̄ after the update)
//   viscous work_i = m_i Δt · ½ m_j Π F v_ij·r_ij
// Asserted to 1e-10 relative, with the switch on and off (f̄ = 1). Rates of the
// order of the guard 1e-4 c/h make f_i/f_j = 0.58/0.75 here; f_i alone in place
// of the average is checked to be > 1000 tolerances away.
TEST(SphBalsara, TwoParticleHeatingByHand) {
  const double dt = 1e-12, area_i = 0.6, area_j = 1.0, dens_i = 1.0, dens_j = 1.01;
  for (bool balsara : {true, false}) {
    ParticleSystem s(kDx);
    s.add_body("pair", elastic_al(), 300.0);
    s.add_particle(0.0, 0.0, 2.0, 1.5, Constraint::free, area_i * kDx * kDx);
    s.add_particle(1.1 * kDx, 0.4 * kDx, -1.0, -0.5, Constraint::free, area_j * kDx * kDx);
    s.particles.rho[0] = dens_i * rho0();
    s.particles.rho[1] = dens_j * rho0();
    SphOptions o;
    o.fixed_time_step = dt;
    o.artificial_stress = false;
    o.av_balsara = balsara;
    Solver solver(std::move(s), o, ContactSetup{}, kBox);
    const ParticleData p0 = solver.system().particles;
    const double h = solver.smoothing_length();
    ASSERT_TRUE(solver.step()) << solver.failure();
    const auto& p1 = solver.system().particles;
    const double half = 0.5 * dt;
    const double vxi = p0.vx[0] + half * p0.ax[0], vyi = p0.vy[0] + half * p0.ay[0];
    const double vxj = p0.vx[1] + half * p0.ax[1], vyj = p0.vy[1] + half * p0.ay[1];
    const double rx = p1.x[0] - p1.x[1], ry = p1.y[0] - p1.y[1], r = std::hypot(rx, ry);
    const double F = cubic_f(r, h);
    const double dvx = vxj - vxi, dvy = vyj - vyi;  // v_j − v_i
    const auto f_of = [&](double k, double c) {
      const double div = std::abs(k * F * (dvx * rx + dvy * ry));
      const double curl = std::abs(k * F * (dvy * rx - dvx * ry));
      return div / (div + curl + 1e-4 * c / h);
    };
    const double fi = balsara ? f_of(p0.mass[1] / p0.rho[0], p0.sound_speed[0]) : 1.0;
    const double fj = balsara ? f_of(p0.mass[0] / p0.rho[1], p0.sound_speed[1]) : 1.0;
    const double vr = -(dvx * rx + dvy * ry);  // v_ij · r_ij
    ASSERT_LT(vr, 0.0);
    const double mu = h * vr / (r * r + 0.01 * h * h);
    const double c_bar = 0.5 * (p1.sound_speed[0] + p1.sound_speed[1]);
    const double rho_bar = 0.5 * (p1.rho[0] + p1.rho[1]);
    const double pi0 = (-1.0 * c_bar * mu + 2.0 * mu * mu) / rho_bar;  // α = 1, β = 2
    const double base = 0.5 * F * vr * dt * p0.mass[0] * p0.mass[1] * pi0;  // m_i m_j Δt ½ Π₀ F vr
    const double expected_i = 0.5 * (fi + fj) * base, expected_j = expected_i;
    std::cout << "two particles, Balsara " << (balsara ? "on" : "off") << ": f_i " << fi
              << ", f_j " << fj << "; viscous work " << p1.viscous_work[0] << ", "
              << p1.viscous_work[1] << " J/m, by hand " << expected_i << "\n";
    EXPECT_NEAR(p1.viscous_work[0], expected_i, 1e-10 * expected_i);
    EXPECT_NEAR(p1.viscous_work[1], expected_j, 1e-10 * expected_j);
    if (balsara) {
      EXPECT_GT(std::abs(fi * base - expected_i), 1e3 * 1e-10 * expected_i);
      EXPECT_GT(std::abs(fj * base - expected_j), 1e3 * 1e-10 * expected_j);
    }
  }
}

// An impact-like flow: the seed case (780 m/s; substrate 3 D × 1.5 D) at
// resolution 8 for the first 12 ns (contact from 0.3 ns). 0 ≤ f ≤ 1, so in the
// same flow the switch can only lower the viscous heating; the two flows
// diverge, so this is a plausibility bound, not an identity: asserted
// on < 0.95 off (measured 0.77: the jetting, shear-dominated flow at the
// contact edge loses a quarter of its viscous heating; a switch that does
// nothing gives exactly 1) and on > 0.5 off (the compressive front keeps its
// viscosity, f ≈ 1 there). Viscous work here includes the artificial stress.
TEST(SphBalsara, ImpactViscousHeatingNotIncreased) {
  auto c = cs::deck::load_case(std::filesystem::path(CS_SOURCE_DIR) /
                               "benchmarks/cases/al_on_al_seed.toml");
  c.substrate.width = 3.0 * c.particle.diameter;
  c.substrate.depth = 1.5 * c.particle.diameter;
  double heat[2] = {0.0, 0.0}, e0 = 0.0;
  for (int k = 0; k < 2; ++k) {
    SphOptions o;
    o.av_balsara = k == 1;
    auto setup = build_impact(c, o, 780.0, 8, false);
    Solver s(std::move(setup.system), o, setup.contact, setup.domain);
    e0 = s.energy().kinetic;
    while (s.time() < 12e-9) ASSERT_TRUE(s.step()) << s.failure();
    heat[k] = s.energy().viscous;
  }
  std::cout << "impact: viscous heating off " << heat[0] / e0 << ", on " << heat[1] / e0
            << " of the impact energy (on/off " << heat[1] / heat[0] << ")\n";
  EXPECT_GT(heat[0], 0.0);
  EXPECT_LT(heat[1], 0.95 * heat[0]);
  EXPECT_GT(heat[1], 0.5 * heat[0]);
}


}  // namespace
