// Radial return of the shared material update: the returned state lies on the
// rate- and temperature-dependent yield surface, the plastic strain increment
// is consistent with the stress drop, elastic steps stay elastic, and
// incremental uniaxial-strain loading matches an independent one-shot solution.
#include "cs/mat/material_library.hpp"
#include "cs/mat/material_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cs::mat;

namespace {

PointIncrement shear_increment(double amount, double dt, double rho) {
  PointIncrement inc;
  inc.dD << 0.4 * amount, amount, 0.0, amount, -0.1 * amount, 0.0, 0.0, 0.0, -0.3 * amount;
  inc.dt = dt;
  inc.rho = rho;
  return inc;
}

}  // namespace

TEST(RadialReturn, ReturnedStressLiesOnYieldSurface) {
  const MaterialModel model(find_material("aluminium-seed"));
  const double G = model.params().shear_modulus;
  struct Case { double eqps, T, amount, dt; };
  // From first yield (εp = 0, unbounded dσY/dεp) to hot, heavily strained states.
  for (const Case c : {Case{0.0, 300.0, 5e-3, 1e-9}, Case{0.05, 400.0, 2e-2, 1e-10},
                       Case{0.8, 700.0, 1e-1, 1e-9}, Case{2.5, 880.0, 3e-2, 1e-11}}) {
    PointState st = model.initial_state(c.T);
    st.eqps = c.eqps;
    const PointIncrement inc = shear_increment(c.amount, c.dt, 2710.0);
    const Mat3 s_trial = st.s + 2.0 * G * deviator(inc.dD);
    const double q_trial = von_mises(s_trial);
    const double T_before = st.T;
    model.update(inc, st);
    const double d_eqps = st.eqps - c.eqps;
    ASSERT_GT(d_eqps, 0.0);
    const double sigma_y = model.flow().yield_stress(st.eqps, d_eqps / c.dt, T_before);
    EXPECT_NEAR(von_mises(st.s), sigma_y, 1e-10 * sigma_y) << "eqps0 " << c.eqps;
    // Consistency: q_trial − q = 3G Δεp (radial return along the trial direction).
    EXPECT_NEAR((q_trial - von_mises(st.s)) / (3.0 * G), d_eqps, 1e-10 * d_eqps);
    // The direction of s is the trial direction.
    EXPECT_LT((st.s / von_mises(st.s) - s_trial / q_trial).norm(), 1e-12);
  }
}

TEST(RadialReturn, NewtonConvergesInFewIterations) {
  const auto& m = find_material("aluminium-seed");
  const JohnsonCookFlow flow(m.jc, m.T_ref, m.T_melt);
  const ReturnMapping rm = flow.radial_return(2.0e9, m.shear_modulus, 0.0, 1e-9, 300.0);
  EXPECT_LT(rm.iterations, 40);
  EXPECT_NEAR(2.0e9 - 3.0 * m.shear_modulus * rm.delta_eqps, rm.yield_stress, 1e-12 * 2.0e9);
}

TEST(RadialReturn, ElasticStepStaysElastic) {
  const MaterialModel model(find_material("aluminium-seed"));
  PointState st = model.initial_state(300.0);
  const PointIncrement inc = shear_increment(1e-4, 1e-9, 2710.0);  // q ≈ 2G·1e-4·… ≪ A
  model.update(inc, st);
  EXPECT_EQ(st.eqps, 0.0);
  EXPECT_EQ(st.damage, 0.0);
  EXPECT_DOUBLE_EQ(st.T, 300.0);
  const Mat3 expected = 2.0 * model.params().shear_modulus * deviator(inc.dD);
  EXPECT_LT((st.s - expected).norm(), 1e-9 * expected.norm());
}

TEST(RadialReturn, UniaxialStrainMatchesOneShotSolution) {
  // Rate-independent, isothermal JC (C = 0, β = 0): the loading is
  // proportional, so incremental radial return must reproduce the total-strain
  // solution σY(εp) + 3G εp = 2G|ε| exactly, whatever the step count.
  MaterialParams m = find_material("aluminium-seed");
  m.jc.C = 0.0;
  m.taylor_quinney = 0.0;
  const MaterialModel model(m);
  const double G = m.shear_modulus;
  const double eps_total = -0.05;  // 5 % uniaxial compression
  const int steps = 500;
  PointState st = model.initial_state(300.0);
  double eps = 0.0;
  for (int i = 0; i < steps; ++i) {
    PointIncrement inc;
    const double de = eps_total / steps;
    inc.dD(0, 0) = de;
    inc.dt = 1e-9;
    eps += de;
    inc.rho = m.rho0 * std::exp(-eps);  // ρ = ρ0/J, J = exp(ε)
    model.update(inc, st);
  }
  // Independent scalar solution by bisection on εp.
  const JohnsonCookFlow& flow = model.flow();
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (flow.yield_stress(mid, 0.0, 300.0) + 3.0 * G * mid > 2.0 * G * std::abs(eps) ? hi : lo) = mid;
  }
  const double eqps_exact = 0.5 * (lo + hi);
  const double q_exact = flow.yield_stress(eqps_exact, 0.0, 300.0);
  EXPECT_NEAR(st.eqps, eqps_exact, 1e-9 * eqps_exact);
  // Compression: s_xx = −2q/3, s_yy = s_zz = +q/3.
  EXPECT_NEAR(st.s(0, 0), -2.0 / 3.0 * q_exact, 1e-8 * q_exact);
  EXPECT_NEAR(st.s(1, 1), q_exact / 3.0, 1e-8 * q_exact);
  EXPECT_NEAR(st.s(2, 2), q_exact / 3.0, 1e-8 * q_exact);
}

TEST(RadialReturn, AdiabaticHeatingFromPlasticWork) {
  // ΔT = β σY Δεp / (ρ c_p) for one plastic step (Taylor–Quinney, β = 0.9).
  const MaterialModel model(find_material("aluminium-seed"));
  PointState st = model.initial_state(300.0);
  const PointIncrement inc = shear_increment(2e-2, 1e-9, 2710.0);
  const PointResponse r = model.update(inc, st);
  const double sigma_y = von_mises(st.s);
  EXPECT_NEAR(r.plastic_work, sigma_y * st.eqps / 2710.0, 1e-12 * r.plastic_work);
  EXPECT_NEAR(st.T - 300.0, 0.9 * r.plastic_work / 904.0, 1e-9);
}

TEST(RadialReturn, MoltenPointHasNoDeviatoricStress) {
  const MaterialModel model(find_material("aluminium-seed"));
  PointState st = model.initial_state(300.0);
  st.T = 920.0;
  const PointResponse r = model.update(shear_increment(1e-2, 1e-9, 2710.0), st);
  EXPECT_EQ(st.s.norm(), 0.0);
  EXPECT_NEAR(r.sigma(0, 1), 0.0, 1e-6);
}
