// Symmetric planar impact: two wide slabs of the seed aluminium close at v
// (each at v/2) through the penalty contact. The shocked state between the two
// shock fronts must carry the Hugoniot pressure P = ρ0 (c + S up) up, up = v/2
// (docs/design.md: 3.88 GPa at 500 m/s, 8.21 GPa at 1000 m/s), within 2.5 % at
// 500 m/s and 1.5 % at 1000 m/s (three times the −0.85 % and −0.50 % achieved). The
// table is hydrodynamic, so the slabs have no strength (A = B = 0); with
// strength the normal stress exceeds it by about 2/3 of the flow stress.
// Measured in the central column before the lateral release waves arrive.
#include "cs/mat/hugoniot.hpp"
#include "cs/mat/material_library.hpp"
#include "cs/sph/lattice.hpp"
#include "cs/sph/solver.hpp"
#include "verification_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace {

using namespace cs::sph;

struct ShockMeasurement {
  double pressure = 0.0;       ///< mean p in the shocked region [Pa]
  double normal_stress = 0.0;  ///< mean −σyy [Pa]
};

ShockMeasurement planar_impact(const cs::mat::MaterialParams& m, double v) {
  const double dx = 1e-6;
  const int nx = 160, ny = 40;
  ParticleSystem s(dx);
  const cs::mat::MaterialModel model(m);
  s.add_body("flyer", model, 300.0);
  add_rectangle(s, -0.5 * nx * dx, 0.0, nx, ny, 0.0, -0.5 * v);
  s.add_body("target", model, 300.0);
  add_rectangle(s, -0.5 * nx * dx, -ny * dx, nx, ny, 0.0, 0.5 * v);
  ContactSetup contact;
  contact.body_a = 0;
  contact.body_b = 1;
  const SphOptions o;
  Solver solver(std::move(s), o, contact, DomainBox{-1e-3, 1e-3, -1e-3, 1e-3});

  const auto shock = cs::mat::linear_us_up_shock(m, v);
  const double front_speed = shock.shock_velocity - shock.particle_velocity;  // lab = COM frame
  const double t_end = 0.6 * ny * dx / front_speed;
  while (solver.time() < t_end)
    if (!solver.step()) {
      ADD_FAILURE() << solver.failure();
      return {};
    }
  const double reach = front_speed * solver.time();
  const auto& p = solver.system().particles;
  ShockMeasurement r;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double depth = std::abs(p.y[i]);  // interface near y = 0
    if (std::abs(p.x[i]) < nx * dx / 8 && depth > 3.0 * dx && depth < 0.6 * reach) {
      r.pressure += p.state[i].p;
      r.normal_stress -= p.syy[i];
      ++n;
    }
  }
  EXPECT_GT(n, 100);
  r.pressure /= n;
  r.normal_stress /= n;
  return r;
}

TEST(SphPlanarImpact, HugoniotPressureWithinThreeTimesTheErrorAchieved) {
  cs::mat::MaterialParams hydro = cs::mat::find_material("aluminium-seed");
  hydro.jc.A = 0.0;
  hydro.jc.B = 0.0;
  for (double v : {500.0, 1000.0}) {
    const double P = cs::mat::linear_us_up_shock(hydro, v).pressure;
    const ShockMeasurement r = planar_impact(hydro, v);
    std::cout << "v = " << v << " m/s: P = " << r.pressure / 1e9 << " GPa (normal stress "
              << r.normal_stress / 1e9 << " GPa), Hugoniot " << P / 1e9 << " GPa, error "
              << 100.0 * (r.pressure - P) / P << " %\n";
    const double tolerance = v < 750.0 ? 0.025 : 0.015;
    const std::string name = "sph_hugoniot_" + std::to_string(static_cast<int>(v));
    const std::string source = "linear Us-up Hugoniot rho0 (c + S up) up, seed Table 1";
    cs::test::expect_verified(name, "shocked pressure [Pa]", r.pressure, P, tolerance, source);
    cs::test::expect_verified(name, "shocked normal stress [Pa]", r.normal_stress, P, tolerance, source);
  }
}

}  // namespace
