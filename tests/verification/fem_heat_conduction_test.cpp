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
// elements along the mode (48 subcells) the subcell two-point flux decays
// 0.011 % (slab) and 0.031 % (cylinder) fast, at 0.95 of its step limit;
// 0.1 % allows 3 × the larger.
#include "cs/fem/block_problem.hpp"
#include "cs/fem/explicit_solver.hpp"
#include "cs/mat/material_library.hpp"
#include "verification_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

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
      .heat_conduction()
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
  std::printf("%s: rate %.5g 1/s, analytic %.5g, error %.3f %%, %lld steps, heat drift %.2g, "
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
  check("fem_conduction_slab", d, expected, 1e-3, "alpha (pi/L)^2, insulated slab");
}

TEST(FemHeatConduction, BesselModeOfAnInsulatedCylinderDecaysAtTheAnalyticRate) {
  const double R = 24.0e-6, lambda = kBesselZero / R;
  const double expected = conducting_aluminium().thermal_diffusivity() * lambda * lambda;
  const Decay d = measure(true, expected,
                          [&](double r, double) { return std::cyl_bessel_j(0.0, lambda * r); });
  check("fem_conduction_cylinder", d, expected, 1e-3,
        "alpha lambda^2, lambda R = 3.8317, insulated cylinder");
}

// A single hot Gauss point (+100 K) of an 8 × 8 block spreads over the block:
// after three e-folding times of its slowest mode every point is within
// 0.05 K of the mean (0.0064 K achieved), and the heat is conserved. A
// Galerkin flux on the nodal projection of the points, the first version,
// passed such a point by: it kept 3.4 K of its 100 K (heat_conduction.cpp).
struct Spread {
  double initial = 0.0, final = 0.0, heat_drift = 0.0;
};

Spread spread_of(bool axisymmetric, const std::function<double(double, double)>& T, double t_end) {
  fem::BlockProblem problem(conducting_aluminium(), kT0);
  problem.elastic().heat_conduction().block({0.0, 0.0, 8e-6, 8e-6, 8, 8, 0, 0.0, 0.0})
      .temperature_field(T).threads(1);
  if (axisymmetric) problem.axisymmetric();
  fem::ExplicitSolver s(problem);
  auto deviation = [&] {
    const auto points = s.material_points();  // T: the maximum over each node's points
    double mean = 0.0;
    for (std::size_t e = 0; e < s.n_elements(); ++e) mean += s.element_temperature(e);
    mean /= static_cast<double>(s.n_elements());
    double dev = 0.0;
    for (double Tp : points.temperature) dev = std::max(dev, std::abs(Tp - mean));
    return dev;
  };
  Spread r;
  r.initial = deviation();
  const double e0 = s.energies().internal;
  while (s.time() < t_end) {
    if (!s.step()) {
      ADD_FAILURE() << s.failure();
      return r;
    }
  }
  r.final = deviation();
  r.heat_drift = std::abs(s.energies().internal - e0);
  return r;
}

TEST(FemHeatConduction, HotGaussPointSpreadsOverTheBlock) {
  const double L = 8e-6, alpha = conducting_aluminium().thermal_diffusivity();
  const double t_end = 3.0 * L * L / (M_PI * M_PI * alpha);
  const double xq = 3.5e-6 + 0.5e-6 / std::sqrt(3.0);  // the Gauss point nearest node (4, 4) µm
  const Spread r = spread_of(false, [&](double x, double y) {
    return std::hypot(x - xq, y - xq) < 0.1e-6 ? kT0 + 100.0 : kT0;
  }, t_end);
  std::printf("hot Gauss point: max deviation %.3g K -> %.3g K\n", r.initial, r.final);
  EXPECT_GT(r.initial, 99.0);
  EXPECT_LT(r.final, 0.05);
  const double point_heat = conducting_aluminium().specific_heat * 100.0 *
                            conducting_aluminium().rho0 * L * L / 256.0;
  EXPECT_LT(r.heat_drift, 1e-12 * point_heat);
}

// Stability at 0.95 of the step limit: point noise of ±10 K, in plane strain
// and next to the axis, decays (to 3 % of it over one e-folding time of the
// block's slowest mode) instead of growing.
TEST(FemHeatConduction, PointNoiseDecaysAtTheStepLimit) {
  const double L = 8e-6, alpha = conducting_aluminium().thermal_diffusivity();
  for (bool axi : {false, true}) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> noise(-10.0, 10.0);
    const Spread r = spread_of(axi, [&](double, double) { return kT0 + noise(random); },
                               L * L / (M_PI * M_PI * alpha));
    std::printf("noise (%s): max deviation %.3g K -> %.3g K\n", axi ? "RZ" : "plane", r.initial,
                r.final);
    EXPECT_GT(r.initial, 5.0);
    EXPECT_LT(r.final, 0.1 * r.initial);
  }
}

}  // namespace
