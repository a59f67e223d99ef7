// xsph_epsilon: x_i drifts with v_i + ε Σ_j (m_j/ρ̄_ij)(v_j − v_i) W_ij (Monaghan 1989),
// against rigid motion, a three-particle hand computation and conservation.
// Where a test says "would fail if …", the alternative is checked to lie far
// outside the tolerance.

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
// XSPH
// ---------------------------------------------------------------------------

// A block translating rigidly: v_j − v_i = 0 exactly, so the XSPH term is
// exactly zero and 20 steps with ε = 0.5 give bitwise the positions of ε = 0;
// each particle moved t v (to 1e-12 of the displacement: round-off of 20
// additions). A form without the (v_j − v_i) difference, ε Σ (m_j/ρ̄) W v_j,
// would move it by (1 + ε·0.99995) t v: 50 % off.
TEST(SphXsph, RigidTranslationUnchanged) {
  const int n = 12;
  const double vx = 300.0, vy = -200.0;
  const VelocityField v = [=](double, double) { return std::array<double, 2>{vx, vy}; };
  SphOptions on, off;
  on.xsph_epsilon = 0.5;
  Solver a(block(n, kDx, v), on, ContactSetup{}, kBox);
  Solver b(block(n, kDx, v), off, ContactSetup{}, kBox);
  for (int k = 0; k < 20; ++k) {
    ASSERT_TRUE(a.step()) << a.failure();
    ASSERT_TRUE(b.step()) << b.failure();
  }
  const auto& pa = a.system().particles;
  const auto& pb = b.system().particles;
  const double t = a.time(), disp = t * std::hypot(vx, vy);
  double max_err = 0.0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa.x[i], pb.x[i]) << i;
    ASSERT_EQ(pa.y[i], pb.y[i]) << i;
    ASSERT_EQ(pa.vx[i], vx);
    ASSERT_EQ(pa.vy[i], vy);
    max_err = std::max(max_err, std::hypot(pa.x[i] - pa.x0[i] - vx * t, pa.y[i] - pa.y0[i] - vy * t));
  }
  std::cout << "rigid translation with XSPH: displacement " << disp << " m, error " << max_err
            << " m\n";
  EXPECT_LT(max_err, 1e-12 * disp);
}

