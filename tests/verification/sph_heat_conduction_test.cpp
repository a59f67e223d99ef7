// Heat conduction (sph/src/heat_conduction.cpp) against the analytic decay of
// the slowest mode of an insulated body, ρ c ∂T/∂t = k ∇²T with ∂T/∂n = 0:
//   plane strain, a slab 0 < x < L:   T = T0 + ΔT cos(πx/L) e^{−α(π/L)² t};
//   axisymmetric, a cylinder r < R:   T = T0 + ΔT J0(λr) e^{−αλ² t},
//                                     λR = j'_{0,1} = 3.8317 (J1(λR) = 0).
// The body is at rest and stress-free, elastic, with Γ0 = 0 so that heat
// makes no pressure: only conduction moves T. k is 100 × aluminium's, so
// that the conduction limit ζ ρ c h²/k sets the step (stability at the
// limit) and a mode decays in a few hundred steps. The amplitude is the mass-
// weighted projection of T − T0 on the mode (the weight r of the Bessel
// orthogonality comes with the ring masses); its decay rate is compared at
// t = 1/rate (amplitude e⁻¹).
#include "cs/mat/material_library.hpp"
#include "cs/sph/lattice.hpp"
#include "cs/sph/solver.hpp"
#include "verification_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>

namespace {

using namespace cs;
using namespace cs::sph;

constexpr double kBesselZero = 3.8317059702075123;  // first zero of J1
constexpr double kT0 = 300.0, kDeltaT = 20.0;

mat::MaterialParams conducting_aluminium() {
  mat::MaterialParams m = mat::find_material("aluminium-seed");
  m.eos.gamma0 = 0.0;               // no thermal pressure: the body stays at rest
  m.thermal_conductivity *= 100.0;  // the conduction limit sets the step
  return m;
}

struct Decay {
  double rate = 0.0;            ///< measured −d ln(amplitude)/dt [1/s]
  double heat_drift = 0.0;      ///< |Σ m (T − T(0))| / Σ m |T(0) − T0|
  double max_speed = 0.0;       ///< [m/s], must stay 0
  long long steps = 0;
};

Decay measure(deck::Geometry geometry, double expected_rate,
              const std::function<double(double, double)>& mode, int nx = 24, int ny = 32,
              bool tensor_correction = false) {
  const double dx = 24.0e-6 / nx;
  mat::ModelOptions mo;
  mo.plasticity = false;
  mo.heat_conduction = true;
  ParticleSystem sys(dx, geometry);
  sys.add_body("block", mat::MaterialModel(conducting_aluminium(), mo), kT0);
  add_rectangle(sys, 0.0, 0.0, nx, ny, 0.0, 0.0);
  auto& p0 = sys.particles;
  for (std::size_t i = 0; i < p0.size(); ++i) p0.state[i].T = kT0 + kDeltaT * mode(p0.x[i], p0.y[i]);
  SphOptions options;
  options.conduction_tensor_correction = tensor_correction;
  Solver s(std::move(sys), options, ContactSetup{}, DomainBox{-1e-3, 1e-3, -1e-3, 1e-3});
  const auto& p = s.system().particles;

  auto amplitude = [&] {
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double phi = mode(p.x0[i], p.y0[i]);
      num += p.mass[i] * (p.state[i].T - kT0) * phi;
      den += p.mass[i] * phi * phi;
    }
    return num / den;
  };
  auto heat = [&] {
    double h = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) h += p.mass[i] * (p.state[i].T - kT0);
    return h;
  };
  double scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) scale += p.mass[i] * std::abs(p.state[i].T - kT0);
  const double a0 = amplitude(), h0 = heat();
  const double t_end = 1.0 / expected_rate;
  Decay d;
  while (s.time() < t_end) {
    if (!s.step()) {
      ADD_FAILURE() << s.failure();
      return d;
    }
    for (std::size_t i = 0; i < p.size(); ++i)
      d.max_speed = std::max(d.max_speed, std::hypot(p.vx[i], p.vy[i]));
    d.heat_drift = std::max(d.heat_drift, std::abs(heat() - h0) / scale);
  }
  d.rate = -std::log(amplitude() / a0) / s.time();
  d.steps = s.steps();
  return d;
}

