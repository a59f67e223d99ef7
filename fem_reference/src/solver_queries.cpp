// The public face of ExplicitSolver: construction, stepping and the queries
// of the outcome layer and the tests. The contact, erosion and energy
// queries sit with their parts (contact.cpp, erosion.cpp, energies.cpp), the
// frames in solver_output.cpp.
#include "solver_state.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cs::fem {

namespace {

/// A BlockProblem without blocks would silently mesh the deck's impact.
const BlockProblem& with_blocks(const BlockProblem& p) {
  if (p.layout().blocks.empty()) throw std::invalid_argument("fem: a BlockProblem without blocks");
  return p;
}

/// Σ m f / Σ m over one body's nodes (its centre of mass, or its velocity).
template <class State>
std::array<double, 2> mass_weighted_mean(const State& s, int body,
                                         const std::vector<std::array<double, 2>>& f) {
  double m = 0.0, mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < s.n_nodes; ++i)
    if (s.node_body[i] == body) {
      m += s.mass[i];
      mx += s.mass[i] * f[i][0];
      my += s.mass[i] * f[i][1];
    }
  return {mx / m, my / m};
}

}  // namespace

ExplicitSolver::ExplicitSolver(const Problem& problem)
    : impl_(std::make_unique<Impl>(problem, BlockLayout{})) {}
ExplicitSolver::ExplicitSolver(const BlockProblem& problem)
    : impl_(std::make_unique<Impl>(with_blocks(problem).problem(), problem.layout())) {}
ExplicitSolver::~ExplicitSolver() = default;

bool ExplicitSolver::step() { return impl_->step(); }
bool ExplicitSolver::advance_to(double t_end) {
  while (impl_->clock.t < t_end)
    if (!impl_->step()) return false;
  return true;
}
bool ExplicitSolver::failed() const { return !impl_->clock.failure.empty(); }
const std::string& ExplicitSolver::failure() const { return impl_->clock.failure; }
void ExplicitSolver::set_contact_observer(ContactObserver* observer) { impl_->observer = observer; }

double ExplicitSolver::time() const { return impl_->clock.t; }
double ExplicitSolver::time_step() const { return impl_->clock.dt; }
long long ExplicitSolver::n_steps() const { return impl_->clock.steps; }
std::size_t ExplicitSolver::n_elements() const { return impl_->n_el; }
std::size_t ExplicitSolver::n_nodes() const { return impl_->n_nodes; }

// ---- bodies ------------------------------------------------------------------

double ExplicitSolver::body_mass(int body) const {
  double m = 0.0;
  for (std::size_t i = 0; i < impl_->n_nodes; ++i)
    if (impl_->node_body[i] == body) m += impl_->mass[i];
  return m;
}
std::array<double, 2> ExplicitSolver::body_com_position(int body) const {
  return mass_weighted_mean(*impl_, body, impl_->x);
}
std::array<double, 2> ExplicitSolver::body_com_velocity(int body) const {
  return mass_weighted_mean(*impl_, body, impl_->v);
}
std::array<double, 4> ExplicitSolver::body_bounds(int body) const {
  std::array<double, 4> b{1e300, 1e300, -1e300, -1e300};
  for (std::size_t i = 0; i < impl_->n_nodes; ++i)
    if (impl_->node_body[i] == body && !impl_->orphan[i]) {
      b[0] = std::min(b[0], impl_->x[i][0]);
      b[1] = std::min(b[1], impl_->x[i][1]);
      b[2] = std::max(b[2], impl_->x[i][0]);
      b[3] = std::max(b[3], impl_->x[i][1]);
    }
  return b;
}

// ---- probes for tests --------------------------------------------------------

std::size_t ExplicitSolver::nearest_node(double px, double py) const {
  std::size_t best = 0;
  double d = 1e300;
  for (std::size_t i = 0; i < impl_->n_nodes; ++i) {
    const double di = std::hypot(impl_->x[i][0] - px, impl_->x[i][1] - py);
    if (di < d) d = di, best = i;
  }
  return best;
}
std::array<double, 2> ExplicitSolver::node_position(std::size_t n) const { return impl_->x.at(n); }
std::array<double, 2> ExplicitSolver::node_velocity(std::size_t n) const { return impl_->v.at(n); }
std::array<double, 2> ExplicitSolver::element_centroid(std::size_t e) const { return impl_->centroid(e); }
int ExplicitSolver::element_body(std::size_t e) const { return impl_->el_body.at(e); }
double ExplicitSolver::element_pressure(std::size_t e) const {
  double p = 0.0;
  for (int q = 0; q < 4; ++q) p += 0.25 * impl_->state.at(4 * e + q).p;
  return p;
}
double ExplicitSolver::element_temperature(std::size_t e) const {
  double T = 0.0;
  for (int q = 0; q < 4; ++q) T += 0.25 * impl_->state.at(4 * e + q).T;
  return T;
}
double ExplicitSolver::element_stress(std::size_t e, int i, int j) const {
  const int k = (i == j) ? (i == 2 ? 3 : i) : 2;
  if (i != j && (i == 2 || j == 2)) return 0.0;
  double s = 0.0;
  for (int q = 0; q < 4; ++q) s += 0.25 * impl_->sigma.at(4 * e + q)[k];
  return s;
}

}  // namespace cs::fem