// Three particles of unequal mass (areas 1, 0.8, 1.3 dx²) and density (ρ0 ×
// 1, 1.02, 0.97), all pairs within 2h, artificial viscosity and stress off,
// ε = 0.5, fixed Δt = 1e-10 s. By hand (Monaghan 1989, as in solver.hpp):
//   v½_i = v_i + ½Δt a_i  (a_i: the constructor's accelerations, from the pressures)
//   Δx_i = Δt (v½_i + ε Σ_j m_j/(½(ρ_i + ρ_j)) W_ij (v½_j − v½_i))
// Asserted: the solver's displacement equals it to 1e-9 of the XSPH part
// (round-off of x¹ − x⁰ with |x| ~ 1e-6 m: ~1e-22 m vs an XSPH part ~1e-10 m);
// the XSPH part is the difference to the same step with ε = 0; velocities
// carry no XSPH term: v¹ = v½ + ½Δt a¹ bitwise. The variants m_i for m_j, ρ_i
// for ρ̄_ij, and ε = 0 are each checked to lie > 1000 tolerances away.
TEST(SphXsph, ThreeParticleCorrectionByHand) {
  const double eps = 0.5, dt = 1e-10;
  const std::array<double, 3> x{0.0, 1.1 * kDx, 0.4 * kDx}, y{0.0, 0.3 * kDx, 1.5 * kDx};
  const std::array<double, 3> vx{10.0, -5.0, 3.0}, vy{0.0, 20.0, -7.0};
  const std::array<double, 3> area{1.0, 0.8, 1.3}, dens{1.0, 1.02, 0.97};
  const auto make = [&] {
    ParticleSystem s(kDx);
    s.add_body("three", elastic_al(), 300.0);
    for (int i = 0; i < 3; ++i) s.add_particle(x[i], y[i], vx[i], vy[i], Constraint::free, area[i] * kDx * kDx);
    for (int i = 0; i < 3; ++i) s.particles.rho[i] = dens[i] * rho0();
    return s;
  };
  SphOptions o;
  o.artificial_viscosity = false;
  o.artificial_stress = false;
  o.fixed_time_step = dt;
  SphOptions o_off = o;
  o.xsph_epsilon = eps;
  Solver s(make(), o, ContactSetup{}, kBox);
  Solver s_off(make(), o_off, ContactSetup{}, kBox);
  const ParticleData p0 = s.system().particles;  // after the constructor: ρ, a⁰
  const double h = s.smoothing_length();

  std::array<double, 3> vhx{}, vhy{};
  const double half = 0.5 * dt;
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(p0.rho[i], dens[i] * rho0());
    vhx[i] = p0.vx[i] + half * p0.ax[i];
    vhy[i] = p0.vy[i] + half * p0.ay[i];
  }
  // XSPH velocity with weights m_j/ρ̄ (expected) and two wrong variants.
  const auto xsph = [&](int i, int variant) {
    std::array<double, 2> c{0.0, 0.0};
    for (int j = 0; j < 3; ++j) {
      if (j == i) continue;
      const double r = std::hypot(p0.x[i] - p0.x[j], p0.y[i] - p0.y[j]);
      EXPECT_LT(r, 2.0 * h);
      const double m = variant == 1 ? p0.mass[i] : p0.mass[j];
      const double rho = variant == 2 ? p0.rho[i] : 0.5 * (p0.rho[i] + p0.rho[j]);
      const double w = m / rho * cubic_w(r, h);
      c[0] += eps * w * (vhx[j] - vhx[i]);
      c[1] += eps * w * (vhy[j] - vhy[i]);
    }
    return c;
  };
  ASSERT_TRUE(s.step()) << s.failure();
  ASSERT_TRUE(s_off.step()) << s_off.failure();
  const auto& p = s.system().particles;
  const auto& q = s_off.system().particles;
  for (int i = 0; i < 3; ++i) {
    const auto c = xsph(i, 0), c_m = xsph(i, 1), c_rho = xsph(i, 2);
    const double tol = 1e-9 * dt * std::hypot(c[0], c[1]);
    const double dx = p.x[i] - p0.x[i], dy = p.y[i] - p0.y[i];
    std::cout << "particle " << i << ": XSPH velocity (" << c[0] << ", " << c[1]
              << ") m/s; solver (" << (dx / dt - vhx[i]) << ", " << (dy / dt - vhy[i])
              << ") m/s\n";
    EXPECT_NEAR(dx, dt * (vhx[i] + c[0]), tol);
    EXPECT_NEAR(dy, dt * (vhy[i] + c[1]), tol);
    // The XSPH part is what separates ε = 0.5 from ε = 0 (same v½: a⁰ does not depend on ε).
    EXPECT_NEAR(p.x[i] - q.x[i], dt * c[0], tol);
    EXPECT_NEAR(p.y[i] - q.y[i], dt * c[1], tol);
    // The assertions bite: wrong masses, wrong density or no XSPH are far off.
    EXPECT_GT(dt * std::hypot(c_m[0] - c[0], c_m[1] - c[1]), 1e3 * tol);
    EXPECT_GT(dt * std::hypot(c_rho[0] - c[0], c_rho[1] - c[1]), 1e3 * tol);
    EXPECT_GT(dt * std::hypot(c[0], c[1]), 1e3 * tol);
    // XSPH moves positions only: the closing kick starts from v½ (to 4 ulps:
    // the solver may fuse the multiply-add, -march=native).
    EXPECT_DOUBLE_EQ(p.vx[i], vhx[i] + half * p.ax[i]);
    EXPECT_DOUBLE_EQ(p.vy[i], vhy[i] + half * p.ay[i]);
  }
}

