// The problems the explicit solver runs: a deck's impact (make_problem) and
// the verification problems of rectangular blocks (BlockProblem).
#include "cs/fem/block_problem.hpp"
#include "cs/fem/explicit_solver.hpp"
#include "cs/fem/run.hpp"
#include "cs/impact/impact_run.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace cs::fem {

namespace {

/// check_deck's estimate, given the deck's options as read.
impact::StepModel step_model(const FemOptions& o) {
  // Δt = cfl × the smallest element's size / c (time_step.cpp); the default
  // cfl = 0.6 on elements of dx gives 0.6 dx / c, above the estimate's 0.2.
  const double relative = o.cfl / FemOptions{}.cfl;
  return {impact::kFemBytesPerPoint, impact::kCourantLowerBound * std::min(1.0, relative), 0.0,
          relative < 1.0 ? "fem.cfl" : ""};
}

}  // namespace

impact::StepModel check_deck(const deck::Case& c) { return step_model(parse_fem_options(c)); }

Problem make_problem(const deck::Case& c, const io::RunRequest& request) {
  Problem p;
  p.geometry = c.geometry;
  p.bodies[0] = {deck::particle_material(c), c.particle.temperature};
  p.bodies[1] = {deck::substrate_material(c), c.substrate.temperature};
  p.model = deck::model_options(c);
  p.options = parse_fem_options(c);  // once: [fem] is read strictly, and once is enough
  p.particle_diameter = c.particle.diameter;
  p.rod = c.particle.shape == deck::ParticleShape::rectangle;
  p.particle_height = c.particle.height;
  p.rigid_substrate = c.substrate.rigid;
  p.gap = c.impact.gap;
  p.impact_velocity = impact::run_velocity(c, request);
  p.resolution = impact::run_resolution(c, request);
  p.substrate_width = c.substrate.width;
  p.substrate_depth = c.substrate.depth;
  p.fix_base = c.substrate.fix_base;
  p.fix_sides = c.substrate.fix_sides;
  if (!p.rigid_substrate) p.absorbing = c.substrate.absorbing;  // a rigid plate has nothing to damp
  p.cohesion = request.cohesion;
  if (p.cohesion) p.cohesive_law = c.cohesion.cohesive_law();  // a deck may have no [cohesion]
  p.end_time = c.simulation.end_time;
  p.max_end_time = c.simulation.max_end_time;
  p.threads = request.threads;
  return p;
}

BlockProblem::BlockProblem(const mat::MaterialParams& material, double temperature) {
  problem_.bodies[0] = {material, temperature};
  problem_.bodies[1] = {material, temperature};
}
BlockProblem& BlockProblem::block(const Block& b) {
  layout_.blocks.push_back(b);
  return *this;
}
BlockProblem& BlockProblem::uniaxial_strain() {
  layout_.uniaxial_x = true;
  return *this;
}
BlockProblem& BlockProblem::drive_left_end(double v_x) {
  layout_.drive_left = true;
  layout_.drive_velocity = v_x;
  return *this;
}
BlockProblem& BlockProblem::elastic() {
  problem_.model.plasticity = false;
  return *this;
}
BlockProblem& BlockProblem::axisymmetric() {
  problem_.geometry = deck::Geometry::axisymmetric;
  return *this;
}
BlockProblem& BlockProblem::heat_conduction() {
  problem_.model.heat_conduction = true;
  return *this;
}
BlockProblem& BlockProblem::temperature_field(std::function<double(double, double)> T) {
  layout_.temperature = std::move(T);
  return *this;
}
BlockProblem& BlockProblem::threads(int n) {
  problem_.threads = n;
  return *this;
}

}  // namespace cs::fem
