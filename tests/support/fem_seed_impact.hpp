// The seed deck's impact as an FEM Problem, for the FEM tests that run it
// at a chosen geometry, velocity and resolution without cohesion, on one
// thread (the same bits for any machine's thread count).
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/fem/explicit_solver.hpp"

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

}  // namespace cs::test
