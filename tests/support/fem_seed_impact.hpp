// The seed deck's impact as an FEM Problem, for the FEM tests that run it
// at a chosen geometry, velocity and resolution without cohesion, on one
// thread (the same bits for any machine's thread count).
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/fem/explicit_solver.hpp"

#include <algorithm>
#include <cmath>

namespace cs::test {

inline fem::Problem fem_seed_impact(deck::Geometry geometry, double velocity, int resolution) {
  deck::Case c = deck::load_case(CS_SOURCE_DIR "/benchmarks/cases/al_on_al_seed.toml");
  c.geometry = geometry;
  io::RunRequest req;
  req.velocity = velocity;
  req.resolution = resolution;
  req.cohesion = false;
  fem::Problem p = fem::make_problem(c, req);
  p.threads = 1;
  return p;
}

/// A particle in free flight at `velocity` over a substrate at rest: the
/// largest departure of a node's velocity from that [m/s] (a remap of a
/// uniform state must keep it).
inline double largest_flight_velocity_error(const fem::ExplicitSolver& s, double velocity) {
  double worst = 0.0;
  for (std::size_t n = 0; n < s.n_nodes(); ++n) {
    const auto v = s.node_velocity(n);
    const double target = v[1] < -0.5 * velocity ? -velocity : 0.0;  // particle or substrate
    worst = std::max({worst, std::abs(v[0]), std::abs(v[1] - target)});
  }
  return worst;
}

/// The largest |mean pressure| of an element [Pa].
inline double largest_pressure(const fem::ExplicitSolver& s) {
  double worst = 0.0;
  for (std::size_t e = 0; e < s.n_elements(); ++e) worst = std::max(worst, std::abs(s.element_pressure(e)));
  return worst;
}

}  // namespace cs::test