// XSPH's correction is antisymmetric under m_i × (weight m_j/ρ̄_ij W_ij,
// symmetric), so Σ_i m_i δv_i = 0: it changes no velocity and moves the centre
// of mass by exactly t P/M, P the (conserved) momentum. A 12 × 12 block with
// masses varying ±20 %, densities ±1 % and a sheared, perturbed velocity field,
// all default terms on (viscosity, artificial stress), ε = 0.5, 30 CFL steps.
// Asserted: momentum drift < 1e-12 of Σ m|v|, centre-of-mass displacement
// equal to t P/M within 1e-9 of the mean XSPH displacement of a particle (measured
// against an ε = 0 run, which must be > 1e-3 dx away, so XSPH acted). A weight with
// ρ_j in place of ρ̄_ij (not symmetric) would shift the centre of mass in the
// first step alone by more than 1000× that tolerance (computed below).
TEST(SphXsph, MomentumAndCentreOfMassUnaffected) {
  const int n = 12;
  const double eps = 0.5;
  const auto make = [&] {
    ParticleSystem s(kDx);
    s.add_body("block", elastic_al(), 300.0);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = (i - 0.5 * (n - 1)) * kDx, y = (j - 0.5 * (n - 1)) * kDx;
        const double vx = 2e7 * y + 30.0 * std::sin(1.7 * i + 0.9 * j);
        const double vy = 20.0 + 10.0 * std::cos(0.7 * i - 1.3 * j);
        s.add_particle(x, y, vx, vy, Constraint::free,
                       kDx * kDx * (1.0 + 0.2 * std::sin(2.3 * i + 1.1 * j)));
      }
    for (std::size_t k = 0; k < s.size(); ++k)
      s.particles.rho[k] = rho0() * (1.0 + 0.01 * std::cos(0.37 * static_cast<double>(k)));
    return s;
  };
  SphOptions on, off;
  on.xsph_epsilon = eps;
  Solver a(make(), on, ContactSetup{}, kBox);
  Solver b(make(), off, ContactSetup{}, kBox);
  const auto& p = a.system().particles;
  double mass = 0.0, mv = 0.0, cx0 = 0.0, cy0 = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mass += p.mass[i];
    mv += p.mass[i] * std::hypot(p.vx[i], p.vy[i]);
    cx0 += p.mass[i] * p.x[i];
    cy0 += p.mass[i] * p.y[i];
  }
  cx0 /= mass;
  cy0 /= mass;
  const auto P0 = a.momentum();

  // First-step centre-of-mass shift of the non-symmetric variant (weights m_j/ρ_j).
  const double h = a.smoothing_length(), dt0 = a.dt();
  double shift_x = 0.0, shift_y = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j) {
      const double w = cubic_w(std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]), h);
      if (i == j || w == 0.0) continue;
      const double vhx_i = p.vx[i] + 0.5 * dt0 * p.ax[i], vhx_j = p.vx[j] + 0.5 * dt0 * p.ax[j];
      const double vhy_i = p.vy[i] + 0.5 * dt0 * p.ay[i], vhy_j = p.vy[j] + 0.5 * dt0 * p.ay[j];
      const double c = p.mass[i] * eps * p.mass[j] / p.rho[j] * w;
      shift_x += dt0 * c * (vhx_j - vhx_i) / mass;
      shift_y += dt0 * c * (vhy_j - vhy_i) / mass;
    }

  for (int k = 0; k < 30; ++k) {
    ASSERT_TRUE(a.step()) << a.failure();
    ASSERT_TRUE(b.step()) << b.failure();
  }
  double cx = 0.0, cy = 0.0, xsph_disp = 0.0;
  const auto& q = b.system().particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    cx += p.mass[i] * p.x[i];
    cy += p.mass[i] * p.y[i];
    xsph_disp += std::hypot(p.x[i] - q.x[i], p.y[i] - q.y[i]) / static_cast<double>(p.size());
  }
  cx /= mass;
  cy /= mass;
  const auto P = a.momentum();
  const double t = a.time();
  const double com_err = std::hypot(cx - cx0 - t * P0[0] / mass, cy - cy0 - t * P0[1] / mass);
  const double tol = 1e-9 * xsph_disp;
  std::cout << "XSPH block: momentum drift " << std::hypot(P[0] - P0[0], P[1] - P0[1]) / mv
            << " of sum m|v|; mean XSPH displacement " << xsph_disp << " m; centre-of-mass error "
            << com_err << " m; rho_j-weight variant would shift it by "
            << std::hypot(shift_x, shift_y) << " m in step 1\n";
  EXPECT_LT(std::hypot(P[0] - P0[0], P[1] - P0[1]), 1e-12 * mv);
  EXPECT_GT(xsph_disp, 1e-3 * kDx);
  EXPECT_LT(com_err, tol);
  EXPECT_GT(std::hypot(shift_x, shift_y), 1e3 * tol);
}


}  // namespace
