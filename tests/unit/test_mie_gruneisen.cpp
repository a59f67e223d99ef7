// Mie–Grüneisen EOS (seed Eqs. 7–9): Hugoniot pressures of DESIGN.md, sound
// speed at the reference state, the tension branch and thermodynamic
// consistency of the sound speed.
#include "cs/mat/hugoniot.hpp"
#include "cs/mat/material_library.hpp"
#include "cs/mat/mie_gruneisen.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cs::mat;

TEST(MieGruneisen, SymmetricImpactPressuresMatchDesignTable) {
  // DESIGN.md "Reference numbers": P = ρ0 (c + S up) up, up = v/2.
  const auto& m = find_material("aluminium-seed");
  const double v[] = {500, 650, 700, 780, 900, 1000};
  const double P_GPa[] = {3.88, 5.13, 5.55, 6.24, 7.30, 8.21};
  for (int i = 0; i < 6; ++i) {
    const ShockState s = symmetric_impact_shock(m, v[i]);
    EXPECT_NEAR(s.pressure * 1e-9, P_GPa[i], 0.005 * P_GPa[i]) << v[i] << " m/s";
    EXPECT_DOUBLE_EQ(s.particle_velocity, 0.5 * v[i]);
    // The cubic EOS fit is the Taylor expansion of the linear Us–up Hugoniot:
    // the shock speed it implies stays within 0.5 % of c + S up.
    EXPECT_NEAR(s.shock_velocity, m.eos.c0 + m.eos.S * 0.5 * v[i], 0.005 * s.shock_velocity);
  }
}

TEST(MieGruneisen, SoundSpeedAtReferenceStateIsC0) {
  const auto& m = find_material("aluminium-seed");
  const MieGruneisen eos(m.eos, m.rho0);
  EXPECT_NEAR(std::sqrt(eos.bulk_sound_speed_sq(m.rho0, 0.0)), 5386.0, 1e-9);
  EXPECT_DOUBLE_EQ(eos.pressure(m.rho0, 0.0), 0.0);
}

TEST(MieGruneisen, TensionBranchIsLinear) {
  const auto& m = find_material("aluminium-seed");
  const MieGruneisen eos(m.eos, m.rho0);
  const double eta = -0.01, a0 = m.rho0 * m.eos.c0 * m.eos.c0;
  EXPECT_NEAR(eos.hugoniot_pressure(eta), a0 * eta, 1e-6);
  EXPECT_NEAR(eos.pressure(m.rho0 * (1 + eta), 0.0), (1.0 - 0.5 * 1.97 * eta) * a0 * eta, 1e-3);
  EXPECT_LT(eos.pressure(m.rho0 * (1 + eta), 0.0), 0.0);
}

TEST(MieGruneisen, CompressionBranchCoefficients) {
  // b0 = a0 (2S − 1), c0 = a0 (3S² − 4S + 1) (seed Eq. 9).
  const auto& m = find_material("aluminium-seed");
  const MieGruneisen eos(m.eos, m.rho0);
  const double a0 = m.rho0 * m.eos.c0 * m.eos.c0, S = m.eos.S, eta = 0.07;
  const double expected = a0 * eta + a0 * (2 * S - 1) * eta * eta + a0 * (3 * S * S - 4 * S + 1) * eta * eta * eta;
  EXPECT_NEAR(eos.hugoniot_pressure(eta), expected, 1e-9 * expected);
}

TEST(MieGruneisen, SoundSpeedIsTheIsentropicSlope) {
  // c² = dp/dρ along an isentrope de = p dρ/ρ², checked by a central
  // difference of a finely integrated isentrope around a compressed state.
  const auto& m = find_material("aluminium-seed");
  const MieGruneisen eos(m.eos, m.rho0);
  const double rho1 = 1.06 * m.rho0, e1 = 2.0e5;
  auto isentrope_p = [&](double rho_target) {
    double rho = rho1, e = e1;
    const int n = 2000;
    const double h = (rho_target - rho1) / n;
    for (int i = 0; i < n; ++i) {  // RK2 on de/dρ = p(ρ, e)/ρ²
      const double k1 = eos.pressure(rho, e) / (rho * rho);
      const double k2 = eos.pressure(rho + 0.5 * h, e + 0.5 * h * k1) / ((rho + 0.5 * h) * (rho + 0.5 * h));
      e += h * k2;
      rho += h;
    }
    return eos.pressure(rho, e);
  };
  const double d = 1e-4 * m.rho0;
  const double slope = (isentrope_p(rho1 + d) - isentrope_p(rho1 - d)) / (2 * d);
  EXPECT_NEAR(eos.bulk_sound_speed_sq(rho1, e1), slope, 1e-6 * slope);
}

TEST(MieGruneisen, LinearUsUpReference) {
  const ShockState s = linear_us_up_shock(find_material("aluminium-seed"), 1000.0);
  EXPECT_NEAR(s.pressure, 2710.0 * (5386.0 + 1.339 * 500.0) * 500.0, 1.0);
}
