// Time-step control of the explicit solver: the first stable step, the
// retries of a step whose new configuration would invert an element, the
// next step from the stable one, and the diagnoses with which a run stops.
//
// The central-difference method is stable for Δt ≤ 2/ω_max, and ω_max is
// bounded by the largest element frequency (Belytschko, Liu & Moran 2000,
// §6.3): Δt_crit = min_e l_e / c_e with the element's characteristic length
// and its sound speed (with the bulk viscosity's share, element_kernel.cpp).
// The step taken is cfl × Δt_crit, and it grows by at most 10 % per step, so
// that one element relaxing does not let the step jump past a stiffening one.
#include "solver_state.hpp"

#include "q1_element.hpp"

#include "cs/io/text_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace cs::fem {

namespace {

std::string micro(double v) { return io::format("%.3g", v * 1e6); }
std::string nano(double v) { return io::format("%.4g", v * 1e9); }

}  // namespace

/// The first stable step, from the reference sound speeds.
void ExplicitSolver::Impl::setup_time_step() {
  double dt0 = std::numeric_limits<double>::max();
  for (std::size_t e = 0; e < n_el; ++e)
    dt0 = std::min(dt0, el_length[e] / problem.bodies[el_body[e]].material.longitudinal_wave_speed());
  clock.dt_stable0 = dt0;  // mechanical: the erosion's reference
  // Conduction's limit (heat_conduction.cpp) on the first step too.
  if (conducting) dt0 = std::min(dt0, heat_rates());
  clock.dt = clock.dt_initial = problem.options.cfl * dt0;
}

/// Steps 1–2: moves the nodes to x^{n+1} and checks that no element inverts;
/// if one does, the step is retried from x^n with Δt/2, up to
/// max_step_retries times. Then, with erosion on, the element goes (the last
/// resort) and the step is tried again; without, the run stops. False when it
/// stopped.
bool ExplicitSolver::Impl::take_trial_positions() {
  internal::StepControl& c = clock;
  c.x_save = x;
  c.v_save = v;
  long bad = -1;
  double bad_det = 0.0;
  for (int attempt = 0;; ++attempt) {
    integrate();
    bad = check_geometry(bad_det);
    if (bad < 0) return true;
    c.last_inverting = bad;
    if (attempt < problem.options.max_step_retries) {
      x = c.x_save;
      v = c.v_save;
      c.dt *= 0.5;
      continue;
    }
    if (problem.options.erosion) {
      // The last resort: the element goes from the start-of-step state and
      // the step is tried again (with the halved Δt).
      x = c.x_save;
      v = c.v_save;
      erode(static_cast<std::size_t>(bad), ErosionCause::inversion);
      rebuild_surfaces();
      c.x_save = x;
      c.v_save = v;
      attempt = -1;
      continue;
    }
    x = c.x_save;
    v = c.v_save;
    const auto cc = centroid(static_cast<std::size_t>(bad));
    c.failure = "element distortion at t = " + nano(c.t) + " ns: element " + std::to_string(bad) +
                " (" + (el_body[bad] == 0 ? "particle" : "substrate") + ", centre (" + micro(cc[0]) +
                ", " + micro(cc[1]) + ") um) has det J = " + std::to_string(bad_det) + " after " +
                std::to_string(problem.options.max_step_retries) + " step halvings (dt = " +
                nano(c.dt) + " ns)";
    return false;
  }
}

/// Step 2: the element with the smallest non-positive det J of the new
/// configuration (and that det J); −1 when all are positive.
long ExplicitSolver::Impl::check_geometry(double& worst_det) const {
  long bad = -1;
  double worst = 0.0;
#pragma omp parallel if (parallel)
  {
    long my_bad = -1;
    double my_worst = 0.0;
#pragma omp for schedule(static) nowait
    for (std::size_t e = 0; e < n_el; ++e) {
      if (eroded[e]) continue;
      double ex[4], ey[4];
      gather(e, x, ex, ey);
      const double d = internal::min_det_j(ex, ey);
      if (!(d > 0.0) && (my_bad < 0 || d < my_worst)) {
        my_bad = static_cast<long>(e);
        my_worst = d;
      }
    }
    // The smallest det J, on ties the lowest element: the same for any thread count.
#pragma omp critical
    if (my_bad >= 0 && (bad < 0 || my_worst < worst || (my_worst == worst && my_bad < bad))) {
      bad = my_bad;
      worst = my_worst;
    }
  }
  worst_det = worst;
  return bad;
}

/// NaN guard on the nodal velocities (a cheap norm) and the stable step.
bool ExplicitSolver::Impl::state_is_finite(double dt_stable) {
  double ke = 0.0;
  for (std::size_t i = 0; i < n_nodes; ++i) ke += v[i][0] * v[i][0] + v[i][1] * v[i][1];
  if (std::isfinite(ke) && std::isfinite(dt_stable)) return true;
  std::size_t worst = 0;
  for (std::size_t i = 0; i < n_nodes; ++i)
    if (!std::isfinite(v[i][0]) || !std::isfinite(v[i][1])) {
      worst = i;
      break;
    }
  clock.failure = "NaN in the nodal velocity at t = " + nano(clock.t) + " ns (node " +
                  std::to_string(worst) + ", " + (node_body[worst] == 0 ? "particle" : "substrate") +
                  ")";
  return false;
}

/// The next step: the stable one, but never growing by more than 10 % per
/// step. A step below 1e-3 of the initial one stops the run (time-step
/// collapse): the element that forced it is named.
bool ExplicitSolver::Impl::choose_next_step(double dt_stable) {
  internal::StepControl& c = clock;
  c.dt = std::min(problem.options.cfl * dt_stable, 1.1 * c.dt);
  if (!(c.dt < 1.0e-3 * c.dt_initial)) return true;
  const std::size_t e =
      c.last_inverting >= 0
          ? static_cast<std::size_t>(c.last_inverting)
          : static_cast<std::size_t>(std::min_element(el_dt.begin(), el_dt.end()) - el_dt.begin());
  const auto cc = centroid(e);
  c.failure = "element distortion at t = " + nano(c.t) + " ns (time-step collapse): element " +
              std::to_string(e) + " (" + (el_body[e] == 0 ? "particle" : "substrate") +
              ", centre (" + micro(cc[0]) + ", " + micro(cc[1]) + ") um) allows dt = " + nano(c.dt) +
              " ns, below 1e-3 of the initial " + nano(c.dt_initial) + " ns";
  return false;
}

}  // namespace cs::fem