// Brookshaw's Laplacian conducts too slowly along a free surface: the kernel
// is cut there and the missing half of the sum is not made up. On 24 spacings
// along the mode the slab's rate errs by about −50 % / (rows across it):
// −12.5, −6.3, −3.2, −1.7 % with 4, 8, 16, 32 rows, and −3.1 % with 16 rows
// at half the spacing (first order in dx at a fixed thickness); the interior
// lattice sum is exact to 0.02 % (η² = 0.01 h²). Here 32 rows: −1.7 % in the
// slab and the cylinder; 2.5 % allows 1.5 × that (the error is systematic,
// and the slab and the cylinder agree to 0.1 %).
// The decay rate against the analytic one, and Σ m e kept to round-off (every
// pair's flows are equal and opposite).
void check(const std::string& name, const Decay& d, double expected, const std::string& quantity,
           const std::string& source, double tolerance = 2.5e-2) {
  std::printf("%s: rate %.5g 1/s, analytic %.5g, error %.2f %%, %lld steps, heat drift %.2g, "
              "max speed %.2g m/s\n",
              name.c_str(), d.rate, expected, 100.0 * (d.rate / expected - 1.0), d.steps,
              d.heat_drift, d.max_speed);
  EXPECT_GT(d.steps, 100);
  EXPECT_EQ(d.max_speed, 0.0);
  cs::test::expect_verified(name, quantity, d.rate, expected, tolerance, source);
  cs::test::expect_bounded(name + "_heat", "heat drift / sum m|T - T0|", d.heat_drift, 1e-12,
                           "antisymmetric pair flows: exact zero");
}

TEST(SphHeatConduction, CosineModeOfAnInsulatedSlabDecaysAtTheAnalyticRate) {
  const double L = 24.0e-6;
  const double expected = conducting_aluminium().thermal_diffusivity() * (M_PI / L) * (M_PI / L);
  const Decay d = measure(deck::Geometry::plane_strain, expected,
                          [&](double x, double) { return std::cos(M_PI * x / L); });
  check("sph_conduction_slab", d, expected, "decay rate of cos(pi x/L) [1/s]",
        "alpha (pi/L)^2, insulated slab");
}

TEST(SphHeatConduction, BesselModeOfAnInsulatedCylinderDecaysAtTheAnalyticRate) {
  const double R = 24.0e-6, lambda = kBesselZero / R;
  const double expected = conducting_aluminium().thermal_diffusivity() * lambda * lambda;
  const Decay d = measure(deck::Geometry::axisymmetric, expected,
                          [&](double r, double) { return std::cyl_bessel_j(0.0, lambda * r); });
  check("sph_conduction_cylinder", d, expected, "decay rate of J0(lambda r) [1/s]",
        "alpha lambda^2, lambda R = 3.8317, insulated cylinder");
}

