// Our side of the PySPH peer comparison: PySPH's
// pysph/examples/solid_mech/taylor_bar.py (2D steel bar, 200 m/s onto a rigid
// plate; Mie–Grüneisen + von Mises perfect plasticity) with the same particle
// lattice, support (h/dx = 2 with a 2h support, as Wendland-quintic hdx = 2),
// fixed time step 1 ns, number of steps, Monaghan viscosity α = β = 0.5,
// XSPH ε = 0.5, artificial stress n = 4 and no kernel correction.
// Prints the wall time of the step loop.  Usage: sph_peer_taylor_bar STEPS
#include "cs/sph/lattice.hpp"
#include "cs/sph/solver.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 2000;
  // PySPH's numbers (taylor_bar.py). Its S = 1800 is evidently S = 1.8 of iron;
  // the cost of a step does not depend on it.
  const double dx = 0.000384848, bar_width = 0.0076, r0 = 7850.0, v_s = 200.0;
  cs::mat::MaterialParams steel;
  steel.name = "steel-pysph-taylor-bar";
  steel.source = "PySPH 1.0b1 examples/solid_mech/taylor_bar.py";
  steel.rho0 = r0;
  steel.shear_modulus = 8e10;
  steel.specific_heat = 477.0;
  steel.T_ref = 300.0;
  steel.T_melt = 1e9;        // no thermal softening (PySPH has no temperature)
  steel.taylor_quinney = 0.0;
  steel.jc = {6e8, 0.0, 1.0, 0.0, 1.0, 1.0};  // von Mises, Y0 = 600 MPa, perfectly plastic
  steel.damage = {1e3, 0.0, 0.0, 0.0, 0.0};   // no damage
  steel.eos = {3630.0, 1.8, 1.81};
  const cs::mat::MaterialModel model(steel);

  cs::sph::ParticleSystem s(dx);
  s.add_body("bar", model, 300.0);
  // numpy.arange(-w/2, w/2 + dx, dx) × numpy.arange(4dx, 0.0254 + 4dx, dx): 21 × 67.
  const int nx = static_cast<int>(std::ceil((bar_width + dx) / dx - 1e-12));
  const int ny = static_cast<int>(std::ceil(0.0254 / dx - 1e-12));
  cs::sph::add_rectangle(s, -0.5 * bar_width - 0.5 * dx, 3.5 * dx, nx, ny, 0.0, -v_s);
  s.add_body("plate", model, 300.0);
  const int plate_n = static_cast<int>(std::lround(4.0 * bar_width / dx)) + 1;
  cs::sph::add_rectangle(s, -2.0 * bar_width - 0.5 * dx, -2.5 * dx, plate_n, 3, 0.0, 0.0,
                         cs::sph::Constraint::fixed);

  cs::sph::SphOptions o;
  o.h_over_dx = 2.0;
  o.kernel_correction = false;
  o.av_alpha = 0.5;
  o.av_beta = 0.5;
  o.xsph_epsilon = 0.5;
  o.fixed_time_step = 1e-9;
  o.stop_when_separated = false;
  cs::sph::ContactSetup contact;
  contact.body_a = 0;
  contact.body_b = 1;
  const std::size_t bar_particles = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  cs::sph::Solver solver(std::move(s), o, contact, cs::sph::DomainBox{-1, 1, -1, 1});

  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k)
    if (!solver.step()) {
      std::printf("failed: %s\n", solver.failure().c_str());
      return 1;
    }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& p = solver.system().particles;
  double y_max = -1.0;
  for (std::size_t i = 0; i < bar_particles; ++i) y_max = std::max(y_max, p.y[i]);
  std::printf("coldspraybench: bar %zu + plate %zu particles, %ld steps of %.3g s, %d threads\n",
              bar_particles, solver.system().size() - bar_particles, steps, solver.dt(),
              omp_get_max_threads());
  std::printf("coldspraybench: run took %.4f s (%.3g particle-steps/s), bar top at %.3f mm\n",
              wall, static_cast<double>(solver.system().size()) * static_cast<double>(steps) / wall,
              y_max * 1e3);
  return 0;
}
