// Longitudinal elastic wave speed. A column held in uniaxial strain (every
// particle on an x-roller, vx = 0) moves down at v0 onto fixed base rows; the
// compression front that runs up must travel at c_L = sqrt((K + 4G/3)/ρ)
// (0.05 %: 3.7 × the −0.0134 % achieved). The front is timed where the mean velocity of a particle
// row crosses −v0/2, at two rows 100 spacings apart. (Without the kernel
// correction the six-particle-wide column runs 6.6 % slow: the truncated
// kernel at its free sides underestimates ∂σyy/∂y.)
#include "cs/mat/material_library.hpp"
#include "cs/sph/lattice.hpp"
#include "cs/sph/solver.hpp"
#include "verification_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace {

using namespace cs::sph;

double measured_wave_speed(const SphOptions& o) {
  const auto& al = cs::mat::find_material("aluminium-seed");
  cs::mat::ModelOptions mo;
  mo.plasticity = false;  // elastic
  const double dx = 1e-6, v0 = 1.0;
  const int nx = 6, ny = 300, base = 3;
  ParticleSystem s(dx);
  s.add_body("column", cs::mat::MaterialModel(al, mo), 300.0);
  add_rectangle(s, 0.0, -base * dx, nx, base, 0.0, 0.0, Constraint::fixed);
  add_rectangle(s, 0.0, 0.0, nx, ny, 0.0, -v0, Constraint::roller_x);
  Solver solver(std::move(s), o, ContactSetup{}, DomainBox{-1e-3, 1e-3, -1e-3, 1e-3});

  const double stations[2] = {100.5 * dx, 200.5 * dx};
  double crossing[2] = {-1.0, -1.0};
  double prev_v[2] = {-v0, -v0}, prev_t = 0.0;
  const auto& p = solver.system().particles;
  while (crossing[1] < 0.0 && solver.steps() < 100000) {
    if (!solver.step()) {
      ADD_FAILURE() << solver.failure();
      return 0.0;
    }
    for (int k = 0; k < 2; ++k) {
      double sum = 0.0;
      int n = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (std::abs(p.y0[i] - stations[k]) < 0.5 * dx) sum += p.vy[i], ++n;
      const double v = sum / n;
      if (crossing[k] < 0.0 && v > -0.5 * v0)
        crossing[k] = prev_t + (solver.time() - prev_t) * (-0.5 * v0 - prev_v[k]) / (v - prev_v[k]);
      prev_v[k] = v;
    }
    prev_t = solver.time();
  }
  return (stations[1] - stations[0]) / (crossing[1] - crossing[0]);
}

TEST(SphWaveSpeed, LongitudinalSpeedWithinFiveHundredthsOfAPercent) {
  const double c_L = cs::mat::find_material("aluminium-seed").longitudinal_wave_speed();
  const double c = measured_wave_speed(SphOptions{});  // defaults: kernel correction on
  std::cout << "c = " << c << " m/s, analytic " << c_L << " m/s, error "
            << 100.0 * (c - c_L) / c_L << " %\n";
  cs::test::expect_verified("sph_wave_speed", "c_L, uniaxial-strain column [m/s]", c, c_L, 5e-4,
                            "sqrt((K + 4G/3)/rho), seed Table 1");
}

}  // namespace
