// Heat conduction of the FEM reference (fem_reference/src/heat_conduction.cpp)
// against the analytic decay of the slowest mode of an insulated body,
// ρ c ∂T/∂t = k ∇²T with ∂T/∂n = 0 (the same problems as the SPH's,
// tests/verification/sph_heat_conduction_test.cpp):
//   plane strain, a slab 0 < x < L:   T = T0 + ΔT cos(πx/L) e^{−α(π/L)² t};
//   axisymmetric, a cylinder r < R:   T = T0 + ΔT J0(λr) e^{−αλ² t}, λR = 3.8317.
// Elastic, at rest, Γ0 = 0 (heat makes no pressure); k is 100 × aluminium's,
// so that the conduction limit sets the step. The amplitude is the projection
// of the element-mean T − T0 on the mode, weighted by the element volume
// (× r in axisymmetry); its decay rate is compared at amplitude e⁻¹. On 24
// elements along the mode the lumped Q1 system decays 0.30 % (slab) and
// 0.52 % (cylinder) slow; 1.5 % allows 3 × the larger.
#include "cs/fem/block_problem.hpp"
#include "cs/fem/explicit_solver.hpp"
#include "cs/mat/material_library.hpp"
#include "verification_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

namespace {

using namespace cs;

constexpr double kBesselZero = 3.8317059702075123;  // first zero of J1
constexpr double kT0 = 300.0, kDeltaT = 20.0;

mat::MaterialParams conducting_aluminium() {
  mat::MaterialParams m = mat::find_material("aluminium-seed");
  m.eos.gamma0 = 0.0;
  m.thermal_conductivity *= 100.0;
  return m;
}

struct Decay {
  double rate = 0.0, heat_drift = 0.0, max_speed = 0.0;
  long long steps = 0;
};

Decay measure(bool axisymmetric, double expected_rate, const std::function<double(double, double)>& mode) {
  const double L = 24.0e-6, H = 8.0e-6;
  fem::BlockProblem problem(conducting_aluminium(), kT0);
  problem.elastic()
      .block({0.0, 0.0, L, H, 24, 8, 0, 0.0, 0.0})
      .temperature_field([&](double x, double y) { return kT0 + kDeltaT * mode(x, y); })
      .threads(1);
  if (axisymmetric) problem.axisymmetric();
  fem::ExplicitSolver s(problem);

  auto project = [&](double& amplitude, double& heat) {
    double num = 0.0, den = 0.0;
    heat = 0.0;
    for (std::size_t e = 0; e < s.n_elements(); ++e) {
      const auto c = s.element_centroid(e);
      const double w = axisymmetric ? c[0] : 1.0, phi = mode(c[0], c[1]);
      const double dT = s.element_temperature(e) - kT0;
      num += w * dT * phi;
      den += w * phi * phi;
    }
    amplitude = num / den;
    heat = s.energies().internal;
  };
  double a0 = 0.0, h0 = 0.0;
  project(a0, h0);
  // Σ m e_int starts at 0 (the states are set at their temperatures): the
  // drift is measured against the heat of the amplitude, c_p ΔT × the mass.
  const double scale = conducting_aluminium().specific_heat * kDeltaT * s.body_mass(0);
  Decay d;
  while (s.time() < 1.0 / expected_rate) {
    if (!s.step()) {
      ADD_FAILURE() << s.failure();
      return d;
    }
    for (std::size_t n = 0; n < s.n_nodes(); ++n) {
      const auto v = s.node_velocity(n);
      d.max_speed = std::max(d.max_speed, std::hypot(v[0], v[1]));
    }
  }
  double a = 0.0, h = 0.0;
  project(a, h);
  d.rate = -std::log(a / a0) / s.time();
  d.heat_drift = std::abs(h - h0) / scale;
  d.steps = s.n_steps();
  return d;
}

void check(const char* name, const Decay& d, double expected, double tolerance, const char* source) {
  std::printf("%s: rate %.5g 1/s, analytic %.5g, error %.2f %%, %lld steps, heat drift %.2g, "
              "max speed %.2g m/s\n",
              name, d.rate, expected, 100.0 * (d.rate / expected - 1.0), d.steps, d.heat_drift,
              d.max_speed);
  EXPECT_GT(d.steps, 100);
  EXPECT_LT(d.max_speed, 1e-6);  // at rest: round-off only (4e-11 m/s)
  cs::test::expect_verified(name, "decay rate of the slowest insulated mode [1/s]", d.rate,
                            expected, tolerance, source);
  // Σ_a Q_a = 0 element by element: Σ m e_int is conserved to round-off.
  cs::test::expect_bounded(std::string(name) + "_heat", "drift of sum m e_int / its value",
                           d.heat_drift, 1e-12, "sum of grad N_a = 0: exact zero");
}

TEST(FemHeatConduction, CosineModeOfAnInsulatedSlabDecaysAtTheAnalyticRate) {
  const double L = 24.0e-6;
  const double expected = conducting_aluminium().thermal_diffusivity() * (M_PI / L) * (M_PI / L);
  const Decay d = measure(false, expected, [&](double x, double) { return std::cos(M_PI * x / L); });
  check("fem_conduction_slab", d, expected, 1.5e-2, "alpha (pi/L)^2, insulated slab");
}

TEST(FemHeatConduction, BesselModeOfAnInsulatedCylinderDecaysAtTheAnalyticRate) {
  const double R = 24.0e-6, lambda = kBesselZero / R;
  const double expected = conducting_aluminium().thermal_diffusivity() * lambda * lambda;
  const Decay d = measure(true, expected,
                          [&](double r, double) { return std::cyl_bessel_j(0.0, lambda * r); });
  check("fem_conduction_cylinder", d, expected, 1.5e-2,
        "alpha lambda^2, lambda R = 3.8317, insulated cylinder");
}

}  // namespace