// The tensor-corrected Laplacian ([sph] conduction_laplacian =
// "tensor_corrected") against the same modes. Its free surfaces conduct at the
// interior's rate: a prototype of the operator (the Rayleigh quotient of the
// cosine mode on the lattice) gives −0.09, −0.03, −0.00 % with 4, 8, 16 rows
// where Brookshaw's gives −12.6, −6.4, −3.3 %, and −0.2 % on a strip two rows
// thick (Brookshaw −25 %). Asserted on the thin slab (4 rows, where
// Brookshaw's −12.5 % is far outside), on the 32-row slab and on the
// cylinder, to 0.5 %: measured +0.03 % (4 rows), +0.11 % (32 rows) and
// +0.06 % (cylinder), against Brookshaw's −12.5, −1.7 and −1.7 %; Σ m e is
// still kept to round-off (pair weights symmetric in i and j).
TEST(SphHeatConduction, TensorCorrectedLaplacianConductsAtTheRateAlongFreeSurfaces) {
  const double L = 24.0e-6;
  const double expected = conducting_aluminium().thermal_diffusivity() * (M_PI / L) * (M_PI / L);
  const auto cosine = [&](double x, double) { return std::cos(M_PI * x / L); };
  check("sph_conduction_slab_4_rows_tensor_corrected",
        measure(deck::Geometry::plane_strain, expected, cosine, 24, 4, true), expected,
        "decay rate of cos(pi x/L), 4 rows [1/s]", "alpha (pi/L)^2, insulated slab", 5e-3);
  check("sph_conduction_slab_tensor_corrected",
        measure(deck::Geometry::plane_strain, expected, cosine, 24, 32, true), expected,
        "decay rate of cos(pi x/L) [1/s]", "alpha (pi/L)^2, insulated slab", 5e-3);
  const double R = 24.0e-6, lambda = kBesselZero / R;
  const double expected_rz = conducting_aluminium().thermal_diffusivity() * lambda * lambda;
  check("sph_conduction_cylinder_tensor_corrected",
        measure(deck::Geometry::axisymmetric, expected_rz,
                [&](double r, double) { return std::cyl_bessel_j(0.0, lambda * r); }, 24, 32, true),
        expected_rz, "decay rate of J0(lambda r) [1/s]",
        "alpha lambda^2, lambda R = 3.8317, insulated cylinder", 5e-3);
}

// Brookshaw's sum on the thin slab, for contrast: −12.5 % (the −50 %/rows
// law above), so the corrected test's 0.5 % has teeth.
TEST(SphHeatConduction, BrookshawLaplacianIsSlowOnAThinSlab) {
  const double L = 24.0e-6;
  const double expected = conducting_aluminium().thermal_diffusivity() * (M_PI / L) * (M_PI / L);
  const Decay d = measure(deck::Geometry::plane_strain, expected,
                          [&](double x, double) { return std::cos(M_PI * x / L); }, 24, 4);
  std::printf("thin slab, Brookshaw: error %.2f %%\n", 100.0 * (d.rate / expected - 1.0));
  EXPECT_NEAR(d.rate / expected - 1.0, -0.125, 0.01);
}

// Stability at the step limit 0.1 ρ c h²/k: particle noise of ±10 K, in
// plane strain and in RZ (the axis reflections), decays (to 1 % of it in 300
// steps) instead of growing.
// With the tensor correction too: its weights (up to 3 at a surface) stiffen
// the operator, and the step limit must still hold.
TEST(SphHeatConduction, ParticleNoiseDecaysAtTheStepLimit) {
  for (bool tensor_correction : {false, true})
  for (auto geometry : {deck::Geometry::plane_strain, deck::Geometry::axisymmetric}) {
    const double dx = 1.0e-6;
    mat::ModelOptions mo;
    mo.plasticity = false;
    mo.heat_conduction = true;
    ParticleSystem sys(dx, geometry);
    sys.add_body("block", mat::MaterialModel(conducting_aluminium(), mo), kT0);
    add_rectangle(sys, 0.0, 0.0, 16, 16, 0.0, 0.0);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> noise(-10.0, 10.0);
    for (auto& st : sys.particles.state) st.T = kT0 + noise(random);
    SphOptions options;
    options.conduction_tensor_correction = tensor_correction;
    Solver s(std::move(sys), options, ContactSetup{}, DomainBox{-1e-3, 1e-3, -1e-3, 1e-3});
    const auto& p = s.system().particles;
    auto deviation = [&] {
      double mean = 0.0, dev = 0.0;
      for (const auto& st : p.state) mean += st.T;
      mean /= static_cast<double>(p.size());
      for (const auto& st : p.state) dev = std::max(dev, std::abs(st.T - mean));
      return dev;
    };
    const double initial = deviation();
    for (int k = 0; k < 300; ++k) ASSERT_TRUE(s.step()) << s.failure();
    const double final = deviation();
    std::printf("noise (%s, %s): max deviation %.3g K -> %.3g K\n",
                geometry == deck::Geometry::axisymmetric ? "RZ" : "plane",
                tensor_correction ? "tensor-corrected" : "Brookshaw", initial, final);
    EXPECT_GT(initial, 5.0);
    EXPECT_LT(final, 0.05 * initial);
  }
}

}  // namespace
